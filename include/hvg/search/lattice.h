// What every search on the corner lattice shares: exact octile costs, the per-grid lattice tables
// (vertex masks, allowed moves, the numbering of pinch wedges), the pinch-wedge turn rule and the
// endpoint checks. See docs/search.md ("One place to optimise").
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// An octile length straight + diagonal * sqrt(2), kept exactly as two move counts.
struct OctileLength {
  int64_t straight = 0;  ///< unit moves
  int64_t diagonal = 0;  ///< diagonal moves
  /// The length as a double (for reporting only).
  double value() const;
};

/// Exact three-way comparison of a.straight + a.diagonal*sqrt2 and b.straight + b.diagonal*sqrt2:
/// -1, 0 or 1. Exact for counts below 2^31 in magnitude.
int compareOctile(const OctileLength& a, const OctileLength& b);

/// The octile distance between two lattice vertices.
OctileLength octileDistance(const Vertex& a, const Vertex& b);

/// compareOctile(ea, eb) where a and b are ea.value() and eb.value() (non-negative): decided on
/// the doubles when they differ by more than their rounding error can explain, exactly otherwise.
inline int compareOctileFiltered(double a, double b, const OctileLength& ea,
                                 const OctileLength& eb) {
  const double tolerance = 1e-12 * (a + b);  // rounding error is below 1e-15 * (a + b)
  if (a - b > tolerance) return 1;
  if (b - a > tolerance) return -1;
  return compareOctile(ea, eb);
}

namespace search_detail {

constexpr double kSqrt2 = 1.41421356237309504880;

/// The directions a move may leave a vertex by (bit d: canMove in direction d), from its vertex
/// mask: a diagonal needs the cell it crosses free, a straight move one of the two cells beside
/// its edge.
constexpr uint8_t movesOfMask(uint8_t mask) {
  const bool sw = !(mask & kCellSW), se = !(mask & kCellSE), nw = !(mask & kCellNW),
             ne = !(mask & kCellNE);
  return static_cast<uint8_t>((ne || se) | ne << 1 | (nw || ne) << 2 | nw << 3 | (nw || sw) << 4 |
                              sw << 5 | (sw || se) << 6 | se << 7);
}

/// movesOfMask of every mask, to look up.
struct MoveTable {
  uint8_t bits[16];  ///< bits[m] = movesOfMask(m)
  constexpr MoveTable() : bits() {
    for (int m = 0; m < 16; ++m) bits[m] = movesOfMask(static_cast<uint8_t>(m));
  }
};
inline constexpr MoveTable kMoveTable{};

/// Throws hvg::Error naming the search if the grid has more than 2^log2Vertices lattice
/// vertices (the most the search's node numbering and exact counts allow; docs/limits.md).
void checkVertexLimit(const Grid& grid, const char* searchName, int log2Vertices);

/// Per-grid facts the lattice searches read on every move, built at the first query after
/// construction or an edit (Grid::revision()): the vertex mask (Grid::vertexMask; the allowed
/// moves are movesOfMask of it) and the node numbering: vertex v (wedge 0) is node v, wedge 1 of
/// the k-th pinch vertex is node V + k. About 1.1 bytes a vertex.
struct LatticeTables {
  int width = -1;             ///< vertices per row minus one (the grid's width); -1: not built
  int height = -1;            ///< the grid's height
  uint64_t revision = 0;      ///< Grid::revision() the tables were built from
  std::vector<uint8_t> mask;  ///< VertexCell bits, index y * (width + 1) + x

  /// Empty tables: the first refresh builds them.
  LatticeTables() = default;
  /// The tables of grid, built now.
  explicit LatticeTables(const Grid& grid);
  /// Whether the tables are not those of the grid as it is (never built, or built from another
  /// size or revision).
  bool stale(const Grid& grid) const {
    return grid.revision() != revision || grid.width() != width || grid.height() != height;
  }
  /// Rebuilds the tables if they are stale; true if it did.
  bool refresh(const Grid& grid);
  /// The directions a move may leave vertex v by (bit d: canMove in direction d).
  uint8_t moves(uint32_t v) const { return kMoveTable.bits[mask[v]]; }

  uint32_t index(int x, int y) const {
    return static_cast<uint32_t>(y) * static_cast<uint32_t>(width + 1) + static_cast<uint32_t>(x);
  }
  uint32_t vertexCount() const {
    return static_cast<uint32_t>(width + 1) * static_cast<uint32_t>(height + 1);
  }
  /// Nodes: one per vertex plus one per pinch vertex.
  uint32_t nodeCount() const { return vertexCount() + static_cast<uint32_t>(pinchVertex_.size()); }
  /// The node of vertex v in wedge w (w = 1 only at a pinch).
  uint32_t node(uint32_t v, int w) const {
    if (w == 0) return v;
    const uint32_t block = v >> 6;
    const uint64_t below = pinchBits_[block] & ((uint64_t{1} << (v & 63)) - 1);
    return vertexCount() + pinchRank_[block] + static_cast<uint32_t>(__builtin_popcountll(below));
  }
  /// The vertex of a node.
  uint32_t vertexOf(uint32_t node) const {
    return node < vertexCount() ? node : pinchVertex_[node - vertexCount()];
  }
  /// The wedge of a node (0 or 1).
  int wedgeOf(uint32_t node) const { return node < vertexCount() ? 0 : 1; }

 private:
  void build(const Grid& grid);
  std::vector<uint64_t> pinchBits_;    // bit v: vertex v is a pinch
  std::vector<uint32_t> pinchRank_;    // pinches before block v >> 6
  std::vector<uint32_t> pinchVertex_;  // the k-th pinch vertex
};

/// canTurn from a vertex mask: arriving by direction `arrived`, leaving by `leave`.
bool turnAllowed(uint8_t mask, int arrived, int leave);

/// The wedge (0 or 1) of a pinch a path is in after arriving by direction `arrived`.
int arrivalWedge(uint8_t mask, int arrived);

/// lineOfSight(grid, a, b) (hvg/domain/line_of_sight.h), the one segment predicate; kept for
/// callers of this name.
bool latticeLineOfSight(const Grid& grid, const Vertex& a, const Vertex& b);

/// Throws hvg::Error unless v is a lattice vertex of the map touching a free cell.
void checkEndpoint(const Grid& grid, const Vertex& v, const char* which, const char* searchName);

}  // namespace search_detail
}  // namespace hvg
