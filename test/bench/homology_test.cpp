// bench::holeMarkers and bench::homologyChanged, the class-change measure of simplify_bench
// (docs/benchmarks.md, experiment 6), on hand-made maps.
#include <gtest/gtest.h>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "support/bench_support.h"

namespace {

using hvg::Path;
using hvg::bench::holeMarkers;
using hvg::bench::homologyChanged;

// A 10 x 10 map with one 2 x 2 block covering [4, 6] x [4, 6].
hvg::Grid oneBlock() {
  hvg::Grid g(10, 10);
  g.setBlockedRect(4, 4, 5, 5, true);
  return g;
}

const Path kAbove = {{1, 5}, {3, 2}, {7, 2}, {9, 5}};
const Path kAboveToo = {{1, 5}, {5, 1}, {9, 5}};
const Path kBelow = {{1, 5}, {3, 8}, {7, 8}, {9, 5}};

TEST(HoleMarkers, OneMarkerInsideEachEightConnectedObstacle) {
  const hvg::Grid g = oneBlock();
  const auto one = holeMarkers(g);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(g.blocked(static_cast<int>(one[0].x), static_cast<int>(one[0].y)));

  hvg::Grid diagonal(10, 10);  // touching at a corner: one obstacle (no path passes between)
  diagonal.setBlocked(3, 3, true);
  diagonal.setBlocked(4, 4, true);
  diagonal.setBlocked(8, 1, true);  // a second, apart
  EXPECT_EQ(holeMarkers(diagonal).size(), 2u);
  EXPECT_TRUE(holeMarkers(hvg::Grid(5, 5)).empty());
}

TEST(HomologyChanged, SidesOfAnObstacle) {
  const hvg::Grid g = oneBlock();
  for (const Path* p : {&kAbove, &kAboveToo, &kBelow})
    ASSERT_TRUE(hvg::validatePath(g, *p).valid());
  const auto holes = holeMarkers(g);
  EXPECT_FALSE(homologyChanged(kAbove, kAbove, holes));
  EXPECT_FALSE(homologyChanged(kAbove, kAboveToo, holes));
  EXPECT_TRUE(homologyChanged(kAbove, kBelow, holes));
  EXPECT_TRUE(homologyChanged(kBelow, kAboveToo, holes));
}

TEST(HomologyChanged, ALoopRoundTheObstacleIsAnotherClass) {
  const hvg::Grid g = oneBlock();
  // Above, then once round the block clockwise and back to the top, then on to the goal.
  const Path looped = {{1, 5}, {3, 2}, {7, 2}, {8, 8}, {2, 8}, {3, 2}, {7, 2}, {9, 5}};
  ASSERT_TRUE(hvg::validatePath(g, looped).valid());
  EXPECT_TRUE(homologyChanged(looped, kAbove, holeMarkers(g)));
}

TEST(HomologyChanged, BetweenTwoObstaclesOrAroundBoth) {
  hvg::Grid g(12, 8);
  g.setBlockedRect(3, 2, 4, 5, true);
  g.setBlockedRect(7, 2, 8, 5, true);
  const Path between = {{1, 1}, {6, 1}, {6, 7}, {11, 7}};  // down the gap x in [5, 7]
  const Path overBoth = {{1, 1}, {10, 1}, {11, 7}};
  const Path underBoth = {{1, 1}, {1, 7}, {11, 7}};
  for (const Path* p : {&between, &overBoth, &underBoth})
    ASSERT_TRUE(hvg::validatePath(g, *p).valid());
  const auto holes = holeMarkers(g);
  ASSERT_EQ(holes.size(), 2u);
  EXPECT_TRUE(homologyChanged(between, overBoth, holes));
  EXPECT_TRUE(homologyChanged(between, underBoth, holes));
  EXPECT_TRUE(homologyChanged(overBoth, underBoth, holes));
}

}  // namespace
