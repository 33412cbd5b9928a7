// The visibility graph on V_HVG and its A* search. Edges are found when a state is expanded (the
// same shortest path as building the whole graph first; see docs/algorithm.md), with the tests of
// one expansion spread over the thread pool and merged in vertex order.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg_internal.h"

namespace hvg::detail {

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

int sign(double v) { return (v > 0) - (v < 0); }

// The tangent rule of one endpoint for the edge direction whose dx * dy has sign p.
bool tangentAllows(const GraphVertex& v, int p) {
  return v.tangent == 0 || p == 0 || p == v.tangent;
}

bool visible(const Grid& grid, const GraphVertex& a, const GraphVertex& b) {
  if (a.isLattice && b.isLattice) return lineOfSight(grid, a.lattice, b.lattice);
  return lineOfSight(grid, a.pos, b.pos);
}

struct HeapEntry {
  double f;
  double g;
  uint32_t state;
};

// Smallest f first; among equal f the larger g; then the smaller state.
struct HeapOrder {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.state > b.state;
  }
};

enum Decision : uint8_t { kSkip = 0, kBlocked = 1, kVisible = 2 };

GraphVertex endpointVertex(const Point& p) {
  GraphVertex v;
  v.pos = p;
  v.isLattice = isLattice(p);
  if (v.isLattice) v.lattice = toVertex(p);
  return v;
}

GraphVertex latticeVertex(const Grid& grid, const Vertex& at) {
  GraphVertex v;
  v.pos = toPoint(at);
  v.lattice = at;
  v.isLattice = true;
  const uint8_t m = grid.vertexMask(at.x, at.y);
  // Blocked cell NE or SW: the useful edge lines leave it on one side when dx * dy <= 0.
  if (m == kCellNE || m == kCellSW || m == (kCellNE | kCellSW)) v.tangent = -1;
  if (m == kCellNW || m == kCellSE || m == (kCellNW | kCellSE)) v.tangent = +1;
  if (grid.isPinch(at.x, at.y)) v.pinchMask = m;
  return v;
}

}  // namespace

std::vector<GraphVertex> graphVertices(const Grid& grid, const Point& s, const Point& g,
                                       const std::vector<Vertex>& pathCorners,
                                       const CornerFamilies& families) {
  std::vector<Vertex> both;
  std::set_intersection(families.horizontal.begin(), families.horizontal.end(),
                        families.vertical.begin(), families.vertical.end(),
                        std::back_inserter(both));
  std::vector<Vertex> inner;
  std::set_union(pathCorners.begin(), pathCorners.end(), both.begin(), both.end(),
                 std::back_inserter(inner));
  std::vector<GraphVertex> vertices;
  vertices.reserve(inner.size() + 2);
  vertices.push_back(endpointVertex(s));
  vertices.push_back(endpointVertex(g));
  for (const Vertex& v : inner) {
    const Point p = toPoint(v);
    if (p == s || p == g) continue;
    vertices.push_back(latticeVertex(grid, v));
  }
  return vertices;
}

namespace {

// One A* search over the visibility graph on V_HVG (searchGraph). Its steps: popNext (the next
// open state, closed), then for the state: candidates (the goal, then the buckets of the
// candidate structure nearest first, each skipped whole where no member can matter), the cheap
// filters of each candidate (tangent and wedge rules, closed, no improvement, the bound), the
// blocked boxes that hide it, the line-of-sight test, and the relaxations.
class Search {
 public:
  Search(const Grid& grid, const std::vector<GraphVertex>& vertices, double bound, ThreadPool* pool,
         size_t parallelThreshold, size_t shadowThreshold);
  GraphSearch run(const StopCondition& stop);

 private:
  // The expanded state and what its candidates are measured against.
  struct Expansion {
    const GraphVertex* u = nullptr;
    uint32_t state = 0;
    uint32_t vertex = 0;
    int wedge = -1;  // the free wedge of a pinch state, else -1
    double g = 0.0;
    double limit = 0.0;        // no candidate with f above it (the bound or g(goal))
    bool limitStrict = false;  // nor equal to it (it is g(goal))
    double margin = 0.0;       // far above the rounding of any g, h or distance of the search
    bool shadowed = false;     // table_ holds the shadows of the cells around u
  };
  // A candidate that passed the cheap filters, in the order they were found.
  struct Test {
    double g;         // g(u) + |uv|
    uint32_t vertex;  // v
    uint32_t state;   // v's state (its wedge for a pinch)
    uint8_t decision;
  };

