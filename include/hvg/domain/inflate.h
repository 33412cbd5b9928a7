// Inflation of a grid for a disc robot of radius R (cells): the grid whose free cells are exactly
// those a disc centred anywhere in them keeps clear of every obstacle. See docs/ompl.md, "Robot
// maps".
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"

namespace hvg {

/// What counts as an obstacle besides the blocked cells.
enum class InflateBorder : uint8_t {
  /// Everything outside the map is an obstacle (Grid's own rule): cells within R of the map's edge
  /// are blocked too.
  kOutsideIsObstacle,
  /// Only the map's blocked cells are inflated; the outside stays blocked but does not grow.
  kOutsideIgnored,
};

/// The inflated grid for a disc of radius `radius` cells: cell C is blocked if it is blocked in
/// `grid`, or if the distance between the closed squares of C and of a blocked cell (or, with
/// kOutsideIsObstacle, the region outside [0, W] x [0, H]) is strictly less than `radius`. So
/// every point of the closure of a free cell lies at distance >= radius from every obstacle.
/// Exact: squared gaps are integers, compared with radius^2 without rounding. Time and memory are
/// linear in the cells for every radius (an exact distance transform of the blocked cells,
/// docs/limits.md "Inflation"). radius 0 returns the grid unchanged. Throws hvg::Error unless
/// radius is finite and >= 0, or for a border value that is not an InflateBorder.
Grid inflateGrid(const Grid& grid, double radius,
                 InflateBorder border = InflateBorder::kOutsideIsObstacle);

/// A radius in metres as cells: radius / resolution, rounded up to the next integer when it lies
/// within 1e-9 cells below it (0.15 m at 0.05 m/cell is 3 cells, not 2.9999999999999996); rounding
/// up only adds clearance. Throws hvg::Error unless both are finite, radius >= 0, resolution > 0.
double radiusInCells(double radius, double resolution);

/// The disc's offset table: entry k >= 0 is the largest |dx| with the cell (dx, k) (and (dx, -k))
/// within radius of cell (0, 0) as above; the table ends at the last row that has one. Empty for
/// radius 0. For tests and for callers that stamp their own masks.
std::vector<int> inflationHalfWidths(double radius);

/// True if the integer n (0 <= n < 2^53) is strictly less than r * r, decided exactly.
bool lessThanSquare(int64_t n, double r);

}  // namespace hvg
