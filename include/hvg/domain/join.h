// Joining a point off the lattice to the lattice: which corners a path may enter the lattice
// through at an end that is not a lattice point (GridHVG's start and goal, hvgplus's ends).
#pragma once

#include <optional>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// The lattice vertices p can be joined to by a valid segment: the corners of the free cells whose
/// closure holds p that p sees. p itself first if it is a lattice point (and in a free cell's
/// closure), then the corners that are not pinches, nearest first, then the pinches, nearest
/// first; equal distances in Vertex order. Empty if p touches no free cell (also for NaN).
std::vector<Vertex> joinCandidates(const Grid& grid, const Point& p);

/// The vertex a lattice search starts from for p: p itself if it is a lattice point, else the
/// first of joinCandidates(grid, p) that is not a pinch; none if there is none.
std::optional<Vertex> joinVertex(const Grid& grid, const Point& p);

}  // namespace hvg
