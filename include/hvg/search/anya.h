// ANYA (Harabor, Grastien, Oz, Aksakalli, JAIR 2016): optimal any-angle search over intervals of
// rows, online, without preprocessing, adapted to the project's rules (corner lattice, blocked
// outside the map, no passing between blocked cells or through pinches). Interval endpoints are
// exact rationals (slopes with integer numerator and denominator relative to the node's root);
// every geometric decision is exact, only lengths are doubles. See docs/baselines.md.
#pragma once

#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/search/grid_search.h"
#include "hvg/search/in_use.h"
#include "hvg/search/node_memory.h"
#include "hvg/search/open_list.h"

namespace hvg {

/// ANYA. Returns a Euclidean-shortest valid path (its turning points, start to goal). Its memory
/// (12 bytes a lattice vertex, touched only where a query reaches, and 48 bytes a generated
/// node) is allocated at the first query and reused across queries.
class Anya : public GridSearch {
 public:
  /// The largest grid it takes: 2^31 lattice vertices, (W + 1)(H + 1) (32-bit vertex indices;
  /// docs/limits.md).
  static constexpr int kMaxVerticesLog2 = 31;
  /// Throws hvg::Error naming the search if the grid has more than 2^kMaxVerticesLog2 lattice
  /// vertices.
  explicit Anya(const Grid& grid);

  using GridSearch::search;
  SearchResult search(const Vertex& start, const Vertex& goal, const StopCondition& stop) override;
  const char* name() const override { return "anya"; }

  /// An exact rational n / d with d > 0: the x offset from the root per row of travel.
  struct Slope {
    /// Numerator.
    int64_t n = 0;
    /// Denominator (> 0).
    int64_t d = 1;
  };

 private:
  // A slope as stored in a node: numerator and denominator are bounded by the map's sides
  // (2^20), so 32 bits each; arithmetic converts it to Slope.
  struct PackedSlope {
    int32_t n = 0;
    int32_t d = 1;
    PackedSlope() = default;
    PackedSlope(const Slope& s)  // NOLINT(google-explicit-constructor): a narrower copy
        : n(static_cast<int32_t>(s.n)), d(static_cast<int32_t>(s.d)) {}
    operator Slope() const { return {n, d}; }  // NOLINT(google-explicit-constructor)
  };
  // 48 bytes.
  struct Node {
    Vertex root;
    double g = 0.0;       // length from the start to root
    int32_t parent = -1;  // the node whose expansion created this node's root (-1: the start)
    int32_t row = 0;
    int8_t dir = 0;     // +1 / -1: a cone going up / down; 0: a flat interval on the root's row
    bool goal = false;  // the goal node (interval holds the goal)
    bool loClosed = true;
    bool hiClosed = true;
    PackedSlope lo, hi;  // cone: x = root.x + slope * |row - root.y|; flat: [lo.n, hi.n]
  };

  void expandCone(uint32_t m);
  void expandFlat(uint32_t m);
  // A new root c reached with length g: false if pruned (not strictly shorter than before).
  bool acceptRoot(const Vertex& c, double g);
  void addCone(const Vertex& root, double g, int32_t parent, int32_t row, int dir, Slope lo,
               bool loClosed, Slope hi, bool hiClosed);
  void addFlat(const Vertex& root, double g, int32_t parent, int32_t xlo, int32_t xhi);
  void pushNode(const Node& n, double h);
  double heuristic(const Node& n) const;
  int32_t flatEnd(const Vertex& from, int step) const;
  void turnFromFlatCorner(uint32_t m, const Vertex& root, double rootG, const Vertex& c, int step);

  const Grid& grid_;
  Vertex goal_;
  search_detail::BlockPool<Node> nodes_;
  search_detail::OpenList<search_detail::RealEntry> open_;
  // Root history: the best g per lattice vertex in this query (set = reached as a root), sized
  // at the first query.
  search_detail::StampedDoubles roots_;
  size_t generated_ = 0;
  search_detail::InUseFlag inUse_;
};

}  // namespace hvg