  bool popNext(HeapEntry& top, const StopCondition& stop);
  void close(uint32_t state);
  void expand(const HeapEntry& top);
  void candidates(const Expansion& e);
  bool boxUseless(const Expansion& e, const CandidateBuckets::Box& b, int tangent,
                  double& d2) const;
  bool boxHidden(const Expansion& e, const CandidateBuckets::Box& b) const;
  bool boxInShadow(const Expansion& e, const CandidateBuckets::Box& b) const;
  void endShadowTrial();
  void visitBucket(const Expansion& e, CandidateBuckets::Bucket& b);
  void consider(const Expansion& e, uint32_t vi);
  bool hidden(const Expansion& e, const Vertex& v) const;
  uint8_t testNow(const Expansion& e, uint32_t vi);
  void testDeferred(const Expansion& e);
  void relax(const Expansion& e);
  GraphSearch result();

  const Grid& grid_;
  const std::vector<GraphVertex>& vertices_;
  const double bound_;
  ThreadPool* const pool_;
  const size_t deferAfter_;     // tests an expansion makes at once; later ones may go to the pool
  std::vector<uint32_t> base_;  // states of vertex i: base_[i] .. base_[i + 1] - 1
  std::vector<uint32_t> stateVertex_;
  std::vector<double> g_;
  std::vector<double> h_;
  std::vector<double> px_;
  std::vector<double> py_;
  std::vector<uint32_t> parent_;
  std::vector<uint8_t> closed_;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, HeapOrder> open_;
  CandidateBuckets buckets_;
  std::vector<std::pair<double, uint32_t>> order_;  // this expansion's buckets by distance
  std::vector<BoxShadow> shadows_;                  // this expansion's blocked boxes
  ShadowTable table_;  // the shadows of the cells around u (large graphs)
  bool useTable_ = false;
  size_t tableExpansions_ = 0;  // expansions with the table, and the candidates it hid
  size_t tableSaved_ = 0;
  std::vector<Test> tests_;  // this expansion's tests
  size_t immediate_ = 0;     // of them, made at once
  double graphMicros_ = 0.0;
  GraphSearch out_;
};

constexpr uint32_t kNoParent = std::numeric_limits<uint32_t>::max();
constexpr size_t kMaxShadows = 32;  // per expansion: checking more costs more than it saves

Search::Search(const Grid& grid, const std::vector<GraphVertex>& vertices, double bound,
               ThreadPool* pool, size_t parallelThreshold, size_t shadowThreshold)
    : grid_(grid),
      vertices_(vertices),
      bound_(bound),
      pool_(pool && pool->size() > 1 ? pool : nullptr),
      deferAfter_(std::max<size_t>(1, parallelThreshold * 4)),
      buckets_(vertices),
      useTable_(vertices.size() >= shadowThreshold) {
  const size_t n = vertices.size();
  // States: one per vertex, two for an intermediate pinch (one per free wedge).
  base_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) base_[i + 1] = base_[i] + (vertices[i].pinchMask ? 2U : 1U);
  stateVertex_.resize(base_[n]);
  for (size_t i = 0; i < n; ++i)
    for (uint32_t s = base_[i]; s < base_[i + 1]; ++s) stateVertex_[s] = static_cast<uint32_t>(i);
  g_.assign(base_[n], std::numeric_limits<double>::infinity());
  parent_.assign(base_[n], kNoParent);
  closed_.assign(base_[n], 0);
  h_.resize(n);
  px_.resize(n);
  py_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    px_[i] = vertices[i].pos.x;
    py_[i] = vertices[i].pos.y;
    const double dx = vertices[1].pos.x - px_[i];
    const double dy = vertices[1].pos.y - py_[i];
    h_[i] = std::sqrt(dx * dx + dy * dy);
  }
  g_[base_[0]] = 0.0;
  open_.push({h_[0], 0.0, base_[0]});
}

GraphSearch Search::run(const StopCondition& stop) {
  const auto start = Clock::now();
  HeapEntry top{};
  while (popNext(top, stop)) {
    ++out_.expanded;
    expand(top);
  }
  out_.graphMicros = graphMicros_;
  out_.searchMicros = std::max(0.0, micros(start, Clock::now()) - graphMicros_);
  return result();
}

// The next open state (closed now); false when the open list is empty, the goal is reached or
// the stop condition fired.
bool Search::popNext(HeapEntry& top, const StopCondition& stop) {
  while (!open_.empty()) {
    if (stop.poll(4)) {
      out_.stopped = true;
      return false;
    }
    top = open_.top();
    open_.pop();
    if (closed_[top.state] || top.g != g_[top.state]) continue;
    close(top.state);
    return top.state != base_[1];
  }
  return false;
}

