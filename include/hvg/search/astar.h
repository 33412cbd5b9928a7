// A* and weighted A* on the corner lattice (8-connected moves between lattice vertices, the
// pinch-wedge rule; see docs/geometry.md and docs/search.md). Costs are octile lengths kept
// exactly as (straight moves, diagonal moves).
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/grid_search.h"

namespace hvg {

/// An octile length straight + diagonal * sqrt(2), kept exactly as two move counts.
struct OctileLength {
  /// Unit moves.
  int64_t straight = 0;
  /// Diagonal moves.
  int64_t diagonal = 0;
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

/// Per-vertex facts the lattice searches read on every move: the vertex mask
/// (Grid::vertexMask) and the directions a move may leave by (canMove), as bits.
struct LatticeTables {
  int width = 0;               ///< vertices per row minus one (the grid's width)
  int height = 0;              ///< the grid's height
  std::vector<uint8_t> mask;   ///< VertexCell bits, index y * (width + 1) + x
  std::vector<uint8_t> moves;  ///< bit d set iff canMove(grid, v, d)

  explicit LatticeTables(const Grid& grid);
  uint32_t index(int x, int y) const {
    return static_cast<uint32_t>(y) * static_cast<uint32_t>(width + 1) + static_cast<uint32_t>(x);
  }
  uint32_t vertexCount() const {
    return static_cast<uint32_t>(width + 1) * static_cast<uint32_t>(height + 1);
  }
};

/// canTurn from a vertex mask: arriving by direction `arrived`, leaving by `leave`.
bool turnAllowed(uint8_t mask, int arrived, int leave);

/// The wedge (0 or 1) of a pinch a path is in after arriving by direction `arrived`.
int arrivalWedge(uint8_t mask, int arrived);

/// Throws hvg::Error unless v is a lattice vertex of the map touching a free cell.
void checkEndpoint(const Grid& grid, const Vertex& v, const char* which, const char* searchName);

}  // namespace search_detail

/// A* (weight 1) or weighted A* (weight > 1) on the corner lattice. Nodes are lattice vertices,
/// and a pinch vertex is two nodes (one per free wedge). f = g + weight * h with the octile
/// heuristic; ties prefer larger g, then the smaller node index. Memory is sized once per grid
/// and reused (generation counters), so repeated queries on one map allocate nothing. The grid
/// must outlive the search and not change while it is used.
class AStar : public GridSearch {
 public:
  /// Throws hvg::Error if weight < 1 (or not finite) or the grid is too large to index.
  explicit AStar(const Grid& grid, double weight = 1.0);

  SearchResult search(const Vertex& start, const Vertex& goal) override;
  const char* name() const override { return weight_ == 1.0 ? "astar" : "wastar"; }
  /// The heuristic's weight (1 for A*).
  double weight() const { return weight_; }

 private:
  struct Node {
    int32_t gs = 0;  // straight moves
    int32_t gd = 0;  // diagonal moves
    uint32_t parent = 0;
    uint32_t stamp = 0;  // 2 * generation (open) or 2 * generation + 1 (closed)
  };
  struct Entry {
    double f;  // g + weight * h
    double g;
    int32_t fs;  // exact f when the weight is 1: straight part
    int32_t fd;  //                               diagonal part
    int32_t gs;  // exact g
    int32_t gd;
    uint32_t node;
  };
  bool before(const Entry& a, const Entry& b) const;  // a has priority over b
  void nextGeneration();

  const Grid& grid_;
  double weight_;
  search_detail::LatticeTables tables_;
  std::vector<Node> nodes_;  // vertex v: node v (wedge 0), node V + v (wedge 1 of a pinch)
  std::vector<Entry> heap_;
  uint32_t generation_ = 0;
};

}  // namespace hvg
