// Plain value types for points and paths. Coordinates are in cell units: cell (x, y) is the
// square [x, x+1] x [y, y+1]; lattice vertices (the cells' corners) have integer coordinates.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "hvg/util/cxx_standard.h"

namespace hvg {

/// A point in the plane, in cell units.
struct Point {
  /// Abscissa (cells).
  double x = 0.0;
  /// Ordinate (cells).
  double y = 0.0;
};

inline bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point& a, const Point& b) { return !(a == b); }

/// A lattice vertex (a corner of cells), in cell units.
struct Vertex {
  /// Abscissa (cells).
  int32_t x = 0;
  /// Ordinate (cells).
  int32_t y = 0;
};

inline bool operator==(const Vertex& a, const Vertex& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Vertex& a, const Vertex& b) { return !(a == b); }
inline bool operator<(const Vertex& a, const Vertex& b) {
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}

inline Point toPoint(const Vertex& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y)};
}

/// True if both coordinates are integers (the point is a lattice vertex).
inline bool isLattice(const Point& p) { return std::floor(p.x) == p.x && std::floor(p.y) == p.y; }

/// The lattice vertex at p; only meaningful when isLattice(p).
inline Vertex toVertex(const Point& p) {
  return {static_cast<int32_t>(p.x), static_cast<int32_t>(p.y)};
}

inline double distance(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }
inline double distance(const Vertex& a, const Vertex& b) {
  return std::hypot(static_cast<double>(b.x - a.x), static_cast<double>(b.y - a.y));
}

/// A polyline, from start to goal.
using Path = std::vector<Point>;
/// A polyline whose vertices are all lattice vertices.
using LatticePath = std::vector<Vertex>;

/// Euclidean length of a polyline (for reporting; no decision is taken on it).
double pathLength(const Path& path);
double pathLength(const LatticePath& path);

Path toPath(const LatticePath& path);

}  // namespace hvg
