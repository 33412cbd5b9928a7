// Exact segment validity ("line of sight") on a Grid. See docs/geometry.md for the rules.
#pragma once

#include <cstdint>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// Which rule a segment breaks.
enum class SegmentRule : uint8_t {
  kValid,
  kNotFinite,            ///< an endpoint has a NaN or infinite coordinate
  kCrossesBlockedCell,   ///< rule (a): it meets the interior of a blocked cell
  kBetweenBlockedCells,  ///< rule (b): it passes between two blocked cells (shared edge, border,
                         ///< pinch)
};

/// A short English description of the rule.
const char* describe(SegmentRule rule);

/// The verdict on one segment. For kCrossesBlockedCell, (x, y) is the blocked cell met first
/// along the walk; for kBetweenBlockedCells it is the lattice vertex at (or the lower-left end
/// of the unit edge along) which the segment passes between blocked cells.
struct SegmentCheck {
  /// The rule broken, or kValid.
  SegmentRule rule = SegmentRule::kValid;
  /// Where, x (see above).
  int x = 0;
  /// Where, y (see above).
  int y = 0;
  /// True if no rule is broken.
  bool valid() const { return rule == SegmentRule::kValid; }
  /// valid().
  explicit operator bool() const { return valid(); }
};

/// Exact check between lattice vertices (integer arithmetic).
SegmentCheck checkSegment(const Grid& grid, const Vertex& a, const Vertex& b);
/// Exact check between arbitrary points (CGAL's filtered exact orientation predicate).
SegmentCheck checkSegment(const Grid& grid, const Point& a, const Point& b);

inline bool lineOfSight(const Grid& grid, const Vertex& a, const Vertex& b) {
  return checkSegment(grid, a, b).valid();
}
inline bool lineOfSight(const Grid& grid, const Point& a, const Point& b) {
  return checkSegment(grid, a, b).valid();
}

}  // namespace hvg