void Search::close(uint32_t state) {
  closed_[state] = 1;
  const uint32_t vi = stateVertex_[state];
  if (vi < 2) return;
  for (uint32_t s = base_[vi]; s < base_[vi + 1]; ++s)
    if (!closed_[s]) return;
  buckets_.remove(vi);
}

void Search::expand(const HeapEntry& top) {
  Expansion e;
  e.state = top.state;
  e.vertex = stateVertex_[top.state];
  e.u = &vertices_[e.vertex];
  e.wedge = e.u->pinchMask ? static_cast<int>(top.state - base_[e.vertex]) : -1;
  e.g = top.g;
  const double goalG = g_[base_[1]];
  e.limit = std::min(bound_, goalG);
  e.limitStrict = goalG <= bound_;  // equal to the goal's g cannot improve it
  e.margin = 1e-9 * (bound_ + 1.0);
  const auto t0 = Clock::now();
  tests_.clear();
  shadows_.clear();
  immediate_ = 0;
  e.shadowed = useTable_ && e.u->isLattice;
  if (e.shadowed) table_.compute(grid_, e.u->lattice);
  candidates(e);
  testDeferred(e);
  if (e.shadowed) endShadowTrial();
  out_.edgesTested += tests_.size();
  graphMicros_ += micros(t0, Clock::now());
  relax(e);
}

// The goal, then the buckets that can hold a useful candidate, nearest first: the tests of near
// candidates find the blocked boxes that hide the far ones.
void Search::candidates(const Expansion& e) {
  if (!closed_[base_[1]]) {
    ++out_.candidates;
    consider(e, 1);
  }
  order_.clear();
  std::vector<CandidateBuckets::Bucket>& buckets = buckets_.buckets();
  double d2 = 0.0;
  for (const CandidateBuckets::Region& r : buckets_.regions()) {
    if (r.live == 0 || boxUseless(e, r.box, r.tangent, d2)) continue;
    if (boxInShadow(e, r.box)) {
      out_.shadowed += r.live;
      tableSaved_ += r.live;
      continue;
    }
    for (uint32_t bi = r.begin; bi < r.end; ++bi) {
      const CandidateBuckets::Bucket& b = buckets[bi];
      if (b.live == 0 || boxUseless(e, b.box, r.tangent, d2)) continue;
      // No member can improve: g(u) + |u box| >= every open member's g.
      if (e.g + std::sqrt(d2) >= b.maxG + e.margin) continue;
      if (boxInShadow(e, b.box)) {
        out_.shadowed += b.live;
        tableSaved_ += b.live;
        continue;
      }
      order_.emplace_back(d2, bi);
    }
  }
  std::sort(order_.begin(), order_.end());
  for (const auto& [dist2, bi] : order_) {
    CandidateBuckets::Bucket& b = buckets[bi];
    if (boxHidden(e, b.box))
      out_.hidden += b.live;
    else
      visitBucket(e, b);
  }
}

// The box lies at Chebyshev distance >= ShadowTable::kRadius from u, and the shadows of the cells
// around u cover every direction to it.
bool Search::boxInShadow(const Expansion& e, const CandidateBuckets::Box& b) const {
  if (!e.shadowed) return false;
  const Vertex& u = e.u->lattice;
  const int64_t x0 = int64_t{b.lo.x} - u.x;
  const int64_t y0 = int64_t{b.lo.y} - u.y;
  const int64_t x1 = int64_t{b.hi.x} - u.x;
  const int64_t y1 = int64_t{b.hi.y} - u.y;
  return std::max(std::max(x0, -x1), std::max(y0, -y1)) >= ShadowTable::kRadius &&
         table_.coversBox(x0, y0, x1, y1);
}

// The table costs about as much per expansion as a hundred candidates; where it hides few (open
// maps) it is switched off after a trial. The choice depends on the input only.
void Search::endShadowTrial() {
  constexpr size_t kTrialExpansions = 16;
  constexpr size_t kMinSavedPerExpansion = 64;
  if (++tableExpansions_ == kTrialExpansions &&
      tableSaved_ < kMinSavedPerExpansion * kTrialExpansions)
    useTable_ = false;
}

