#include "hvg/domain/join.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "hvg/domain/line_of_sight.h"
#include "hvg/geometry/length.h"

namespace hvg {

namespace {

struct Join {
  Vertex vertex;
  bool pinch;
  double distance;
};

// Lattice point first, then non-pinches, then nearer, then Vertex order.
bool joinsBefore(const Join& a, const Join& b) {
  return std::make_tuple(a.distance != 0.0, a.pinch, a.distance, a.vertex.y, a.vertex.x) <
         std::make_tuple(b.distance != 0.0, b.pinch, b.distance, b.vertex.y, b.vertex.x);
}

}  // namespace

std::vector<Vertex> joinCandidates(const Grid& grid, const Point& p) {
  if (!grid.inFreeClosure(p)) return {};  // also rules out NaN and far-away points
  const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
  std::vector<Join> joins;
  for (int cy = y0 - 1; cy <= y0; ++cy)
    for (int cx = x0 - 1; cx <= x0; ++cx) {
      if (grid.blocked(cx, cy) || p.x < cx || p.x > cx + 1 || p.y < cy || p.y > cy + 1) continue;
      for (int k = 0; k < 4; ++k) {
        const Vertex v{cx + (k & 1), cy + (k >> 1)};
        const bool seen =
            std::any_of(joins.begin(), joins.end(), [&v](const Join& j) { return j.vertex == v; });
        if (seen || !checkSegment(grid, p, toPoint(v)).valid()) continue;
        joins.push_back({v, grid.isPinch(v.x, v.y), distance(p, toPoint(v))});
      }
    }
  std::sort(joins.begin(), joins.end(), joinsBefore);
  std::vector<Vertex> vertices;
  vertices.reserve(joins.size());
  for (const Join& j : joins) vertices.push_back(j.vertex);
  return vertices;
}

std::optional<Vertex> joinVertex(const Grid& grid, const Point& p) {
  if (isLattice(p)) return toVertex(p);
  for (const Vertex& v : joinCandidates(grid, p))
    if (!grid.isPinch(v.x, v.y)) return v;
  return std::nullopt;
}

}  // namespace hvg
