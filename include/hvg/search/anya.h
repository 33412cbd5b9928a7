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

/// ANYA. Returns a Euclidean-shortest valid path (its turning points, start to goal). Memory per
/// lattice vertex is sized once per grid and reused across queries.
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
  struct Node {
    Vertex root;
    double g = 0.0;       // length from the start to root
    int32_t parent = -1;  // the node whose expansion created this node's root (-1: the start)
    int32_t row = 0;
    int8_t dir = 0;     // +1 / -1: a cone going up / down; 0: a flat interval on the root's row
    bool goal = false;  // the goal node (interval holds the goal)
    bool loClosed = true;
    bool hiClosed = true;
    Slope lo, hi;     // cone: x = root.x + slope * |row - root.y|
    int32_t xlo = 0;  // flat: [xlo, xhi]
    int32_t xhi = 0;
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
  std::vector<Node> nodes_;
  search_detail::OpenList<search_detail::RealEntry> open_;
  // Root history: the best g per lattice vertex in this query (seen = reached as a root).
  search_detail::StampedNodes<double> roots_;
  size_t generated_ = 0;
  search_detail::InUseFlag inUse_;
};

}  // namespace hvg