// No member of the box (whose members have the tangent rule `tangent`) can pass the bound or the
// tangent rules; d2: the squared distance from u to the box.
bool Search::boxUseless(const Expansion& e, const CandidateBuckets::Box& b, int tangent,
                        double& d2) const {
  const double ux = e.u->pos.x;
  const double uy = e.u->pos.y;
  const double dx = std::max({b.lo.x - ux, 0.0, ux - b.hi.x});
  const double dy = std::max({b.lo.y - uy, 0.0, uy - b.hi.y});
  d2 = dx * dx + dy * dy;
  // f of a member is at least g(u) + |u box| + |box g|.
  const double slack = e.limit + e.margin - e.g - b.toGoal;
  if (slack < 0.0 || d2 > slack * slack) return true;
  // The sign of dx * dy of every direction from u to the box, when it is one (0: mixed).
  int p = 0;
  if ((b.lo.x > ux && b.lo.y > uy) || (b.hi.x < ux && b.hi.y < uy)) p = 1;
  if ((b.lo.x > ux && b.hi.y < uy) || (b.hi.x < ux && b.lo.y > uy)) p = -1;
  return p != 0 && (p == -e.u->tangent || p == -tangent);
}

bool Search::boxHidden(const Expansion& e, const CandidateBuckets::Box& b) const {
  if (shadows_.empty() || !e.u->isLattice) return false;
  const Vertex& u = e.u->lattice;
  for (const BoxShadow& s : shadows_)
    if (s.hidesBox(int64_t{b.lo.x} - u.x, int64_t{b.lo.y} - u.y, int64_t{b.hi.x} - u.x,
                   int64_t{b.hi.y} - u.y))
      return true;
  return false;
}

void Search::visitBucket(const Expansion& e, CandidateBuckets::Bucket& b) {
  const std::vector<uint32_t>& members = buckets_.members();
  double maxG = 0.0;
  for (uint32_t k = b.begin; k < b.begin + b.live; ++k) {
    const uint32_t vi = members[k];
    ++out_.candidates;
    consider(e, vi);
    for (uint32_t s = base_[vi]; s < base_[vi + 1]; ++s) maxG = std::max(maxG, g_[s]);
  }
  b.maxG = maxG;  // g values only fall: it stays an upper bound
}

// The cheap filters, in the order and with the arithmetic that decide exactly which edges the
// search relaxes; a candidate that passes them is hidden, tested now, or deferred.
void Search::consider(const Expansion& e, uint32_t vi) {
  if (vi == e.vertex) return;
  const GraphVertex& u = *e.u;
  const GraphVertex& v = vertices_[vi];
  const double dx = px_[vi] - u.pos.x;
  const double dy = py_[vi] - u.pos.y;
  const int p = sign(dx) * sign(dy);
  if (!tangentAllows(u, p) || !tangentAllows(v, p)) return;
  if (e.wedge >= 0 && pinchWedge(u.pinchMask, dx, dy) != e.wedge) return;
  uint32_t vState = base_[vi];
  if (v.pinchMask) {
    const int w = pinchWedge(v.pinchMask, -dx, -dy);
    if (w < 0) return;
    vState += static_cast<uint32_t>(w);
  }
  if (closed_[vState]) return;
  // Without the square root: |uv| is well beyond the slack left below g(v) and the limit, so
  // the exact test below would skip it too (the margin covers any rounding).
  const double d2 = dx * dx + dy * dy;
  const double slack = std::min(g_[vState], e.limit - h_[vi]) - e.g + e.margin;
  if (slack <= 0.0 || d2 > slack * slack) return;
  const double ng = e.g + std::sqrt(d2);
  const double f = ng + h_[vi];
  if (ng >= g_[vState] || f > e.limit || (e.limitStrict && f >= e.limit)) return;
  if (e.shadowed && v.isLattice) {
    const int64_t ix = int64_t{v.lattice.x} - u.lattice.x;
    const int64_t iy = int64_t{v.lattice.y} - u.lattice.y;
    if (std::max(std::abs(ix), std::abs(iy)) >= ShadowTable::kRadius && table_.covers(ix, iy)) {
      ++out_.shadowed;
      ++tableSaved_;
      return;
    }
  }
  if (u.isLattice && v.isLattice && hidden(e, v.lattice)) {
    ++out_.hidden;
    return;
  }
  tests_.push_back({ng, vi, vState, kSkip});
  if (immediate_ < deferAfter_) {
    ++immediate_;
    tests_.back().decision = testNow(e, vi);
  }
}

bool Search::hidden(const Expansion& e, const Vertex& v) const {
  const int64_t dx = int64_t{v.x} - e.u->lattice.x;
  const int64_t dy = int64_t{v.y} - e.u->lattice.y;
  for (const BoxShadow& s : shadows_)
    if (s.hides(dx, dy)) return true;
  return false;
}

