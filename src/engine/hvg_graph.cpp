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

}  // namespace

namespace {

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

constexpr int32_t kBucketSide = 16;
constexpr int32_t kRegionSide = 128;

// A box of lattice points and what lies in it: graph vertices (a bucket) or buckets (a region).
template <class Member>
struct Boxed {
  Vertex lo, hi;  // the box of the members
  std::vector<Member> members;
};
using Bucket = Boxed<uint32_t>;
using Region = Boxed<Bucket>;

void grow(Vertex& lo, Vertex& hi, const Vertex& a, const Vertex& b) {
  lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
  hi = {std::max(hi.x, b.x), std::max(hi.y, b.y)};
}

// The lattice vertices of V_HVG other than s and g in kBucketSide squares, the buckets in
// kRegionSide squares.
std::vector<Region> makeRegions(const std::vector<GraphVertex>& vertices) {
  struct Keyed {
    int32_t ry, rx, by, bx;
    uint32_t vi;
    bool operator<(const Keyed& o) const {
      return std::tie(ry, rx, by, bx, vi) < std::tie(o.ry, o.rx, o.by, o.bx, o.vi);
    }
  };
  std::vector<Keyed> keyed;
  for (size_t i = 2; i < vertices.size(); ++i) {
    const Vertex& v = vertices[i].lattice;
    keyed.push_back({v.y / kRegionSide, v.x / kRegionSide, v.y / kBucketSide, v.x / kBucketSide,
                     static_cast<uint32_t>(i)});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Region> regions;
  for (size_t i = 0; i < keyed.size(); ++i) {
    const Keyed& k = keyed[i];
    const Vertex& v = vertices[k.vi].lattice;
    const bool newRegion = i == 0 || k.ry != keyed[i - 1].ry || k.rx != keyed[i - 1].rx;
    if (newRegion) regions.push_back({v, v, {}});
    Region& r = regions.back();
    if (newRegion || k.by != keyed[i - 1].by || k.bx != keyed[i - 1].bx)
      r.members.push_back({v, v, {}});
    Bucket& b = r.members.back();
    grow(b.lo, b.hi, v, v);
    grow(r.lo, r.hi, v, v);
    b.members.push_back(k.vi);
  }
  return regions;
}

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

GraphSearch searchGraph(const Grid& grid, const std::vector<GraphVertex>& vertices, double bound,
                        ThreadPool* pool, size_t parallelThreshold, size_t shadowThreshold,
                        const StopCondition& stop) {
  GraphSearch out;
  const size_t n = vertices.size();
  if (n < 2) return out;
  // States: one per vertex, two for an intermediate pinch (one per free wedge).
  std::vector<uint32_t> base(n + 1);
  for (size_t i = 0; i < n; ++i) base[i + 1] = base[i] + (vertices[i].pinchMask ? 2U : 1U);
  const size_t states = base[n];
  std::vector<uint32_t> stateVertex(states);
  for (size_t i = 0; i < n; ++i)
    for (uint32_t s = base[i]; s < base[i + 1]; ++s) stateVertex[s] = static_cast<uint32_t>(i);

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> gval(states, inf);
  std::vector<double> h(n);
  for (size_t i = 0; i < n; ++i) {
    const double dx = vertices[1].pos.x - vertices[i].pos.x;
    const double dy = vertices[1].pos.y - vertices[i].pos.y;
    h[i] = std::sqrt(dx * dx + dy * dy);
  }
  std::vector<uint32_t> parent(states, std::numeric_limits<uint32_t>::max());
  std::vector<uint8_t> closed(states, 0);
  // Positions and rules as flat arrays: the candidate loop below is the engine's hot spot.
  std::vector<double> px(n);
  std::vector<double> py(n);
  for (size_t i = 0; i < n; ++i) {
    px[i] = vertices[i].pos.x;
    py[i] = vertices[i].pos.y;
  }
  auto fullyClosed = [&](uint32_t vi) {
    for (uint32_t st = base[vi]; st < base[vi + 1]; ++st)
      if (!closed[st]) return false;
    return true;
  };
  // Candidate vertices in increasing index order; fully closed ones are dropped now and then.
  std::vector<uint32_t> alive;
  alive.reserve(n);
  for (size_t i = 1; i < n; ++i) alive.push_back(static_cast<uint32_t>(i));
  size_t closedSinceCompaction = 0;
  // Large graphs: the lattice vertices (other than s and g) in square buckets, and the shadows
  // around each expanded vertex, so that buckets hidden behind nearby blocked cells are not even
  // iterated (docs/algorithm.md, "Shadows and buckets").
  bool useShadows = n >= shadowThreshold;
  // Shadows cost about as much per expansion as a hundred candidates; where they hide few
  // (open maps) they are switched off after a trial. The choice depends on the input only.
  constexpr size_t kTrialExpansions = 16;
  constexpr size_t kMinSavedPerExpansion = 64;
  size_t shadowExpansions = 0;
  size_t shadowSaved = 0;
  size_t closedVertices = 1;  // s
  ShadowTable shadows;
  std::vector<Region> regions = useShadows ? makeRegions(vertices) : std::vector<Region>{};
  std::vector<uint32_t> chosen;
  if (useShadows) chosen.reserve(n);

  std::priority_queue<HeapEntry, std::vector<HeapEntry>, HeapOrder> open;
  const uint32_t startState = base[0];
  const uint32_t goalState = base[1];
  gval[startState] = 0.0;
  open.push({h[0], 0.0, startState});

  // Line-of-sight tests of one expansion go to the pool when there are at least parallelTests
  // of them: smaller fan-outs lost to one thread on 2 cores (docs/concurrency.md).
  const bool parallel = pool && pool->size() > 1;
  const size_t workers = parallel ? size_t{4} * pool->size() : 1;
  const size_t parallelTests = std::max<size_t>(1, parallelThreshold * 4);
  // The tests of one expansion, in candidate order.
  struct Test {
    double g;         // g(u) + |uv|
    uint32_t vertex;  // v
    uint32_t state;   // v's state (its wedge for a pinch)
    uint8_t decision;
  };
  std::vector<Test> tests;
  tests.reserve(n);
  constexpr int64_t kR = ShadowTable::kRadius;

  double graphMicros = 0.0;
  const auto searchStart = Clock::now();
  while (!open.empty()) {
    if (stop.poll(4)) {
      out.stopped = true;
      break;
    }
    const HeapEntry top = open.top();
    open.pop();
    if (closed[top.state] || top.g != gval[top.state]) continue;
    closed[top.state] = 1;
    if (stateVertex[top.state] != 0 && fullyClosed(stateVertex[top.state])) ++closedVertices;
    if (top.state == goalState) break;
    ++out.expanded;
    const uint32_t uState = top.state;
    const size_t ui = stateVertex[uState];
    const GraphVertex& u = vertices[ui];
    const int uWedge = u.pinchMask ? static_cast<int>(uState - base[ui]) : -1;
    const double gu = top.g;
    const double ux = u.pos.x;
    const double uy = u.pos.y;
    const double goalG = gval[goalState];
    const double limit = std::min(bound, goalG);
    const bool limitStrict = goalG <= bound;  // equal to the goal's g cannot improve it
    // Far above the rounding of any g, h or |uv| of this search (all at most about the bound).
    const double margin = 1e-9 * (bound + 1.0);
    const auto t0 = Clock::now();

    const bool inShadow = useShadows && u.isLattice;
    const std::vector<uint32_t>* candidates = &alive;
    if (inShadow) {
      shadows.compute(grid, u.lattice);
      chosen.clear();
      if (!fullyClosed(1)) chosen.push_back(1);
      // A box is skipped when all of it is at Chebyshev distance >= kRadius and hidden.
      auto hidden = [&](const Vertex& lo, const Vertex& hi) {
        const int64_t x0 = lo.x - u.lattice.x;
        const int64_t y0 = lo.y - u.lattice.y;
        const int64_t x1 = hi.x - u.lattice.x;
        const int64_t y1 = hi.y - u.lattice.y;
        return std::max(std::max(x0, -x1), std::max(y0, -y1)) >= kR &&
               shadows.coversBox(x0, y0, x1, y1);
      };
      for (size_t ri = 0; ri < regions.size();) {
        Region& region = regions[ri];
        if (!hidden(region.lo, region.hi)) {
          std::vector<Bucket>& bs = region.members;
          for (size_t bi = 0; bi < bs.size();) {
            Bucket& bk = bs[bi];
            if (!hidden(bk.lo, bk.hi))
              for (size_t k = 0; k < bk.members.size();) {
                if (fullyClosed(bk.members[k])) {
                  bk.members[k] = bk.members.back();
                  bk.members.pop_back();
                } else {
                  chosen.push_back(bk.members[k++]);
                }
              }
            if (bk.members.empty()) {
              if (&bk != &bs.back()) bk = std::move(bs.back());
              bs.pop_back();
            } else {
              ++bi;
            }
          }
        }
        if (region.members.empty()) {
          if (&region != &regions.back()) region = std::move(regions.back());
          regions.pop_back();
        } else {
          ++ri;
        }
      }
      candidates = &chosen;
      ++shadowExpansions;
      shadowSaved += n - closedVertices - chosen.size();
    } else if (++closedSinceCompaction * 8 > alive.size()) {
      alive.erase(std::remove_if(alive.begin(), alive.end(), fullyClosed), alive.end());
      closedSinceCompaction = 0;
    }
    const std::vector<uint32_t>& cand = *candidates;
    const size_t m = cand.size();
    out.candidates += m;

    // Filter every candidate edge of u (tangent, wedge, bounds, shadows) on this thread: cheap,
    // and it leaves the line-of-sight tests, in candidate order.
    tests.clear();
    size_t hidden = 0;
    {
      // Local copies: the compiler cannot keep vector members in registers across the stores.
      const uint32_t* const candAt = cand.data();
      const double* const pxAt = px.data();
      const double* const pyAt = py.data();
      const double* const hAt = h.data();
      const double* const gAt = gval.data();
      const uint8_t* const closedAt = closed.data();
      const uint32_t* const baseAt = base.data();
      const GraphVertex* const vAt = vertices.data();
      for (size_t k = 0; k < m; ++k) {
        const size_t vi = candAt[k];
        if (vi == ui) continue;
        const double dx = pxAt[vi] - ux;
        const double dy = pyAt[vi] - uy;
        const int p = sign(dx) * sign(dy);
        const GraphVertex& v = vAt[vi];
        if (!tangentAllows(u, p) || !tangentAllows(v, p)) continue;
        if (uWedge >= 0 && pinchWedge(u.pinchMask, dx, dy) != uWedge) continue;
        uint32_t vState = baseAt[vi];
        if (v.pinchMask) {
          const int w = pinchWedge(v.pinchMask, -dx, -dy);
          if (w < 0) continue;
          vState += static_cast<uint32_t>(w);
        }
        if (closedAt[vState]) continue;
        // Without the square root: |uv| is well beyond the slack left below g(v) and the
        // limit, so the exact test below would skip it too (the margin covers any rounding).
        const double d2 = dx * dx + dy * dy;
        const double slack = std::min(gAt[vState], limit - hAt[vi]) - gu + margin;
        if (slack <= 0.0 || d2 > slack * slack) continue;
        const double ng = gu + std::sqrt(d2);
        const double f = ng + hAt[vi];
        if (ng >= gAt[vState] || f > limit || (limitStrict && f >= limit)) continue;
        if (inShadow && v.isLattice) {
          const int64_t ix = v.lattice.x - u.lattice.x;
          const int64_t iy = v.lattice.y - u.lattice.y;
          if (std::max(std::abs(ix), std::abs(iy)) >= kR && shadows.covers(ix, iy)) {
            ++hidden;
            continue;
          }
        }
        tests.push_back({ng, static_cast<uint32_t>(vi), vState, kSkip});
      }
    }
    // The tests: each writes its own slot. Spread over the pool only when there are enough of
    // them to pay for waking a worker (a rule on the input, not on the thread count).
    const size_t t = tests.size();
    auto test = [&](size_t lo, size_t hi) {
      for (size_t i = lo; i < hi; ++i)
        tests[i].decision = visible(grid, u, vertices[tests[i].vertex]) ? kVisible : kBlocked;
    };
    if (parallel && t >= parallelTests)
      pool->parallelFor(0, t, (t + workers - 1) / workers, test);
    else
      test(0, t);
    out.edgesTested += t;
    graphMicros += micros(t0, Clock::now());
    if (inShadow) {
      shadowSaved += hidden;
      out.shadowed += hidden;
      if (shadowExpansions == kTrialExpansions &&
          shadowSaved < kMinSavedPerExpansion * kTrialExpansions) {
        useShadows = false;
        alive.erase(std::remove_if(alive.begin(), alive.end(), fullyClosed), alive.end());
      }
    }

    for (const Test& e : tests) {
      if (e.decision != kVisible) continue;
      ++out.edgesKept;
      if (e.g < gval[e.state]) {
        gval[e.state] = e.g;
        parent[e.state] = uState;
        open.push({e.g + h[e.vertex], e.g, e.state});
      }
    }
  }
  out.graphMicros = graphMicros;
  out.searchMicros = std::max(0.0, micros(searchStart, Clock::now()) - graphMicros);

  // Stopped early, a path to g already relaxed is kept: each of its edges was tested.
  if (!closed[goalState] && !(out.stopped && gval[goalState] < inf)) return out;
  out.found = true;
  for (uint32_t s = goalState; s != std::numeric_limits<uint32_t>::max(); s = parent[s]) {
    out.vertexPath.push_back(stateVertex[s]);
    if (s == startState) break;
  }
  std::reverse(out.vertexPath.begin(), out.vertexPath.end());
  return out;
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
