// ANYA against an independent brute-force optimum: the visibility graph over every convex corner
// and pinch vertex plus start and goal (edges by the exact lineOfSight), Dijkstra with
// (vertex, wedge) states at pinches.
#include "hvg/search/anya.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/path_validator.h"
#include "hvg/util/error.h"
#include "support/search_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// The brute-force oracle for one grid: the corner-to-corner visibility is computed once.
class VisibilityOracle {
 public:
  explicit VisibilityOracle(const Grid& grid) : grid_(grid) {
    for (int y = 0; y <= grid.height(); ++y)
      for (int x = 0; x <= grid.width(); ++x)
        if (grid.isConvexCorner(x, y) || grid.isPinch(x, y)) points_.push_back({x, y});
    const size_t n = points_.size();
    sees_.assign(n * n, 0);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        sees_[i * n + j] = sees_[j * n + i] = lineOfSight(grid, points_[i], points_[j]) ? 1 : 0;
  }

  /// The Euclidean-shortest valid path length from s to g, or infinity.
  double shortest(const Vertex& s, const Vertex& g) const {
    if (s == g) return 0.0;
    const size_t n = points_.size();
    // Nodes: 0..n-1 the corners and pinches, n the start, n + 1 the goal.
    std::vector<Vertex> pts = points_;
    pts.push_back(s);
    pts.push_back(g);
    std::vector<uint8_t> fromS(n + 2), toG(n + 2);
    for (size_t i = 0; i < n + 2; ++i) {
      fromS[i] = lineOfSight(grid_, s, pts[i]) ? 1 : 0;
      toG[i] = lineOfSight(grid_, pts[i], g) ? 1 : 0;
    }
    auto sees = [&](size_t i, size_t j) -> bool {
      if (i == n) return fromS[j];
      if (j == n) return fromS[i];
      if (i == n + 1) return toG[j];
      if (j == n + 1) return toG[i];
      return sees_[i * n + j];
    };
    auto isPinch = [&](size_t i) { return i < n && grid_.isPinch(pts[i].x, pts[i].y); };
    // State i * 2 + wedge.
    std::vector<double> dist((n + 2) * 2, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[n * 2] = 0.0;
    open.push({0.0, n * 2});
    while (!open.empty()) {
      const auto [d, st] = open.top();
      open.pop();
      if (d > dist[st]) continue;
      const size_t i = st / 2;
      const int wedge = static_cast<int>(st % 2);
      if (i == n + 1) return d;
      for (size_t j = 0; j < n + 2; ++j) {
        if (j == i || j == n || pts[j] == pts[i] || !sees(i, j)) continue;
        if (isPinch(i)) {
          const int out = pinchWedge(grid_.vertexMask(pts[i].x, pts[i].y), pts[j].x - pts[i].x,
                                     pts[j].y - pts[i].y);
          if (out != wedge) continue;
        }
        int in = 0;
        if (isPinch(j)) {
          in = pinchWedge(grid_.vertexMask(pts[j].x, pts[j].y), pts[i].x - pts[j].x,
                          pts[i].y - pts[j].y);
          if (in < 0) continue;
        }
        const double nd = d + distance(pts[i], pts[j]);
        const size_t ns = j * 2 + static_cast<size_t>(in);
        if (nd < dist[ns]) {
          dist[ns] = nd;
          open.push({nd, ns});
        }
      }
    }
    return std::numeric_limits<double>::infinity();
  }

 private:
  const Grid& grid_;
  std::vector<Vertex> points_;
  std::vector<uint8_t> sees_;
};

using test::expectValidSearch;

TEST(Anya, StraightLineInFreeSpace) {
  const Grid g(10, 10);
  Anya anya(g);
  const SearchResult r = anya.search({0, 0}, {7, 3});
  expectValidSearch(g, r, {0, 0}, {7, 3});
  EXPECT_EQ(r.path.size(), 2u);
  EXPECT_NEAR(r.length, std::hypot(7.0, 3.0), 1e-12);
}

TEST(Anya, StartEqualsGoal) {
  const Grid g(4, 4);
  Anya anya(g);
  const SearchResult r = anya.search({2, 2}, {2, 2});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.length, 0.0);
}

TEST(Anya, AroundAWall) {
  // A wall in column 2, rows 0..3; the path bends at its top corner (3, 4) or (2, 4).
  const Grid g = gridFromRows({"..@..", "..@..", "..@..", "..@..", ".....", "....."});
  Anya anya(g);
  const SearchResult r = anya.search({0, 0}, {5, 0});
  expectValidSearch(g, r, {0, 0}, {5, 0});
  EXPECT_NEAR(r.length, std::hypot(2.0, 4.0) + 1.0 + std::hypot(2.0, 4.0), 1e-9);
}

