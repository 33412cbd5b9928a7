// The path validator: every part of hvg checks its inputs and outputs with it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hvg/domain/grid.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// Which rule a path breaks.
enum class PathRule : uint8_t {
  kValid,
  kEmpty,                       ///< the path has no point
  kNotFinite,                   ///< a point has a NaN or infinite coordinate
  kStartNotFree,                ///< the start is not in the closure of a free cell
  kGoalNotFree,                 ///< the goal is not in the closure of a free cell
  kSegmentCrossesBlockedCell,   ///< a segment meets the interior of a blocked cell
  kSegmentBetweenBlockedCells,  ///< a segment passes between two blocked cells
  kSqueezesThroughPinch,        ///< the path bends at a pinch from one free wedge into the other
};

/// The verdict on a path. index is the segment (points index and index + 1) or the point at
/// fault; message() says it all in one English sentence.
struct PathCheck {
  /// The rule broken, or kValid.
  PathRule rule = PathRule::kValid;
  /// The segment or point at fault.
  size_t index = 0;
  SegmentCheck segment;  ///< details when a segment is at fault
  std::string message;   ///< empty when valid
  /// True if no rule is broken.
  bool valid() const { return rule == PathRule::kValid; }
  /// valid().
  explicit operator bool() const { return valid(); }
};

/// Checks a polyline against the rules of docs/geometry.md. Repeated consecutive points are
/// allowed (zero-length segments are ignored).
PathCheck validatePath(const Grid& grid, const Path& path);
PathCheck validatePath(const Grid& grid, const LatticePath& path);

}  // namespace hvg
