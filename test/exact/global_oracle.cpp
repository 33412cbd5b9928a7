// The global oracle: A* (Euclidean heuristic) on the visibility graph of s, g, every convex corner
// and every pinch vertex (one node per free wedge), edges decided lazily by segmentValid. A path
// bends only at corners it is tangent to, so edges that cut into a corner's blocked cell (or its
// mirror) are skipped; at a pinch the path leaves by the wedge it came in by.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "exact.h"
#include "exact_internal.h"
#include "hvg/util/error.h"

namespace hvg::exact {

namespace {

struct Node {
  Point p;
  uint8_t mask = 0;
  int quadrant = -1;  // pinch: the free quadrant of this node's wedge; convex corner: blocked one
  bool pinch = false;
  bool corner = false;  // convex corner (a bend must be tangent)
};

// Direction (dx, dy) points strictly into quadrant q or its mirror.
bool cutsQuadrant(int q, double dx, double dy) {
  const double sx = (q & 1) ? 1.0 : -1.0;
  const double sy = (q & 2) ? 1.0 : -1.0;
  const double u = dx * sx, v = dy * sy;
  return (u > 0 && v > 0) || (u < 0 && v < 0);
}

}  // namespace

ExactPath globalShortestPath(const Grid& grid, const Point& s, const Point& g) {
  if (!inFreeClosureExact(grid, s))
    throw Error("globalShortestPath: the start is not on a free cell");
  if (!inFreeClosureExact(grid, g))
    throw Error("globalShortestPath: the goal is not on a free cell");
  ExactPath out;
  if (s == g) {
    out.found = true;
    out.path = {s};
    return out;
  }
  std::vector<Node> nodes;
  nodes.push_back({s, 0, -1, false, false});
  nodes.push_back({g, 0, -1, false, false});
  for (int y = 0; y <= grid.height(); ++y)
    for (int x = 0; x <= grid.width(); ++x) {
      const Point p{static_cast<double>(x), static_cast<double>(y)};
      if (p == s || p == g) continue;
      const uint8_t m = cellMask(grid, x, y);
      if (m != 0 && (m & (m - 1)) == 0) {
        int q = 0;
        while (!(m & (1 << q))) ++q;
        nodes.push_back({p, m, q, false, true});
      } else if (isPinchMask(m)) {
        for (int q = 0; q < 4; ++q)
          if (!(m & (1 << q))) nodes.push_back({p, m, q, true, false});
      }
    }
  // s or g at a pinch: no wedge constraint at the ends of the path.
  const size_t n = nodes.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<size_t> parent(n, n);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](size_t i) { return distance(nodes[i].p, g); };
  dist[0] = 0.0;
  open.push({h(0), 0});
  while (!open.empty()) {
    const size_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) break;
    const Node& nu = nodes[u];
    for (size_t v = 1; v < n; ++v) {
      if (closed[v]) continue;
      const Node& nv = nodes[v];
      if (nv.p == nu.p) continue;
      const double d = dist[u] + distance(nu.p, nv.p);
      if (!(d < dist[v])) continue;
      const double dx = nv.p.x - nu.p.x, dy = nv.p.y - nu.p.y;
      if (nu.pinch && freeQuadrantOf(nu.mask, dx, dy) != nu.quadrant) continue;
      if (nv.pinch && freeQuadrantOf(nv.mask, -dx, -dy) != nv.quadrant) continue;
      if (nu.corner && cutsQuadrant(nu.quadrant, dx, dy)) continue;
      if (nv.corner && cutsQuadrant(nv.quadrant, dx, dy)) continue;
      if (!segmentValid(grid, nu.p, nv.p)) continue;
      dist[v] = d;
      parent[v] = u;
      open.push({d + h(v), v});
    }
  }
  if (!closed[1]) return out;
  out.found = true;
  for (size_t v = 1; v != n; v = parent[v]) out.path.push_back(nodes[v].p);
  std::reverse(out.path.begin(), out.path.end());
  out.length = pathLength(out.path);
  return out;
}

}  // namespace hvg::exact
