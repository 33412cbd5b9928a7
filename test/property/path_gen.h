// Input paths for the oracle and property tests: a corner-lattice A* of our own (so the tests do
// not trust the engine's searches to make their inputs), random detours through waypoints, and
// the non-lattice variants. Also prints a failing instance whole.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::test {

/// Weighted A* (f = g + weight * octile h) on the corner lattice with the pinch-wedge rule; every
/// lattice vertex of the path, start to goal. nullopt if the goal is unreachable.
std::optional<Path> latticeAStar(const Grid& grid, const Vertex& s, const Vertex& g,
                                 double weight = 1.0);

/// The path with collinear interior points (and repeats) removed: its turning points only.
Path turningPoints(const Path& path);

/// A random lattice vertex touching a free cell that is not a pinch.
Vertex randomFreeVertex(const Grid& grid, std::mt19937_64& rng);
/// A random point strictly inside a random free cell.
Point randomFreeInterior(const Grid& grid, std::mt19937_64& rng);

/// s -> w1 -> ... -> g with `waypoints` random lattice waypoints, each leg a lattice A* path
/// (loops around obstacles arise naturally). nullopt if some leg has no path.
std::optional<Path> randomDetour(const Grid& grid, const Vertex& s, const Vertex& g, int waypoints,
                                 std::mt19937_64& rng);

/// Every turning point replaced by two points on its two segments, a random fraction of the
/// segment away, where the cut is valid (a non-lattice polyline homotopic to the input).
Path cutCorners(const Grid& grid, const Path& path, std::mt19937_64& rng);

/// A path from s to g through random non-lattice points inside free cells (each joined to a
/// corner of its cell, corners joined by A*). nullopt if no valid such path was made.
std::optional<Path> nonLatticeDetour(const Grid& grid, const Vertex& s, const Vertex& g,
                                     int waypoints, std::mt19937_64& rng);

/// A non-lattice point near lattice vertex v that sees v inside one free cell's closure: inside a
/// free cell touching v, or on a unit edge from v that a lattice move may take (often a wall).
Point nearbyPoint(const Grid& grid, const Vertex& v, std::mt19937_64& rng);

/// Text of a path with 17 significant digits: {{x, y}, {x, y}, ...} (pastes into C++).
std::string pathText(const Path& path);
/// The grid as C++ rows for gridFromRows: {"..@", ...}.
std::string gridText(const Grid& grid);

}  // namespace hvg::test
