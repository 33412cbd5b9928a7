// Hand cases for the path rules (docs/geometry.md): ends on free closures, segments, and the
// pinch-wedge rule in both pinch orientations, plus the messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hvg/geometry/path_validator.h"

namespace hvg {
namespace {

// Rows are y = 0 first. Pinch at (2, 2) with SW (1, 1) and NE (2, 2) blocked: free wedges NW, SE.
Grid pinchSwNe() { return gridFromRows({"....", ".@..", "..@.", "...."}); }
// Pinch at (2, 2) with SE (2, 1) and NW (1, 2) blocked: free wedges SW, NE.
Grid pinchSeNw() { return gridFromRows({"....", "..@.", ".@..", "...."}); }

void expectContains(const std::string& text, const std::string& needle) {
  EXPECT_NE(text.find(needle), std::string::npos) << "'" << needle << "' not in: " << text;
}

TEST(PathValidator, EmptySingleAndRepeatedPoints) {
  const Grid g = pinchSwNe();
  const PathCheck e = validatePath(g, Path{});
  EXPECT_EQ(e.rule, PathRule::kEmpty);
  EXPECT_FALSE(e.valid());
  EXPECT_FALSE(e.message.empty());
  EXPECT_TRUE(validatePath(g, Path{{0.5, 0.5}}).valid());
  EXPECT_TRUE(validatePath(g, Path{{2, 2}}).valid());  // a pinch is in the free closure
  EXPECT_TRUE(validatePath(g, Path{{1, 1}}).valid());  // corner of a blocked cell
  EXPECT_EQ(validatePath(g, Path{{1.5, 1.5}}).rule, PathRule::kStartNotFree);
  // Repeated points are zero-length segments: ignored, also at a pinch.
  EXPECT_TRUE(validatePath(g, Path{{0.5, 0.5}, {0.5, 0.5}, {0.5, 3.5}, {0.5, 3.5}}).valid());
  EXPECT_TRUE(validatePath(g, Path{{1.5, 1.5}, {1.5, 1.5}}).rule == PathRule::kStartNotFree);
  const PathCheck v = validatePath(g, Path{{0.5, 0.5}, {0.5, 0.5}});
  EXPECT_TRUE(v.valid());
  EXPECT_TRUE(v.message.empty());
}

TEST(PathValidator, EndsMustBeOnFreeCells) {
  const Grid g = pinchSwNe();
  const PathCheck s = validatePath(g, Path{{1.5, 1.5}, {0.5, 0.5}});
  EXPECT_EQ(s.rule, PathRule::kStartNotFree);
  EXPECT_EQ(s.index, 0U);
  expectContains(s.message, "start (1.5, 1.5)");
  const PathCheck t = validatePath(g, Path{{0.5, 0.5}, {0.5, 3.5}, {-1, 3.5}});
  EXPECT_EQ(t.rule, PathRule::kGoalNotFree);
  EXPECT_EQ(t.index, 2U);
  expectContains(t.message, "goal (-1, 3.5)");
  EXPECT_EQ(validatePath(g, Path{{0.5, 0.5}, {4.5, 0.5}}).rule, PathRule::kGoalNotFree);
  // On the map boundary beside a free cell is fine.
  EXPECT_TRUE(validatePath(g, Path{{0, 0}, {4, 0}}).valid());
  EXPECT_TRUE(validatePath(g, Path{{4, 4}, {3, 4}}).valid());
}

TEST(PathValidator, NotFinite) {
  const Grid g(3, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PathCheck c = validatePath(g, Path{{0.5, 0.5}, {nan, 1}, {2, 2}});
  EXPECT_EQ(c.rule, PathRule::kNotFinite);
  EXPECT_EQ(c.index, 1U);
  expectContains(c.message, "point 1");
  EXPECT_EQ(validatePath(g, Path{{0.5, std::numeric_limits<double>::infinity()}}).rule,
            PathRule::kNotFinite);
}

TEST(PathValidator, SegmentsNameTheSegmentAndTheRule) {
  const Grid g = gridFromRows({"..@..", ".....", "....."});
  const PathCheck a = validatePath(g, Path{{0.5, 1.5}, {0.5, 0.5}, {4.5, 0.5}});
  EXPECT_EQ(a.rule, PathRule::kSegmentCrossesBlockedCell);
  EXPECT_EQ(a.index, 1U);
  EXPECT_EQ(a.segment.rule, SegmentRule::kCrossesBlockedCell);
  EXPECT_EQ(a.segment.x, 2);
  EXPECT_EQ(a.segment.y, 0);
  expectContains(a.message, "segment 1");
  expectContains(a.message, "(0.5, 0.5) -> (4.5, 0.5)");
  expectContains(a.message, describe(SegmentRule::kCrossesBlockedCell));
  expectContains(a.message, "cell (2, 0)");
  // Along the bottom border beside the blocked cell: rule (b).
  const PathCheck b = validatePath(g, Path{{0, 0}, {5, 0}});
  EXPECT_EQ(b.rule, PathRule::kSegmentBetweenBlockedCells);
  EXPECT_EQ(b.index, 0U);
  expectContains(b.message, "segment 0");
  expectContains(b.message, describe(SegmentRule::kBetweenBlockedCells));
  // Segment indices count repeated points: the bad segment is points 2 -> 3.
  const PathCheck r = validatePath(g, Path{{0.5, 1.5}, {0.5, 0.5}, {0.5, 0.5}, {4.5, 0.5}});
  EXPECT_EQ(r.index, 2U);
  expectContains(r.message, "segment 2");
}

TEST(PathValidator, PinchWedgeRuleSwNe) {
  const Grid g = pinchSwNe();
  // Free wedges at (2, 2): NW = {W, NW, N}, SE = {E, SE, S}.
  const PathCheck c = validatePath(g, Path{{1, 3}, {2, 2}, {3, 1}});  // NW -> SE
  EXPECT_EQ(c.rule, PathRule::kSqueezesThroughPinch);
  EXPECT_EQ(c.index, 1U);
  expectContains(c.message, "point 1 (2, 2)");
  expectContains(c.message, "pinch");
  EXPECT_EQ(validatePath(g, Path{{3, 1}, {2, 2}, {1, 3}}).rule, PathRule::kSqueezesThroughPinch);
  EXPECT_EQ(validatePath(g, Path{{2, 4}, {2, 2}, {4, 2}}).rule,
            PathRule::kSqueezesThroughPinch);  // N -> E
  EXPECT_EQ(validatePath(g, Path{{0, 2}, {2, 2}, {2, 0}}).rule,
            PathRule::kSqueezesThroughPinch);  // W -> S
  EXPECT_EQ(validatePath(g, Path{{1.5, 2.5}, {2, 2}, {2.5, 1.5}}).rule,
            PathRule::kSqueezesThroughPinch);  // non-lattice neighbours
  EXPECT_EQ(validatePath(g, Path{{1, 3}, {2, 2}, {2, 2}, {3, 1}}).rule,
            PathRule::kSqueezesThroughPinch);  // a repeated pinch point changes nothing
  // Bends within one wedge are allowed, including back the way it came.
  EXPECT_TRUE(validatePath(g, Path{{1, 3}, {2, 2}, {0, 2}}).valid());  // NW -> W
  EXPECT_TRUE(validatePath(g, Path{{2, 4}, {2, 2}, {0, 2}}).valid());  // N -> W
  EXPECT_TRUE(validatePath(g, Path{{2, 4}, {2, 2}, {1, 3}}).valid());  // N -> NW
  EXPECT_TRUE(validatePath(g, Path{{4, 2}, {2, 2}, {2, 0}}).valid());  // E -> S
  EXPECT_TRUE(validatePath(g, Path{{3, 1}, {2, 2}, {3, 1}}).valid());  // back again
  EXPECT_TRUE(validatePath(g, Path{{1.5, 2.5}, {2, 2}, {1.2, 2.9}}).valid());
  EXPECT_TRUE(validatePath(g, LatticePath{{2, 4}, {2, 2}, {0, 2}}).valid());
  // Ending or starting at the pinch is no bend.
  EXPECT_TRUE(validatePath(g, Path{{0, 4}, {2, 2}}).valid());
  EXPECT_TRUE(validatePath(g, Path{{2, 2}, {4, 0}}).valid());
}

TEST(PathValidator, PinchWedgeRuleSeNw) {
  const Grid g = pinchSeNw();
  // Free wedges at (2, 2): SW = {W, SW, S}, NE = {E, NE, N}.
  EXPECT_EQ(validatePath(g, Path{{1, 1}, {2, 2}, {3, 3}}).rule, PathRule::kSqueezesThroughPinch);
  EXPECT_EQ(validatePath(g, Path{{0, 2}, {2, 2}, {2, 4}}).rule, PathRule::kSqueezesThroughPinch);
  EXPECT_EQ(validatePath(g, Path{{2, 0}, {2, 2}, {4, 2}}).rule, PathRule::kSqueezesThroughPinch);
  EXPECT_EQ(validatePath(g, LatticePath{{1, 1}, {2, 2}, {2, 4}}).rule,
            PathRule::kSqueezesThroughPinch);
  EXPECT_TRUE(validatePath(g, Path{{0, 2}, {2, 2}, {2, 0}}).valid());  // W -> S
  EXPECT_TRUE(validatePath(g, Path{{1, 1}, {2, 2}, {0, 2}}).valid());  // SW -> W
  EXPECT_TRUE(validatePath(g, Path{{4, 2}, {2, 2}, {2, 4}}).valid());  // E -> N
  EXPECT_TRUE(validatePath(g, Path{{3, 3}, {2, 2}, {4, 2}}).valid());  // NE -> E
}

TEST(PathValidator, BendsAtOrdinaryVerticesAreFree) {
  const Grid g = gridFromRows({"....", ".@..", "....", "...."});  // convex corners only
  EXPECT_TRUE(validatePath(g, Path{{0, 1}, {1, 1}, {1, 0}}).valid());
  EXPECT_TRUE(validatePath(g, Path{{0, 0}, {2, 1}, {2, 3}, {0, 3}}).valid());
  EXPECT_TRUE(validatePath(g, LatticePath{{0, 0}, {2, 1}, {2, 3}, {0, 3}}).valid());
  EXPECT_FALSE(validatePath(g, LatticePath{{0, 0}, {2, 2}}).valid());
}

}  // namespace
}  // namespace hvg
