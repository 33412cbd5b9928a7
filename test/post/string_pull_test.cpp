#include "hvg/post/string_pull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hvg/domain/path_validator.h"
#include "hvg/post/greedy.h"
#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "hvg/util/error.h"
#include "support/post_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// Every interior point is a convex corner whose blocked cell lies inside the turn.
void expectTurnsOnlyAtObstacleCorners(const Grid& g, const Path& p) {
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    ASSERT_TRUE(isLattice(p[i]));
    const Vertex v = toVertex(p[i]);
    EXPECT_NE(g.vertexMask(v.x, v.y), 0) << "turn in free space at (" << v.x << ", " << v.y << ")";
  }
}

TEST(StringPull, StraightensAnLShapedGridPathInFreeSpace) {
  const Grid g(10, 10);
  LatticePath lp;
  for (int x = 0; x <= 6; ++x) lp.push_back({x, 0});
  for (int y = 1; y <= 4; ++y) lp.push_back({6, y});
  const Path out = stringPull(g, toPath(lp));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(pathLength(out), std::hypot(6.0, 4.0), 1e-12);
}

TEST(StringPull, AddsTheObstacleCornerAndRemovesTheRest) {
  // A wall in column 3, rows 0..3: the taut path bends at its top corners only.
  const Grid g = gridFromRows({"...@...", "...@...", "...@...", "...@...", ".......", "......."});
  AStar astar(g);
  const SearchResult r = astar.search({0, 0}, {7, 0});
  ASSERT_TRUE(r.found);
  const Path out = stringPull(g, toPath(r.path));
  EXPECT_TRUE(validatePath(g, out).valid());
  EXPECT_NEAR(pathLength(out), 2 * std::hypot(3.0, 4.0) + 1.0, 1e-9);
  expectTurnsOnlyAtObstacleCorners(g, out);
}

TEST(StringPull, RejectsAnyAngleInputAndBadPaths) {
  const Grid g(6, 6);
  EXPECT_THROW(stringPull(g, Path{{0, 0}, {2, 1}, {3, 3}}), Error);
  EXPECT_THROW(stringPull(g, Path{{0, 0}, {0.5, 0.5}, {1, 1}}), Error);
  EXPECT_THROW(stringPull(g, Path{}), Error);
  const Grid h = gridFromRows({"...", ".@.", "..."});
  EXPECT_THROW(stringPull(h, Path{{0, 0}, {3, 3}}), Error);
  EXPECT_EQ(stringPull(g, Path{{1, 1}, {1, 1}, {4, 1}}).size(), 2u);
}

TEST(StringPull, ValidNeverLongerAndNoFreeSpaceTurnsOnRandomGrids) {
  int notLongerThanGreedy = 0;
  const int paths =
      test::forRandomGridPaths(7, 120, 10, [&notLongerThanGreedy](const test::RandomGridPath& q) {
        const Path out = stringPull(q.grid, q.gridPath);
        test::expectValidPostPath(q.grid, q.gridPath, out, "stringPull");
        ASSERT_GE(pathLength(out), q.optimum - 1e-9);
        expectTurnsOnlyAtObstacleCorners(q.grid, out);
        if (pathLength(out) <= pathLength(greedySmooth(q.grid, q.gridPath)) + 1e-9)
          ++notLongerThanGreedy;
      });
  EXPECT_GT(paths, 600);
  RecordProperty("instances", paths);
  RecordProperty("notLongerThanGreedy", notLongerThanGreedy);
}

}  // namespace
}  // namespace hvg
