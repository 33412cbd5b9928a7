// Exact ground truth for tests and benchmarks (never linked into the engine): the globally
// shortest path and the shortest path homotopic to a given one, both decided with exact
// predicates and written independently of the engine's line of sight. See docs/testing.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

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

/// Locally shortest: the path turns only at lattice points, and at each turn the open inner angle
/// meets a blocked cell (no shortcut near the turn). A valid locally shortest path is the shortest
/// of its homotopy class (geodesics of the universal cover are unique), so this with the class
/// word below certifies the homotopic oracle independently.
bool isTaut(const Grid& grid, const Path& path, std::string* why = nullptr);

/// The Euclidean shortest path from s to g: Dijkstra on the visibility graph of s, g, the convex
/// corners and the pinch vertices (state = vertex and wedge at a pinch). Practical to ~100x100.
/// Throws hvg::Error if s or g is not in the closure of a free cell.
ExactPath globalShortestPath(const Grid& grid, const Point& s, const Point& g);

/// The shortest path homotopic to path (endpoints fixed; obstacles = 8-connected groups of blocked
/// cells and the outside): sleeve of a constrained Delaunay triangulation of the obstacle
/// boundaries, then the funnel algorithm. Throws hvg::Error if path is not valid.
ExactPath homotopicShortestPath(const Grid& grid, const Path& path);

/// homotopicShortestPath with the triangulation built once for many paths on one grid (the grid
/// must outlive the oracle and not change).
class HomotopicOracle {
 public:
  explicit HomotopicOracle(const Grid& grid);
  ~HomotopicOracle();
  HomotopicOracle(const HomotopicOracle&) = delete;
  HomotopicOracle& operator=(const HomotopicOracle&) = delete;
  ExactPath shortest(const Path& path);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hvg::exact

namespace hvg::exact {

/// An independent homotopy invariant: every obstacle (8-connected group of blocked cells) gets a
/// ray from the centre of its first cell, upwards with slope 2^20 (so rays never meet lattice
/// points or each other); a path's word is the sequence of signed ray crossings, reduced. Two
/// paths with the same ends are homotopic iff their words are equal. Returns false (word left
/// empty) if a path point lies exactly on a ray, which only non-lattice points can.
class HomotopyWord {
 public:
  explicit HomotopyWord(const Grid& grid);
  bool word(const Path& path, std::vector<int>& out) const;
  size_t obstacles() const { return rays_.size(); }

 private:
  struct Ray {
    Point from;
    Point to;
  };
  std::vector<Ray> rays_;
};

}  // namespace hvg::exact
