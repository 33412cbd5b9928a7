// Theta* and Lazy Theta* (Nash, Daniel, Koenig, Felner) on the corner lattice: A* over lattice
// vertices and the lattice moves whose parent pointers shortcut to any visible ancestor, checked
// with the exact line of sight and the pinch-wedge rule. See docs/baselines.md.
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/grid_search.h"

namespace hvg {

/// Shared machinery of Theta* and Lazy Theta*: states (vertex, wedge) with a pinch vertex being
/// two states, memory sized once per grid and reused through generation counters.
class AnyAngleLatticeSearch : public GridSearch {
 public:
  SearchResult search(const Vertex& start, const Vertex& goal) override;

 protected:
  /// lazy: Lazy Theta* (line of sight checked when a state is expanded, not when generated).
  AnyAngleLatticeSearch(const Grid& grid, bool lazy);

 private:
  struct State {
    double g = 0.0;
    uint32_t parent = 0;  // a state index
    uint32_t stamp = 0;   // 2 * generation (open) or 2 * generation + 1 (closed)
  };
  struct Entry {
    double f;
    double g;
    uint32_t state;
  };
  static bool before(const Entry& a, const Entry& b);
  void push(uint32_t state, double f, double g);
  Entry pop();

  uint32_t stateOf(int x, int y, int wedge) const;
  Vertex vertexOf(uint32_t state) const;
  int wedgeOf(uint32_t state) const { return state >= vertexCount_ ? 1 : 0; }
  // The path may leave state s's vertex in direction (dx, dy) (pinch wedge rule; the start is
  // free).
  bool mayLeave(uint32_t s, int dx, int dy) const;
  // The wedge of vertex v entered from direction (fromX, fromY) (a vector pointing back).
  int wedgeEntered(const Vertex& v, int64_t fromX, int64_t fromY) const;

  const Grid& grid_;
  bool lazy_;
  uint32_t vertexCount_ = 0;
  uint32_t start_ = 0;
  std::vector<State> states_;
  std::vector<Entry> heap_;
  uint32_t generation_ = 0;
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
