#include "hvg/post/greedy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hvg/domain/path_validator.h"
#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "hvg/util/error.h"
#include "support/post_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

TEST(Greedy, StraightensAStaircaseInFreeSpace) {
  const Grid g(8, 8);
  const Path in = toPath(LatticePath{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 3}});
  const Path out = greedySmooth(g, in);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.front(), in.front());
  EXPECT_EQ(out.back(), in.back());
}

TEST(Greedy, KeepsTheCornerOfAWall) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@..", "....."});
  // Around the wall's end: (0,0) up to (2,3)... via the lattice.
  const Path in =
      toPath(LatticePath{{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 3}, {4, 2}, {4, 1}, {5, 0}});
  ASSERT_TRUE(validatePath(g, in).valid());
  const Path out = greedySmooth(g, in);
  EXPECT_TRUE(validatePath(g, out).valid()) << validatePath(g, out).message;
  EXPECT_LE(pathLength(out), pathLength(in));
  EXPECT_LT(out.size(), in.size());
  EXPECT_GE(out.size(), 3u);  // the wall is in the way of the straight line
}

TEST(Greedy, NeverBendsThroughAPinch) {
  // Cells (1,1) and (2,2) blocked: the pinch (2,2) has free wedges NW (cell (1,2)) and SE
  // (cell (2,1)). A path may touch the pinch and go back into the same wedge; after dropping a
  // point it must not bend there into the other wedge.
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  ASSERT_TRUE(g.isPinch(2, 2));
  const Path in = toPath(LatticePath{{1, 3},
                                     {2, 2},
                                     {1, 2},
                                     {1, 1},
                                     {0, 1},
                                     {1, 0},
                                     {2, 0},
                                     {3, 0},
                                     {3, 1},
                                     {3, 2},
                                     {2, 2},
                                     {3, 1}});
  ASSERT_TRUE(validatePath(g, in).valid()) << validatePath(g, in).message;
  const Path out = greedySmooth(g, in);
  EXPECT_TRUE(validatePath(g, out).valid()) << validatePath(g, out).message;
  EXPECT_LE(pathLength(out), pathLength(in));
}

TEST(Greedy, BadInputThrows) {
  const Grid g = gridFromRows({"...", ".@.", "..."});
  EXPECT_THROW(greedySmooth(g, Path{}), Error);
  EXPECT_THROW(greedySmooth(g, Path{{0, 0}, {3, 3}}), Error);  // through the blocked cell
  const Path one{{0.5, 0.5}};
  EXPECT_EQ(greedySmooth(g, one).size(), 1u);
}

TEST(Greedy, NeverShorterThanTheOptimumOnRandomGrids) {
  const int paths = test::forRandomGridPaths(99, 120, 10, [](const test::RandomGridPath& q) {
    const Path out = greedySmooth(q.grid, q.gridPath);
    test::expectValidPostPath(q.grid, q.gridPath, out, "greedySmooth");
    ASSERT_GE(pathLength(out), q.optimum - 1e-9);
  });
  EXPECT_GT(paths, 600);
}

}  // namespace
}  // namespace hvg
