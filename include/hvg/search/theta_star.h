// Theta* and Lazy Theta* (Nash, Daniel, Koenig, Felner) on the corner lattice: A* over lattice
// vertices and the lattice moves whose parent pointers shortcut to any visible ancestor, checked
// with the exact line of sight and the pinch-wedge rule. See docs/baselines.md.
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/grid_search.h"
#include "hvg/search/in_use.h"
#include "hvg/search/lattice.h"
#include "hvg/search/node_memory.h"
#include "hvg/search/open_list.h"

namespace hvg {

/// Shared machinery of Theta* and Lazy Theta*: states (vertex, wedge) with a pinch vertex being
/// two states (numbered as LatticeTables numbers nodes), the shared stamped node memory and open
/// list, and the integer lattice line of sight. Edits to the grid are noticed at the next query.
class AnyAngleLatticeSearch : public GridSearch {
 public:
  /// The largest grid they take: 2^31 lattice vertices, (W + 1)(H + 1) (32-bit state ids, a
  /// pinch vertex being two; docs/limits.md).
  static constexpr int kMaxVerticesLog2 = 31;

  using GridSearch::search;
  SearchResult search(const Vertex& start, const Vertex& goal, const StopCondition& stop) override;

 protected:
  /// lazy: Lazy Theta* (line of sight checked when a state is expanded, not when generated).
  /// Throws hvg::Error naming the search if the grid has more than 2^kMaxVerticesLog2 lattice
  /// vertices. The tables are built at the first query.
  AnyAngleLatticeSearch(const Grid& grid, bool lazy);

 private:
  struct State {
    double g;
    uint32_t parent;  // a state index
    uint32_t heap;    // position in the open list while open
  };

  uint32_t stateOf(uint32_t vertex, int wedge) const { return tables_.node(vertex, wedge); }
  Vertex vertexOf(uint32_t state) const;
  // The path may leave state s's vertex in direction (dx, dy) (pinch wedge rule; the start is
  // free).
  bool mayLeave(uint32_t s, int dx, int dy) const;
  // The wedge of vertex v entered from direction (fromX, fromY) (a vector pointing back).
  int wedgeEntered(uint32_t v, int fromX, int fromY) const;

  const Grid& grid_;
  bool lazy_;
  search_detail::LatticeTables tables_;
  uint32_t start_ = 0;
  search_detail::StampedNodes<State> states_;
  search_detail::IndexedOpenList<search_detail::RealEntry> open_;
  search_detail::InUseFlag inUse_;
};

/// Theta*: when a state is generated, its parent is its expanding state's parent if that sees
/// it (exact line of sight, pinch-wedge rule at the parent), else the expanding state.
class ThetaStar : public AnyAngleLatticeSearch {
 public:
  /// A search bound to grid (which must outlive it).
  explicit ThetaStar(const Grid& grid) : AnyAngleLatticeSearch(grid, false) {}
  const char* name() const override { return "theta"; }
};

/// Lazy Theta*: assumes the shortcut when a state is generated and checks it when the state is
/// expanded, falling back to the best expanded lattice neighbour.
class LazyThetaStar : public AnyAngleLatticeSearch {
 public:
  /// A search bound to grid (which must outlive it).
  explicit LazyThetaStar(const Grid& grid) : AnyAngleLatticeSearch(grid, true) {}
  const char* name() const override { return "lazytheta"; }
};

}  // namespace hvg
