// Jump Point Search derived for the corner lattice (vertices, not cells): straight moves are
// blocked only when both cells beside the edge are blocked, diagonal moves need the crossed cell
// free, and a pinch must be left in the wedge it was entered by. The pruning and forced-neighbour
// rules and their derivation are in docs/search.md. Straight jumps scan the grid's bit rows and
// columns a 64-bit word at a time. No preprocessing.
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/astar.h"
#include "hvg/search/grid_search.h"

namespace hvg {

/// Optimal octile paths (the same lengths as AStar with weight 1), found by expanding jump points
/// only. The returned path lists every lattice vertex, start to goal (each step one allowed move).
/// expanded and generated count jump points. The grid must outlive the search and not change.
class JumpPointSearch : public GridSearch {
 public:
  /// Throws hvg::Error if the grid is too large to index.
  explicit JumpPointSearch(const Grid& grid);

  SearchResult search(const Vertex& start, const Vertex& goal) override;
  const char* name() const override { return "jps"; }

 private:
  struct Node {
    int32_t gs = 0;
    int32_t gd = 0;
    uint32_t parent = 0;
    uint32_t stamp = 0;  // 2 * generation (open) or 2 * generation + 1 (closed)
    uint8_t dir = 0;     // direction the node was entered by; kStartAll / kStartWedge0/1 at start
  };
  struct Entry {
    double f;
    double g;
    int32_t fs;
    int32_t fd;
    int32_t gs;
    int32_t gd;
    uint32_t node;
  };
  /// A jump from a vertex: where it stopped (a jump point or the goal) and after how many moves.
  struct Jump {
    bool found = false;
    int x = 0;
    int y = 0;
    int steps = 0;
  };
  static constexpr uint8_t kStartAll = 8;
  static constexpr uint8_t kStartWedge0 = 9;
  static constexpr uint8_t kStartWedge1 = 10;

  Jump jumpStraight(int x, int y, int dir) const;
  Jump jumpDiagonal(int x, int y, int dir) const;
  void nextGeneration();

  const Grid& grid_;
  search_detail::LatticeTables tables_;
  std::vector<Node> nodes_;  // node v per vertex, node V for the start's second pinch wedge
  std::vector<Entry> heap_;
  uint32_t generation_ = 0;
  Vertex goal_;
};

}  // namespace hvg
