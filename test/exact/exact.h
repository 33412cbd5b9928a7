// Exact ground truth for tests and benchmarks (never linked into the engine): the globally
// shortest path and the shortest path homotopic to a given one, both decided with exact
// predicates and written independently of the engine's line of sight. See docs/testing.md.
#pragma once

#include <string>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::exact {

/// A path computed by an oracle. length is reported in doubles; every decision is exact.
struct ExactPath {
  bool found = false;  ///< false when the goal cannot be reached
  Path path;           ///< start to goal; turning points only
  double length = 0.0;
};

/// Independent segment rule of docs/geometry.md: false if the segment meets a blocked cell's
/// interior, runs along an edge between two blocked cells (the map border counts as blocked) or
/// passes through a vertex where two blocked cells touch diagonally.
bool segmentValid(const Grid& grid, const Point& a, const Point& b);

/// Independent path rule: ends in the closure of a free cell, every segment valid, and no bend at
/// a pinch from one free wedge into the other. On failure, *why (if given) says what and where.
bool pathValid(const Grid& grid, const Path& path, std::string* why = nullptr);

/// The Euclidean shortest path from s to g: Dijkstra on the visibility graph of s, g, the convex
/// corners and the pinch vertices (state = vertex and wedge at a pinch). Practical to ~100x100.
/// Throws hvg::Error if s or g is not in the closure of a free cell.
ExactPath globalShortestPath(const Grid& grid, const Point& s, const Point& g);

/// The shortest path homotopic to path (endpoints fixed; obstacles = 8-connected groups of blocked
/// cells and the outside): sleeve of a constrained Delaunay triangulation of the obstacle
/// boundaries, then the funnel algorithm. Throws hvg::Error if path is not valid.
ExactPath homotopicShortestPath(const Grid& grid, const Path& path);

}  // namespace hvg::exact
