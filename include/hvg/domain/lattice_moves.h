// Moves on the corner lattice: 8-connected, unit moves along cell edges and diagonal moves
// across cells, plus the pinch-wedge rule. See docs/geometry.md.
#pragma once

#include <cstdint>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// The eight lattice directions, counter-clockwise from east.
enum Direction : uint8_t { kE = 0, kNE, kN, kNW, kW, kSW, kS, kSE };

constexpr int kDirX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDirY[8] = {0, 1, 1, 1, 0, -1, -1, -1};

inline bool isDiagonal(int dir) { return (dir & 1) != 0; }
inline int opposite(int dir) { return (dir + 4) & 7; }

/// The move from v in direction dir is allowed by the cells beside it (a unit move needs a free
/// cell beside its edge, a diagonal move needs the cell it crosses free). Ignores the pinch rule.
bool canMove(const Grid& grid, const Vertex& v, int dir);

/// Which free wedge of a pinch vertex (mask from Grid::vertexMask) the direction (dx, dy) points
/// into: 0 or 1, or -1 if the vertex is no pinch or the direction points into a blocked cell.
/// Wedges are closed quadrants; each axis direction belongs to the wedge of the free cell it
/// borders.
int pinchWedge(uint8_t mask, double dx, double dy);

/// A path that arrived at v by a move in direction arrivedBy may leave it in direction leaveBy:
/// true unless v is a pinch and the two moves lie in different free wedges.
bool canTurn(const Grid& grid, const Vertex& v, int arrivedBy, int leaveBy);

}  // namespace hvg