TEST(Anya, NeverThroughAPinch) {
  // Two blocked cells touching at (2, 2): the diagonal through it is forbidden.
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  // rows: y=0 "....", y=1 ".@..", y=2 "..@.", y=3 "...." -> cells (1,1) and (2,2) blocked
  // touch at vertex (2, 2) with free cells (1, 2) and (2, 1): a pinch.
  ASSERT_TRUE(g.isPinch(2, 2));
  Anya anya(g);
  const SearchResult r = anya.search({1, 3}, {3, 1});
  expectValidSearch(g, r, {1, 3}, {3, 1});
  EXPECT_GT(r.length, std::hypot(2.0, 2.0) + 1e-9);
  const VisibilityOracle oracle(g);
  EXPECT_NEAR(r.length, oracle.shortest({1, 3}, {3, 1}), 1e-9);
}

TEST(Anya, AlongObstacleEdgesButNotBetweenBlockedCells) {
  // A one-cell-wide corridor: the path runs along its walls; a row between two blocked cells is
  // never used.
  const Grid g = gridFromRows({"@@@@@@", "......", "@@@@.@", "@@@@.@"});
  Anya anya(g);
  const VisibilityOracle oracle(g);
  const SearchResult r = anya.search({0, 1}, {5, 4});
  expectValidSearch(g, r, {0, 1}, {5, 4});
  EXPECT_NEAR(r.length, oracle.shortest({0, 1}, {5, 4}), 1e-9);
  const SearchResult r2 = anya.search({0, 2}, {6, 1});
  expectValidSearch(g, r2, {0, 2}, {6, 1});
  EXPECT_NEAR(r2.length, oracle.shortest({0, 2}, {6, 1}), 1e-9);
}

TEST(Anya, NeverAlongAnEdgeBetweenBlockedCellsOrTheBorderBesideOne) {
  // Cells (1..3, 0) and (1..3, 1) blocked: the row y = 1 between x = 1 and x = 4 runs between
  // blocked cells. Cell (2, 0) of the second map is blocked: the map border y = 0 beside it is
  // not passable either.
  const Grid crack = gridFromRows({".@@@..", ".@@@..", "......", "......"});
  const Grid border = gridFromRows({"..@...", "......", "......"});
  for (const Grid* g : {&crack, &border}) {
    const Vertex s{0, g == &crack ? 1 : 0}, t{5, g == &crack ? 1 : 0};
    Anya anya(*g);
    const VisibilityOracle oracle(*g);
    const SearchResult r = anya.search(s, t);
    expectValidSearch(*g, r, s, t);
    EXPECT_GT(r.length, 5.0 + 1e-9);
    EXPECT_NEAR(r.length, oracle.shortest(s, t), 1e-9);
  }
}

TEST(Anya, UnreachableGoal) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@.."});
  Anya anya(g);
  const SearchResult r = anya.search({0, 0}, {4, 0});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.path.empty());
}

TEST(Anya, BadEndpointsThrow) {
  const Grid g = gridFromRows({"...", ".@.", "..."});
  Anya anya(g);
  EXPECT_THROW(anya.search({-1, 0}, {1, 1}), Error);
  EXPECT_THROW(anya.search({0, 0}, {4, 0}), Error);
  const Grid h = gridFromRows({"@@@", "@@@", "..."});
  Anya anya2(h);
  EXPECT_THROW(anya2.search({1, 1}, {0, 3}), Error);
}

TEST(Anya, MatchesBruteForceOnRandomGrids) {
  // 260 maps x 8 queries by default; HVG_FULL=1 runs ten times as many (other seeds).
  const bool full = std::getenv("HVG_FULL") != nullptr;
  std::mt19937_64 rng(full ? 77 : 20260101);
  int instances = 0, reachable = 0;
  for (int map = 0; map < (full ? 2600 : 260); ++map) {
    const int w = 8 + static_cast<int>(rng() % 25);
    const int h = 8 + static_cast<int>(rng() % 25);
    const double density = 0.10 + 0.35 * static_cast<double>(rng() % 1000) / 999.0;
    const Grid g = test::randomGrid(w, h, density, rng());
    const VisibilityOracle oracle(g);
    Anya anya(g);
    for (int q = 0; q < 8; ++q) {
      const Vertex s = test::randomVertexTouchingFree(g, rng);
      const Vertex t = test::randomVertexTouchingFree(g, rng);
      const double best = oracle.shortest(s, t);
      const SearchResult r = anya.search(s, t);
      ++instances;
      ASSERT_EQ(r.found, std::isfinite(best))
          << "map " << map << " s=(" << s.x << "," << s.y << ") g=(" << t.x << "," << t.y << ")\n"
          << g.toString();
      if (!r.found) continue;
      ++reachable;
      expectValidSearch(g, r, s, t);
      ASSERT_NEAR(r.length, best, 1e-9)
          << "map " << map << " s=(" << s.x << "," << s.y << ") g=(" << t.x << "," << t.y << ")\n"
          << g.toString();
    }
  }
  EXPECT_GE(instances, 2000);
  EXPECT_GT(reachable, 1000);
  RecordProperty("instances", instances);
  RecordProperty("reachable", reachable);
}

}  // namespace
}  // namespace hvg
