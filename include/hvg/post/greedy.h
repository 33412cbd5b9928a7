// Greedy post-processing (Botea, Mueller, Schaeffer 2004): drop the middle of three consecutive
// points while the first sees the third. See docs/baselines.md.
#pragma once

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/util/stop.h"

namespace hvg {

/// Repeats sweeps over the path, dropping the middle point of every three consecutive points
/// whose first sees the third (exact line of sight) unless that makes the path bend at a pinch
/// from one free wedge into the other, until a sweep drops nothing. Consecutive repeated points
/// are merged. The result is valid and never longer than the input (else the input is returned).
/// Throws hvg::Error if the input is empty or invalid (validatePath's message).
Path greedySmooth(const Grid& grid, const Path& path);

namespace post_detail {

/// greedySmooth, but no sweep starts once \p stop has fired (checked before each sweep): the
/// result is then the last whole sweep's, valid and never longer than the input
/// (stop.stopped() tells whether it fired). makePostProcessor("greedy") runs it.
Path greedySmoothUntil(const Grid& grid, const Path& path, const StopCondition& stop);

/// The path may bend at p (arriving from a, leaving to b): false only at a lattice pinch where
/// a and b lie in different free wedges.
bool bendAllowed(const Grid& grid, const Point& a, const Point& p, const Point& b);

/// Throws hvg::Error (naming the caller) unless the path is valid.
void requireValid(const Grid& grid, const Path& path, const char* caller);

/// The path without consecutive repeated points.
Path withoutRepeats(const Path& path);

}  // namespace post_detail

}  // namespace hvg
