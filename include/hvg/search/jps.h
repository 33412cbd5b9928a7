// Jump Point Search derived for the corner lattice (vertices, not cells): straight moves are
// blocked only when both cells beside the edge are blocked, diagonal moves need the crossed cell
// free, and a pinch must be left in the wedge it was entered by. The pruning and forced-neighbour
// rules and their derivation are in docs/search.md. Straight jumps scan the grid's word view
// (Grid::row, Grid::column) 63 vertices at a time; a per-grid bit table (JumpRays, built at the
// first query after construction or an edit) says which rays end at a jump point, so diagonal
// jumps read two bits a step. The search is runLatticeSearch with the JpsExpansion policy (jump
// points as successors).
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/grid_search.h"
#include "hvg/search/in_use.h"
#include "hvg/search/lattice.h"
#include "hvg/search/lattice_search.h"
#include "hvg/search/node_memory.h"
#include "hvg/search/open_list.h"

namespace hvg {

namespace search_detail {

/// JPS's per-grid table, built with the lattice tables (same revision): for every vertex and
/// straight direction d (E, N, W, S), one bit "the move d is allowed and the straight jump in
/// d stops at a jump point" (the first stop of the ray has a forced neighbour and is no pinch;
/// docs/search.md, "Jumps"). That is the goal-independent half of every straight jump, so a
/// diagonal jump tests two bits a step instead of scanning two rays, and a straight successor
/// whose ray finds nothing is not scanned. Bit x of row y (E, W) is vertex (x, y), bit y of
/// column x (N, S) vertex (x, y); half a byte a vertex.
struct JumpRays {
  size_t rowWords = 0;            ///< words per vertex row
  size_t columnWords = 0;         ///< words per vertex column
  std::vector<uint64_t> rays[4];  ///< by direction / 2: E, N, W, S

  /// The rays of the grid as it is.
  void build(const Grid& grid);
  /// The bit of vertex (x, y) in the straight direction d (kE, kN, kW or kS).
  bool hits(int d, int x, int y) const {
    const bool alongRow = d == 0 || d == 4;
    const size_t line = static_cast<size_t>(alongRow ? y : x);
    const size_t at = static_cast<size_t>(alongRow ? x : y);
    const size_t words = alongRow ? rowWords : columnWords;
    return (rays[d >> 1][line * words + (at >> 6)] >> (at & 63)) & 1U;
  }
};

}  // namespace search_detail

/// Optimal octile paths (the same lengths as AStar with weight 1), found by expanding jump points
/// only. The returned path lists every lattice vertex, start to goal (each step one allowed move).
/// expanded and generated count jump points. The grid must outlive the search; edits to it are
/// noticed at the next query.
class JumpPointSearch : public GridSearch {
 public:
  /// The largest grid it takes: 2^29 lattice vertices, (W + 1)(H + 1) (node ids and exact
  /// move counts stay below 2^31; docs/limits.md).
  static constexpr int kMaxVerticesLog2 = 29;
  /// Throws hvg::Error naming the search if the grid has more than 2^kMaxVerticesLog2 lattice
  /// vertices. Its tables are built at the first query.
  explicit JumpPointSearch(const Grid& grid);

  using GridSearch::search;
  SearchResult search(const Vertex& start, const Vertex& goal, const StopCondition& stop) override;
  const char* name() const override { return "jps"; }

 private:
  const Grid& grid_;
  search_detail::LatticeTables tables_;
  search_detail::JumpRays rays_;
  search_detail::LatticeNodes nodes_;  // 8 bytes a node: open-list position, then parent
  search_detail::OctileOpenLists<> open_;
  search_detail::InUseFlag inUse_;
};

}  // namespace hvg
