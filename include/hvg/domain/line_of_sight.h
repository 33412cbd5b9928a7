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

/// The one segment predicate: checkSegment(grid, a, b).valid(), decided faster. Between lattice
/// vertices inside the map: one word-level test per strip of cells the segment crosses and a
/// look at each lattice vertex it passes through (integers only). Theta*, Lazy Theta*, HVG and
/// the validator call it.
bool lineOfSight(const Grid& grid, const Vertex& a, const Vertex& b);
/// lineOfSight(grid, a, b); when the answer is false because the segment meets the interior of
/// a blocked cell and blockedCell is not null, *blockedCell is set to one such cell (the first a
/// strip test found; the segment may meet others nearer an end). Otherwise *blockedCell is left
/// unchanged.
bool lineOfSight(const Grid& grid, const Vertex& a, const Vertex& b, Vertex* blockedCell);
/// As lineOfSight(grid, Vertex, Vertex) when both points are lattice vertices; otherwise points
/// sampled along the segment in doubles reject most blocked segments (a sample well inside a
/// blocked cell proves rule (a)), and the exact walk of checkSegment decides the rest.
bool lineOfSight(const Grid& grid, const Point& a, const Point& b);

}  // namespace hvg