// A test of this expansion; a blocked cell it finds becomes a blocked box whose shadow hides the
// candidates behind it from u (grown across the direction it is seen in, to hide more).
uint8_t Search::testNow(const Expansion& e, uint32_t vi) {
  const GraphVertex& u = *e.u;
  const GraphVertex& v = vertices_[vi];
  if (!u.isLattice || !v.isLattice) return visible(grid_, u, v) ? kVisible : kBlocked;
  Vertex cell{std::numeric_limits<int32_t>::min(), 0};
  if (lineOfSight(grid_, u.lattice, v.lattice, &cell)) return kVisible;
  if (cell.x != std::numeric_limits<int32_t>::min() && shadows_.size() < kMaxShadows) {
    const int64_t cx = 2 * int64_t{cell.x} + 1 - 2 * int64_t{u.lattice.x};
    const int64_t cy = 2 * int64_t{cell.y} + 1 - 2 * int64_t{u.lattice.y};
    const BlockedBox box = growBlockedBox(grid_, cell, std::abs(cy) >= std::abs(cx));
    BoxShadow shadow;
    if (shadow.make(box, u.lattice)) shadows_.push_back(shadow);
  }
  return kBlocked;
}

// The tests beyond the first deferAfter_ of an expansion, each into its own slot: spread over the
// pool when there are that many again (a rule on the input, never the thread count).
void Search::testDeferred(const Expansion& e) {
  if (immediate_ == tests_.size()) return;
  const size_t first = immediate_;
  auto test = [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i)
      tests_[i].decision = visible(grid_, *e.u, vertices_[tests_[i].vertex]) ? kVisible : kBlocked;
  };
  const size_t t = tests_.size() - first;
  if (pool_ && t >= deferAfter_) {
    const size_t workers = size_t{4} * pool_->size();
    pool_->parallelFor(first, tests_.size(), (t + workers - 1) / workers, test);
  } else {
    test(first, tests_.size());
  }
}

void Search::relax(const Expansion& e) {
  for (const Test& t : tests_) {
    if (t.decision != kVisible) continue;
    ++out_.edgesKept;
    if (t.g < g_[t.state]) {
      g_[t.state] = t.g;
      parent_[t.state] = e.state;
      open_.push({t.g + h_[t.vertex], t.g, t.state});
    }
  }
}

// Stopped early, a path to g already relaxed is kept: each of its edges was tested.
GraphSearch Search::result() {
  const uint32_t goal = base_[1];
  if (!closed_[goal] && !(out_.stopped && g_[goal] < std::numeric_limits<double>::infinity()))
    return out_;
  out_.found = true;
  for (uint32_t s = goal; s != kNoParent; s = parent_[s]) {
    out_.vertexPath.push_back(stateVertex_[s]);
    if (s == base_[0]) break;
  }
  std::reverse(out_.vertexPath.begin(), out_.vertexPath.end());
  return out_;
}

}  // namespace

GraphSearch searchGraph(const Grid& grid, const std::vector<GraphVertex>& vertices, double bound,
                        ThreadPool* pool, size_t parallelThreshold, size_t shadowThreshold,
                        const StopCondition& stop) {
  if (vertices.size() < 2) return {};
  Search search(grid, vertices, bound, pool, parallelThreshold, shadowThreshold);
  return search.run(stop);
}

std::vector<std::pair<size_t, size_t>> allEdges(const Grid& grid,
                                                const std::vector<GraphVertex>& vertices,
                                                ThreadPool* pool, size_t parallelThreshold) {
  const size_t n = vertices.size();
  std::vector<std::vector<size_t>> rows(n);
  auto row = [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) {
      const GraphVertex& a = vertices[i];
      for (size_t j = i + 1; j < n; ++j) {
        const GraphVertex& b = vertices[j];
        const double dx = b.pos.x - a.pos.x;
        const double dy = b.pos.y - a.pos.y;
        const int p = sign(dx) * sign(dy);
        if (!tangentAllows(a, p) || !tangentAllows(b, p)) continue;
        if (a.pinchMask && pinchWedge(a.pinchMask, dx, dy) < 0) continue;
        if (b.pinchMask && pinchWedge(b.pinchMask, -dx, -dy) < 0) continue;
        if (visible(grid, a, b)) rows[i].push_back(j);
      }
    }
  };
  if (pool && pool->size() > 1 && n >= parallelThreshold / 8)
    pool->parallelFor(0, n, 16, row);
  else
    row(0, n);
  std::vector<std::pair<size_t, size_t>> edges;
  for (size_t i = 0; i < n; ++i)
    for (size_t j : rows[i]) edges.emplace_back(i, j);
  return edges;
}

}  // namespace hvg::detail
