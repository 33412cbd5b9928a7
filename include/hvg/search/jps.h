// Jump Point Search derived for the corner lattice (vertices, not cells): straight moves are
// blocked only when both cells beside the edge are blocked, diagonal moves need the crossed cell
// free, and a pinch must be left in the wedge it was entered by. The pruning and forced-neighbour
// rules and their derivation are in docs/search.md. Straight jumps scan the grid 64 cells at a
// time (Grid::rowWord, Grid::columnWord). No preprocessing. The search is runLatticeSearch with
// the JpsExpansion policy (jump points as successors).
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
  search_detail::LatticeNodes nodes_;  // 8 bytes a node: open-list position, then parent
  search_detail::OctileOpenLists<> open_;
  search_detail::InUseFlag inUse_;
};

}  // namespace hvg
