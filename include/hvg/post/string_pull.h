// String pulling: the funnel algorithm through the corridor of cells a grid path visits, widened
// around every vertex where the pulled string would still turn in free space. See
// docs/baselines.md.
#pragma once

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/util/stop.h"

namespace hvg {

/// Pulls a grid path (lattice points joined by horizontal, vertical or 45-degree segments, e.g. an
/// A* path) taut: the shortest path through the corridor of free cells the path visits (exact
/// integer orientation tests), where the corridor is re-routed around any lattice vertex with four
/// free cells at which the string turns, until the string turns only at obstacle corners. Loops
/// of the corridor are cut. The result is valid and never longer than the input (else the input,
/// without repeated points, is returned). Throws hvg::Error if the input is empty, invalid, or not
/// a grid path.
Path stringPull(const Grid& grid, const Path& path);

namespace post_detail {

/// stringPull, but no re-routing round starts once \p stop has fired (checked before each
/// round): the result is then the string of the last whole round if it is valid and not
/// longer than the input, else the input (stop.stopped() tells whether it fired).
/// makePostProcessor("stringpull") runs it.
Path stringPullUntil(const Grid& grid, const Path& path, const StopCondition& stop);

}  // namespace post_detail

}  // namespace hvg
