#include <gtest/gtest.h>

#include "hvg/geometry/line_of_sight.h"
#include "hvg/geometry/path_validator.h"

namespace hvg {
namespace {

TEST(SegmentSmoke, PinchAndEdges) {
  // Row y = 0 first: cells (1,0) and (0,1) blocked: vertex (1,1) is a pinch.
  const Grid g = gridFromRows({".@.", "@..", "..."});
  EXPECT_TRUE(g.isPinch(1, 1));
  EXPECT_FALSE(lineOfSight(g, Vertex{0, 2}, Vertex{2, 0}));  // straight through the pinch
  EXPECT_TRUE(lineOfSight(g, Vertex{1, 1}, Vertex{3, 3}));
  EXPECT_FALSE(lineOfSight(g, Point{0.5, 0.5}, Point{1.5, 0.5}));  // into blocked (1,0)
  EXPECT_TRUE(lineOfSight(g, Point{0.5, 0.5}, Point{0.5, 0.9}));
  EXPECT_FALSE(validatePath(g, Path{{0.5, 0.5}, {1, 1}, {1.5, 1.5}}).valid());
  EXPECT_EQ(validatePath(g, Path{{0.5, 0.5}, {1, 1}, {1.5, 1.5}}).rule,
            PathRule::kSqueezesThroughPinch);
  EXPECT_TRUE(validatePath(g, Path{{1.5, 1.5}, {1, 1}, {2.5, 2}}).valid());
  // Along the left border beside blocked (0,1): x = 0 from y = 0 to y = 2.
  EXPECT_FALSE(lineOfSight(g, Vertex{0, 0}, Vertex{0, 2}));
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 0}, Vertex{0, 1}));
}

}  // namespace
}  // namespace hvg
