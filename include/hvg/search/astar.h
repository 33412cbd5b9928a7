// A* and weighted A* on the corner lattice (8-connected moves between lattice vertices, the
// pinch-wedge rule; see docs/geometry.md and docs/search.md): runLatticeSearch with the
// LatticeExpansion policy. Costs are octile lengths kept exactly as (straight moves, diagonal
// moves).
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

/// A* (weight 1) or weighted A* (weight > 1) on the corner lattice. Nodes are lattice vertices,
/// and a pinch vertex is two nodes (one per free wedge). f = g + weight * h with the octile
/// heuristic; ties prefer larger g, then the smaller node index. Memory is sized once per grid
/// and reused (generation counters), so repeated queries on one map allocate nothing. The grid
/// must outlive the search; edits to it (Grid::setBlocked) are noticed at the next query.
class AStar : public GridSearch {
 public:
  /// The largest grid it takes: 2^29 lattice vertices, (W + 1)(H + 1) (node ids and exact
  /// move counts stay below 2^31; docs/limits.md).
  static constexpr int kMaxVerticesLog2 = 29;
  /// Throws hvg::Error if weight < 1 (or not finite), or, naming the search, if the grid has
  /// more than 2^kMaxVerticesLog2 lattice vertices. Its tables are built at the first query.
  explicit AStar(const Grid& grid, double weight = 1.0);

  using GridSearch::search;
  SearchResult search(const Vertex& start, const Vertex& goal, const StopCondition& stop) override;
  const char* name() const override { return weight_ == 1.0 ? "astar" : "wastar"; }
  /// The heuristic's weight (1 for A*).
  double weight() const { return weight_; }

 private:
  const Grid& grid_;
  double weight_;
  search_detail::LatticeTables tables_;
  search_detail::LatticeNodes nodes_;      // 8 bytes a node; see LatticeTables for the numbering
  search_detail::OctileOpenLists<> open_;  // weight 1
  search_detail::IndexedOpenList<search_detail::WeightedEntry> weightedOpen_;  // weight > 1
  search_detail::InUseFlag inUse_;
};

}  // namespace hvg
