// ANYA on the corner lattice. A node is a root (a lattice point: the start or a convex corner)
// and an interval of points on one row, all visible from the root. Cone nodes (root off the row)
// are projected one strip of cells further; flat nodes (root on the row) are maximal runs along
// the row. Turning points are convex corners only: a taut path never bends at a pinch, and never
// passes through one. The rules and their derivation are in docs/baselines.md.
#include "hvg/search/anya.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hvg/search/lattice.h"
#include "hvg/util/error.h"

namespace hvg {

using search_detail::RealEntry;

namespace {

using Slope = Anya::Slope;
constexpr double kEps = 1e-11;

// Numerators and denominators are bounded by the grid's sides (at most 2^20, see Grid), so the
// cross products fit in int64 with room to spare.
int cmp(const Slope& a, const Slope& b) {
  const int64_t l = a.n * b.d;
  const int64_t r = b.n * a.d;
  return (l > r) - (l < r);
}

int64_t floorDiv(int64_t a, int64_t b) {  // b > 0
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
int64_t ceilDiv(int64_t a, int64_t b) { return -floorDiv(-a, b); }

// Free-cell runs of one row of cells, read through the grid's word view 64 cells at a time
// (cells outside the map read blocked, so every scan ends).
struct Rows {
  const Grid& grid;
  bool rowOutside(int cy) const { return cy < 0 || cy >= grid.height(); }
  // Smallest x' >= x with cell (x', cy) blocked (x <= W).
  int nextBlocked(int cy, int x) const {
    const Grid::LineView row = grid.row(cy);
    for (int base = x;; base += 64)
      if (const uint64_t w = row.word(base)) return base + __builtin_ctzll(w);
  }
  // Largest x' <= x with cell (x', cy) blocked (x >= -1; cell -1 is outside, so blocked).
  int prevBlocked(int cy, int x) const {
    const Grid::LineView row = grid.row(cy);
    for (int top = x;; top -= 64)  // cells top - 63 .. top, cell top in bit 63
      if (const uint64_t w = row.word(top - 63)) return top - __builtin_clzll(w);
  }
  // Smallest x' >= x with cell (x', cy) free, or W if none below W.
  int nextFree(int cy, int x) const {
    const Grid::LineView row = grid.row(cy);
    for (int base = std::max(x, 0); base < grid.width(); base += 64)
      if (const uint64_t w = ~row.word(base))
        return std::min(base + __builtin_ctzll(w), grid.width());
    return grid.width();
  }
};

}  // namespace

Anya::Anya(const Grid& grid) : grid_(grid) {
  search_detail::checkVertexLimit(grid, "anya", kMaxVerticesLog2);
}

double Anya::heuristic(const Node& n) const {
  const double rx = n.root.x, ry = n.root.y, gx = goal_.x, gy = goal_.y, y = n.row;
  if (n.dir == 0) {
    const double px = std::clamp(rx, static_cast<double>(n.lo.n), static_cast<double>(n.hi.n));
    return std::abs(px - rx) + std::hypot(gx - px, gy - y);
  }
  const double dist = std::abs(y - ry);
  const double xlo = rx + static_cast<double>(n.lo.n) / static_cast<double>(n.lo.d) * dist;
  const double xhi = rx + static_cast<double>(n.hi.n) / static_cast<double>(n.hi.d) * dist;
  // Mirror the goal across the row when it lies on the root's side.
  const double ty = (gy - y) * n.dir >= 0 ? gy : 2 * y - gy;
  const double t = (y - ry) / (ty - ry);
  const double px = std::clamp(rx + t * (gx - rx), xlo, xhi);
  return std::hypot(px - rx, y - ry) + std::hypot(gx - px, gy - y);
}

void Anya::pushNode(const Node& n, double h) {
  nodes_.push(n);
  const uint32_t i = static_cast<uint32_t>(nodes_.size() - 1);
  open_.push({n.g + h, n.g, i});
  ++generated_;
}

bool Anya::acceptRoot(const Vertex& c, double g) {
  // Root-level pruning: a root is kept only when reached strictly shorter than before. A second
  // arrival with the same length from another direction adds nothing: through a convex corner
  // the non-taut continuations of one arrival are strictly beaten elsewhere (docs/baselines.md).
  const size_t i =
      static_cast<size_t>(c.y) * static_cast<size_t>(grid_.width() + 1) + static_cast<size_t>(c.x);
  if (!roots_.isSet(i) || g < roots_.get(i) - kEps) {
    roots_.set(i, g);
    return true;
  }
  return false;
}

void Anya::addCone(const Vertex& root, double g, int32_t parent, int32_t row, int dir, Slope lo,
                   bool loClosed, Slope hi, bool hiClosed) {
  const int c = cmp(lo, hi);
  if (c > 0 || (c == 0 && !(loClosed && hiClosed))) return;
  Node n;
  n.root = root;
  n.g = g;
  n.parent = parent;
  n.row = row;
  n.dir = static_cast<int8_t>(dir);
  n.lo = lo;
  n.hi = hi;
  n.loClosed = loClosed;
  n.hiClosed = hiClosed;
  pushNode(n, heuristic(n));
  if (row != goal_.y) return;
  const int64_t dist = std::abs(static_cast<int64_t>(row) - root.y);
  const Slope sg{static_cast<int64_t>(goal_.x) - root.x, dist};
  const int a = cmp(lo, sg);
  const int b = cmp(sg, hi);
  if ((a < 0 || (a == 0 && loClosed)) && (b < 0 || (b == 0 && hiClosed))) {
    Node gn = n;
    gn.goal = true;
    gn.parent = static_cast<int32_t>(nodes_.size() - 1);
    gn.g = g + distance(root, goal_);
    pushNode(gn, 0.0);
  }
}

void Anya::addFlat(const Vertex& root, double g, int32_t parent, int32_t xlo, int32_t xhi) {
  if (xlo == xhi) return;  // only the root itself
  Node n;
  n.root = root;
  n.g = g;
  n.parent = parent;
  n.row = root.y;
  n.dir = 0;
  n.lo = Slope{xlo, 1};
  n.hi = Slope{xhi, 1};
  pushNode(n, heuristic(n));
  if (root.y == goal_.y && goal_.x >= xlo && goal_.x <= xhi) {
    Node gn = n;
    gn.goal = true;
    gn.parent = static_cast<int32_t>(nodes_.size() - 1);
    gn.g = g + distance(root, goal_);
    pushNode(gn, 0.0);
  }
}

int32_t Anya::flatEnd(const Vertex& from, int step) const {
  // Walk the row while the next edge has a free cell beside it; stop on a pinch (reachable, not
  // passable).
  int x = from.x;
  const int y = from.y;
  while (true) {
    const int cx = step > 0 ? x : x - 1;
    if (grid_.blocked(cx, y) && grid_.blocked(cx, y - 1)) return x;
    x += step;
    if (grid_.isPinch(x, y)) return x;
  }
}

void Anya::turnFromFlatCorner(uint32_t m, const Vertex& root, double rootG, const Vertex& c,
                              int step) {
  // c is a convex corner on a flat interval travelled in direction step; the blocked cell behind
  // it above (below) lets the path turn up (down) around it.
  const Rows rows{grid_};
  const int behind = step > 0 ? c.x - 1 : c.x;
  const int ahead = step > 0 ? c.x : c.x - 1;
  for (int dir = 1; dir >= -1; dir -= 2) {
    const int cy = dir > 0 ? c.y : c.y - 1;  // the strip the turn goes into
    if (!grid_.blocked(behind, cy)) continue;
    const double g = rootG + distance(root, c);
    if (!acceptRoot(c, g)) continue;
    if (step > 0) {
      const int k2 = rows.nextBlocked(cy, ahead) - 1;
      addCone(c, g, static_cast<int32_t>(m), c.y + dir, dir, {0, 1}, true, {k2 + 1 - c.x, 1}, true);
    } else {
      const int k1 = rows.prevBlocked(cy, ahead) + 1;
      addCone(c, g, static_cast<int32_t>(m), c.y + dir, dir, {k1 - c.x, 1}, true, {0, 1}, true);
    }
  }
}

void Anya::expandFlat(uint32_t m) {
  const Node n = nodes_[m];
  const int step = n.lo.n >= n.root.x ? 1 : -1;
  for (int x = n.lo.n; x <= n.hi.n; ++x) {
    if (x == n.root.x || !grid_.isConvexCorner(x, n.row)) continue;
    turnFromFlatCorner(m, n.root, n.g, {x, n.row}, step);
  }
}

void Anya::expandCone(uint32_t m) {
  const Node n = nodes_[m];
  const Rows rows{grid_};
  const Vertex r = n.root;
  const int y = n.row;
  const int d = n.dir;  // NOLINT(bugprone-signed-char-misuse): a sign, -1, 0 or +1
  const int64_t dist = std::abs(static_cast<int64_t>(y) - r.y);
  const int beyond = d > 0 ? y : y - 1;  // the strip of cells between row y and row y + d
  const int before = d > 0 ? y - 1 : y;
  const int next = y + d;
  const int32_t self = static_cast<int32_t>(m);
  const Slope nlo = n.lo, nhi = n.hi;

  // x of a slope on row y, when it is an integer.
  auto latticeX = [&](const Slope& s, int64_t& x) {
    const int64_t num = s.n * dist;
    if (num % s.d != 0) return false;
    x = r.x + num / s.d;
    return true;
  };

  // Turns at a closed lattice endpoint c whose blocked cell is in the strip before the row: the
  // path bends around it, along the row (flat) and into the next strip (cone).
  auto turnAtEndpoint = [&](const Slope& s) {
    int64_t kx;
    if (!latticeX(s, kx)) return;
    const int k = static_cast<int>(kx);
    if (!grid_.isConvexCorner(k, y)) return;
    const Vertex c{k, y};
    if (grid_.blocked(k - 1, before) && s.n <= 0) {
      const double g = n.g + distance(r, c);
      if (!acceptRoot(c, g)) return;
      const int k1 = rows.prevBlocked(beyond, k - 1) + 1;
      addCone(c, g, self, next, d, {k1 - k, 1}, true, s, true);
      addFlat(c, g, self, flatEnd(c, -1), k);
    } else if (grid_.blocked(k, before) && s.n >= 0) {
      const double g = n.g + distance(r, c);
      if (!acceptRoot(c, g)) return;
      const int k2 = rows.nextBlocked(beyond, k) - 1;
      addCone(c, g, self, next, d, s, true, {k2 + 1 - k, 1}, true);
      addFlat(c, g, self, k, flatEnd(c, 1));
    }
  };
  if (n.loClosed) turnAtEndpoint(nlo);
  if (n.hiClosed && (cmp(nlo, nhi) != 0 || !n.loClosed)) turnAtEndpoint(nhi);

  // Observable successors (same root, one strip further) and turns at convex corners whose
  // blocked cell is in that strip.
  const int64_t xlo = floorDiv(r.x * nlo.d + nlo.n * dist, nlo.d);
  const int64_t xloNext = floorDiv(r.x * nlo.d + nlo.n * (dist + 1), nlo.d);
  const int64_t xhi = ceilDiv(r.x * nhi.d + nhi.n * dist, nhi.d);
  const int64_t xhiNext = ceilDiv(r.x * nhi.d + nhi.n * (dist + 1), nhi.d);
  const int cmin = static_cast<int>(std::max<int64_t>(-1, std::min(xlo, xloNext) - 1));
  const int cmax = static_cast<int>(std::min<int64_t>(grid_.width(), std::max(xhi, xhiNext)));
  if (rows.rowOutside(beyond)) return;

  auto inInterval = [&](const Slope& s) {
    const int a = cmp(nlo, s);
    const int b = cmp(s, nhi);
    return (a < 0 || (a == 0 && n.loClosed)) && (b < 0 || (b == 0 && n.hiClosed));
  };
  // Open the endpoint if it is a pinch on row y (a ray cannot pass through one).
  auto passable = [&](const Slope& s) {
    int64_t kx;
    return !latticeX(s, kx) || !grid_.isPinch(static_cast<int>(kx), y);
  };

  int x = std::max(cmin, 0);
  int k1;
  if (!grid_.blocked(x, beyond))
    k1 = rows.prevBlocked(beyond, x) + 1;
  else
    k1 = rows.nextFree(beyond, x);
  while (k1 < grid_.width() && k1 <= cmax) {
    const int k2 = rows.nextBlocked(beyond, k1) - 1;
    // Rays crossing row y at p and row y + d at q with both in [k1, k2 + 1].
    const int64_t a = static_cast<int64_t>(k1) - r.x;
    const int64_t b = static_cast<int64_t>(k2) + 1 - r.x;
    const Slope runLo = a >= 0 ? Slope{a, dist} : Slope{a, dist + 1};
    const Slope runHi = b >= 0 ? Slope{b, dist + 1} : Slope{b, dist};
    Slope lo = nlo, hi = nhi;
    bool loC = n.loClosed, hiC = n.hiClosed;
    const int cl = cmp(runLo, lo);
    if (cl > 0) {
      lo = runLo;
      loC = true;
    }
    const int ch = cmp(runHi, hi);
    if (ch < 0) {
      hi = runHi;
      hiC = true;
    }
    loC = loC && passable(lo);
    hiC = hiC && passable(hi);
    addCone(r, n.g, n.parent, next, d, lo, loC, hi, hiC);

    // The run's left end: a convex corner c = (k1, y) with its blocked cell up-left (beyond);
    // rays through c heading right are cut, and the path may turn left around c.
    if (a > 0 && grid_.isConvexCorner(k1, y)) {
      const Slope sc{a, dist};
      if (inInterval(sc)) {
        const Vertex c{k1, y};
        const double g = n.g + distance(r, c);
        if (acceptRoot(c, g)) {
          Slope top = sc;
          const Slope runEnd{static_cast<int64_t>(k2) + 1 - k1, 1};
          if (cmp(runEnd, top) < 0) top = runEnd;
          addCone(c, g, self, next, d, {0, 1}, true, top, true);
        }
      }
    }
    if (b < 0 && grid_.isConvexCorner(k2 + 1, y)) {
      const Slope sc{b, dist};
      if (inInterval(sc)) {
        const Vertex c{k2 + 1, y};
        const double g = n.g + distance(r, c);
        if (acceptRoot(c, g)) {
          Slope bottom = sc;
          const Slope runStart{static_cast<int64_t>(k1) - (k2 + 1), 1};
          if (cmp(runStart, bottom) > 0) bottom = runStart;
          addCone(c, g, self, next, d, bottom, true, {0, 1}, true);
        }
      }
    }
    if (k2 + 2 > cmax) break;
    k1 = rows.nextFree(beyond, k2 + 2);
  }
}

SearchResult Anya::search(const Vertex& start, const Vertex& goal, const StopCondition& stop) {
  const search_detail::InUseGuard busy(inUse_, name());
  search_detail::checkEndpoint(grid_, start, "start", name());
  search_detail::checkEndpoint(grid_, goal, "goal", name());
  SearchResult result;
  if (start == goal) {
    result.found = true;
    result.path = {start};
    return result;
  }
  const size_t vertices =
      static_cast<size_t>(grid_.width() + 1) * static_cast<size_t>(grid_.height() + 1);
  if (roots_.size() != vertices) roots_.resize(vertices);
  roots_.nextQuery();
  goal_ = goal;
  nodes_.clear();
  open_.clear();
  generated_ = 0;
  acceptRoot(start, 0.0);

  // The start: every direction. Flat runs both ways, and cones into the strips above and below.
  const Rows rows{grid_};
  addFlat(start, 0.0, -1, start.x, flatEnd(start, 1));
  addFlat(start, 0.0, -1, flatEnd(start, -1), start.x);
  for (int d = 1; d >= -1; d -= 2) {
    const int cy = d > 0 ? start.y : start.y - 1;
    const bool left = grid_.free(start.x - 1, cy);
    const bool right = grid_.free(start.x, cy);
    if (!left && !right) continue;
    const int64_t lo = left ? rows.prevBlocked(cy, start.x - 1) + 1 - start.x : 0;
    const int64_t hi = right ? rows.nextBlocked(cy, start.x) - start.x : 0;
    addCone(start, 0.0, -1, start.y + d, d, {lo, 1}, true, {hi, 1}, true);
  }

  const uint32_t w = static_cast<uint32_t>(grid_.width() + 1);
  int32_t goalNode = -1;
  while (!open_.empty()) {
    if (stop.poll(64)) {
      result.stopped = true;
      break;
    }
    const RealEntry e = open_.pop();
    const Node& n = nodes_[e.node];
    if (n.goal) {
      goalNode = static_cast<int32_t>(e.node);
      break;
    }
    const size_t ri = static_cast<size_t>(n.root.y) * w + static_cast<size_t>(n.root.x);
    if (n.g > roots_.get(ri) + kEps) continue;  // the root was reached shorter since
    ++result.expanded;
    if (n.dir == 0)
      expandFlat(e.node);
    else
      expandCone(e.node);
  }
  result.generated = generated_;
  if (goalNode < 0) return result;
  result.found = true;
  result.path.push_back(goal);
  for (int32_t i = nodes_[static_cast<size_t>(goalNode)].parent; i >= 0;
       i = nodes_[static_cast<size_t>(i)].parent) {
    const Vertex v = nodes_[static_cast<size_t>(i)].root;
    if (result.path.back() != v) result.path.push_back(v);
  }
  if (result.path.back() != start) result.path.push_back(start);
  std::reverse(result.path.begin(), result.path.end());
  result.length = pathLength(result.path);
  return result;
}

}  // namespace hvg
