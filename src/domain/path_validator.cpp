#include "hvg/domain/path_validator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "hvg/domain/lattice_moves.h"

namespace hvg {

namespace {

std::string fmtPoint(const Point& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

PathCheck fail(PathRule rule, size_t index, std::string message, SegmentCheck seg = {}) {
  PathCheck c;
  c.rule = rule;
  c.index = index;
  c.segment = seg;
  c.message = std::move(message);
  return c;
}

// A unit move between lattice points inside the map that the segment rules allow: along an edge
// with a free cell beside it, or across a free cell. (checkSegment's answer for such a segment;
// the common case of grid paths, decided without the walk. False says nothing.)
bool unitMoveAllowed(const Grid& grid, const Point& a, const Point& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  if (std::abs(dx) > 1.0 || std::abs(dy) > 1.0 || !isLattice(a) || !isLattice(b)) return false;
  if (a.x < 0 || a.y < 0 || b.x < 0 || b.y < 0 || std::max(a.x, b.x) > grid.width() ||
      std::max(a.y, b.y) > grid.height())
    return false;
  const int x = static_cast<int>(std::min(a.x, b.x));
  const int y = static_cast<int>(std::min(a.y, b.y));
  if (dy == 0) return grid.free(x, y) || grid.free(x, y - 1);
  if (dx == 0) return grid.free(x, y) || grid.free(x - 1, y);
  return grid.free(x, y);
}

}  // namespace

PathCheck validatePath(const Grid& grid, const Path& path) {
  if (path.empty()) return fail(PathRule::kEmpty, 0, "the path has no point");
  for (size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y))
      return fail(PathRule::kNotFinite, i,
                  "point " + std::to_string(i) + " has a coordinate that is not a finite number");
  if (!grid.inFreeClosure(path.front()))
    return fail(PathRule::kStartNotFree, 0,
                "the start " + fmtPoint(path.front()) + " is not on a free cell");
  if (!grid.inFreeClosure(path.back()))
    return fail(PathRule::kGoalNotFree, path.size() - 1,
                "the goal " + fmtPoint(path.back()) + " is not on a free cell");

  std::vector<size_t> at;  // indices of the points left once repeats are dropped
  for (size_t i = 0; i < path.size(); ++i)
    if (at.empty() || path[i] != path[at.back()]) at.push_back(i);

  for (size_t k = 1; k < at.size(); ++k) {
    const Point& a = path[at[k - 1]];
    const Point& b = path[at[k]];
    const size_t seg = at[k] - 1;
    // The one predicate decides; the walk only runs on a failure, for the report.
    const bool clear = unitMoveAllowed(grid, a, b) || lineOfSight(grid, a, b);
    if (!clear) {
      const SegmentCheck s = checkSegment(grid, a, b);
      const bool cross = s.rule == SegmentRule::kCrossesBlockedCell;
      std::string where = cross ? " at cell (" : " at (";
      where += std::to_string(s.x) + ", " + std::to_string(s.y) + ")";
      return fail(
          cross ? PathRule::kSegmentCrossesBlockedCell : PathRule::kSegmentBetweenBlockedCells, seg,
          "segment " + std::to_string(seg) + " " + fmtPoint(a) + " -> " + fmtPoint(b) + " " +
              describe(s.rule) + where,
          s);
    }
    if (k < 2 || !isLattice(a)) continue;
    // Pinch rule at a, entered from path[at[k - 2]] and left towards b.
    const int vx = static_cast<int>(a.x);
    const int vy = static_cast<int>(a.y);
    if (!grid.isPinch(vx, vy)) continue;
    const Point& before = path[at[k - 2]];
    const uint8_t m = grid.vertexMask(vx, vy);
    const int in = pinchWedge(m, before.x - a.x, before.y - a.y);
    const int out = pinchWedge(m, b.x - a.x, b.y - a.y);
    if (in != out)
      return fail(PathRule::kSqueezesThroughPinch, at[k - 1],
                  "point " + std::to_string(at[k - 1]) + " " + fmtPoint(a) +
                      " is a pinch (two blocked cells touching diagonally) and the path bends "
                      "there from one free wedge into the other");
  }
  return {};
}

PathCheck validatePath(const Grid& grid, const LatticePath& path) {
  return validatePath(grid, toPath(path));
}

}  // namespace hvg
