// Helpers shared by the oracles' translation units (not part of the oracle API).
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::exact {

/// Blocked cells around lattice vertex (x, y): bit 1 SW, 2 SE, 4 NW, 8 NE.
uint8_t cellMask(const Grid& grid, int x, int y);
/// Exactly two blocked cells, touching diagonally.
bool isPinchMask(uint8_t mask);
/// The free quadrant (0 SW, 1 SE, 2 NW, 3 NE) that direction (dx, dy) from a vertex points into;
/// an axis direction belongs to a free cell beside it (the first free of the two). -1 if none.
int freeQuadrantOf(uint8_t mask, double dx, double dy);
/// The point is in the closure of a free cell.
bool inFreeClosureExact(const Grid& grid, const Point& p);
/// Lattice points strictly inside segment ab, ordered from a to b (exact collinearity).
std::vector<Vertex> latticePointsInside(const Point& a, const Point& b);

}  // namespace hvg::exact
