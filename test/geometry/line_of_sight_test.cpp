// Hand cases for each clause of the segment rules (docs/geometry.md): pinches in every direction,
// shared blocked edges, the map border, convex corners, endpoints on obstacles, non-lattice and
// non-finite endpoints, endpoints outside the map, and the reported cell or vertex.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "hvg/domain/line_of_sight.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// Rows are listed y = 0 first. Pinch at vertex (2, 2): cells (1, 1) (SW) and (2, 2) (NE) blocked.
Grid pinchSwNe() { return gridFromRows({"....", ".@..", "..@.", "...."}); }
// Pinch at vertex (2, 2): cells (2, 1) (SE) and (1, 2) (NW) blocked.
Grid pinchSeNw() { return gridFromRows({"....", "..@.", ".@..", "...."}); }

void expectRule(const Grid& g, Point a, Point b, SegmentRule rule, int x, int y) {
  const SegmentCheck c = checkSegment(g, a, b);
  EXPECT_EQ(c.rule, rule) << "(" << a.x << "," << a.y << ")->(" << b.x << "," << b.y << ") "
                          << describe(c.rule);
  EXPECT_EQ(lineOfSight(g, a, b), rule == SegmentRule::kValid);
  EXPECT_EQ(lineOfSight(g, b, a), rule == SegmentRule::kValid);
  if (c.rule == rule && rule != SegmentRule::kValid) {
    EXPECT_EQ(c.x, x) << "(" << a.x << "," << a.y << ")->(" << b.x << "," << b.y << ")";
    EXPECT_EQ(c.y, y) << "(" << a.x << "," << a.y << ")->(" << b.x << "," << b.y << ")";
  }
}

TEST(LineOfSight, PinchStraightThroughInEveryDirection) {
  for (const Grid& g : {pinchSwNe(), pinchSeNw()}) {
    ASSERT_TRUE(g.isPinch(2, 2));
    // Every line through the pinch vertex: axis, diagonal and other slopes, both ways.
    const int dirs[][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}, {2, 1}, {1, 2}, {2, -1}, {-1, 2}};
    for (const auto& d : dirs) {
      const Vertex a{2 - d[0], 2 - d[1]};
      const Vertex b{2 + d[0], 2 + d[1]};
      const SegmentCheck c = checkSegment(g, a, b);
      EXPECT_FALSE(c.valid()) << d[0] << "," << d[1];
      EXPECT_FALSE(checkSegment(g, b, a).valid()) << d[0] << "," << d[1];
      // Non-lattice endpoints on the same line.
      const Point pa{2 - 0.75 * d[0], 2 - 0.75 * d[1]};
      const Point pb{2 + 0.5 * d[0], 2 + 0.5 * d[1]};
      EXPECT_FALSE(lineOfSight(g, pa, pb)) << d[0] << "," << d[1];
    }
  }
  // Through the free wedges: the line passes between the two blocked cells (rule (b)).
  expectRule(pinchSwNe(), {1, 3}, {3, 1}, SegmentRule::kBetweenBlockedCells, 2, 2);
  expectRule(pinchSwNe(), {0, 2}, {4, 2}, SegmentRule::kBetweenBlockedCells, 2, 2);
  expectRule(pinchSwNe(), {2, 0}, {2, 4}, SegmentRule::kBetweenBlockedCells, 2, 2);
  expectRule(pinchSeNw(), {1, 1}, {3, 3}, SegmentRule::kBetweenBlockedCells, 2, 2);
  expectRule(pinchSeNw(), {0.5, 0.5}, {3.5, 3.5}, SegmentRule::kBetweenBlockedCells, 2, 2);
  // Through the blocked cells instead: rule (a), the first blocked cell along the walk.
  expectRule(pinchSwNe(), {1, 1}, {3, 3}, SegmentRule::kCrossesBlockedCell, 1, 1);
  // The reported cell does not depend on the direction: the walk runs left to right (bottom to
  // top for steep segments).
  expectRule(pinchSwNe(), {3, 3}, {1, 1}, SegmentRule::kCrossesBlockedCell, 1, 1);
}

TEST(LineOfSight, EndpointAtAPinch) {
  const Grid g = pinchSwNe();
  EXPECT_TRUE(lineOfSight(g, Vertex{2, 2}, Vertex{0, 4}));  // into the NW wedge
  EXPECT_TRUE(lineOfSight(g, Vertex{2, 2}, Vertex{4, 0}));  // into the SE wedge
  EXPECT_TRUE(lineOfSight(g, Vertex{2, 2}, Vertex{2, 4}));  // along NW's edge
  EXPECT_TRUE(lineOfSight(g, Vertex{2, 2}, Vertex{4, 2}));  // along SE's edge
  EXPECT_TRUE(lineOfSight(g, Point{2, 2}, Point{1.5, 2.75}));
  EXPECT_FALSE(lineOfSight(g, Vertex{2, 2}, Vertex{4, 4}));  // into blocked NE
  EXPECT_FALSE(lineOfSight(g, Vertex{2, 2}, Vertex{0, 0}));  // into blocked SW
  EXPECT_FALSE(lineOfSight(g, Point{2, 2}, Point{2.5, 2.25}));
}

TEST(LineOfSight, SharedBlockedEdge) {
  // Cells (1, 1) and (1, 2) share the edge y = 2, x in [1, 2]; (1, 1) and (2, 1) share x = 2.
  const Grid g = gridFromRows({"....", ".@@.", ".@..", "...."});
  expectRule(g, {0, 2}, {4, 2}, SegmentRule::kBetweenBlockedCells, 1, 2);
  expectRule(g, {1.5, 2}, {1.75, 2}, SegmentRule::kBetweenBlockedCells, 1, 2);  // inside the edge
  expectRule(g, {2, 0}, {2, 4}, SegmentRule::kBetweenBlockedCells, 2, 1);
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 2}, Vertex{1, 2}));  // ends where the edge starts
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 3}, Vertex{4, 3}));  // along one blocked cell's top
  EXPECT_TRUE(lineOfSight(g, Vertex{3, 0}, Vertex{3, 4}));  // along one blocked cell's side
  // Vertex (2, 2) has three blocked cells around it: reachable from the free one only.
  EXPECT_TRUE(lineOfSight(g, Vertex{3, 3}, Vertex{2, 2}));
  expectRule(g, {3, 1}, {1, 3}, SegmentRule::kCrossesBlockedCell, 1, 2);
}

TEST(LineOfSight, MapBorder) {
  // Cell (0, 1) blocked, on the left border.
  const Grid g = gridFromRows({"...", "@..", "..."});
  expectRule(g, {0, 0}, {0, 3}, SegmentRule::kBetweenBlockedCells, 0, 1);
  expectRule(g, {0, 1.25}, {0, 1.5}, SegmentRule::kBetweenBlockedCells, 0, 1);
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 0}, Vertex{0, 1}));
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 2}, Vertex{0, 3}));
  // Beside free cells the border is free to run along: all four sides of a free map.
  const Grid f(3, 2);
  EXPECT_TRUE(lineOfSight(f, Vertex{0, 0}, Vertex{3, 0}));
  EXPECT_TRUE(lineOfSight(f, Vertex{3, 0}, Vertex{3, 2}));
  EXPECT_TRUE(lineOfSight(f, Vertex{3, 2}, Vertex{0, 2}));
  EXPECT_TRUE(lineOfSight(f, Vertex{0, 2}, Vertex{0, 0}));
  EXPECT_TRUE(lineOfSight(f, Vertex{0, 0}, Vertex{3, 2}));
  // Bottom border beside a blocked cell: (1, 0) in row 0.
  const Grid b = gridFromRows({".@.", "..."});
  expectRule(b, {0, 0}, {3, 0}, SegmentRule::kBetweenBlockedCells, 1, 0);
}

// Segments along the last row and column of the bordered bits, for widths and heights around
// a word: the strip tests must not read past the grid's memory (the sanitizer suites check it).
TEST(LineOfSight, AlongTheFarBordersOfEverySize) {
  for (const int w : {1, 2, 3, 61, 62, 63, 64, 65, 127, 128})
    for (const int h : {1, 2, 63, 64, 65}) {
      SCOPED_TRACE(std::to_string(w) + " x " + std::to_string(h));
      Grid g(w, h);
      EXPECT_TRUE(lineOfSight(g, Vertex{0, h}, Vertex{w, h}));
      EXPECT_TRUE(lineOfSight(g, Vertex{w, 0}, Vertex{w, h}));
      EXPECT_TRUE(lineOfSight(g, Vertex{w - 1, h}, Vertex{w, h}));
      EXPECT_TRUE(lineOfSight(g, Vertex{w, h - 1}, Vertex{w, h}));
      g.setBlocked(w - 1, h - 1, true);
      EXPECT_FALSE(lineOfSight(g, Vertex{0, h}, Vertex{w, h}));
      EXPECT_FALSE(lineOfSight(g, Vertex{w, 0}, Vertex{w, h}));
      EXPECT_EQ(lineOfSight(g, Point{0.0, static_cast<double>(h)},
                            Point{static_cast<double>(w), static_cast<double>(h)}),
                checkSegment(g, Vertex{0, h}, Vertex{w, h}).valid());
    }
}

TEST(LineOfSight, GrazingConvexCorners) {
  const Grid g = gridFromRows({"....", ".@..", "....", "...."});  // (1, 1) blocked
  ASSERT_TRUE(g.isConvexCorner(1, 1));
  ASSERT_TRUE(g.isConvexCorner(2, 2));
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 2}, Vertex{2, 0}));  // touches corner (1, 1)
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 0}, Vertex{4, 2}));  // touches corner (2, 1)
  EXPECT_TRUE(lineOfSight(g, Vertex{1, 4}, Vertex{3, 0}));  // touches corner (2, 2)
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 1}, Vertex{4, 1}));  // along the bottom edge
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 4}, Vertex{4, 0}));  // x + y = 4 touches corner (2, 2)
  expectRule(g, {0.5, 3}, {3.5, 0}, SegmentRule::kCrossesBlockedCell, 1, 1);  // x + y = 3.5
  expectRule(g, {0, 3}, {3, 0}, SegmentRule::kCrossesBlockedCell, 1, 1);      // its diagonal
  expectRule(g, {0.5, 1.5}, {3, 1.5}, SegmentRule::kCrossesBlockedCell, 1, 1);
  expectRule(g, {0, 0}, {4, 3}, SegmentRule::kCrossesBlockedCell, 1, 1);  // y = 3x/4 enters
}

TEST(LineOfSight, EndpointsOnObstacleBoundaries) {
  const Grid g = gridFromRows({"....", ".@..", "....", "...."});
  EXPECT_TRUE(lineOfSight(g, Vertex{1, 1}, Vertex{0, 0}));
  EXPECT_TRUE(lineOfSight(g, Point{1.5, 1}, Point{1.5, 0}));   // from the middle of an edge
  EXPECT_TRUE(lineOfSight(g, Point{1.5, 1}, Point{3.5, 1}));   // along it, then on
  EXPECT_TRUE(lineOfSight(g, Point{2, 1.5}, Point{4, 0.5}));   // from the right side, away
  EXPECT_FALSE(lineOfSight(g, Point{1.5, 1}, Point{1.5, 2}));  // into the cell
  EXPECT_FALSE(lineOfSight(g, Point{2, 1.5}, Point{0, 1.5}));  // into the cell from its side
  EXPECT_FALSE(lineOfSight(g, Vertex{1, 1}, Vertex{2, 2}));    // its diagonal
}

TEST(LineOfSight, NonLatticeEndpointsAndReportedCell) {
  const Grid g = gridFromRows({"..@@..", "......"});
  expectRule(g, {0.5, 0.5}, {5.5, 0.5}, SegmentRule::kCrossesBlockedCell, 2, 0);
  expectRule(g, {5.5, 0.5}, {0.5, 0.5}, SegmentRule::kCrossesBlockedCell, 2, 0);
  expectRule(g, {2.25, 2}, {3.75, 0}, SegmentRule::kCrossesBlockedCell, 3, 0);  // steep: upwards
  expectRule(g, {3.75, 0}, {2.25, 2}, SegmentRule::kCrossesBlockedCell, 3, 0);
  expectRule(g, {0.5, 1.5}, {5.5, 1.5}, SegmentRule::kValid, 0, 0);
  expectRule(g, {0.1, 1.9}, {5.9, 0.9}, SegmentRule::kValid, 0, 0);  // below y = 1 past x = 5.32
  expectRule(g, {0.1, 1.9}, {4.9, 0.1}, SegmentRule::kCrossesBlockedCell, 2, 0);  // y < 1 past 2.5
  EXPECT_TRUE(lineOfSight(g, Point{0.25, 0.25}, Point{1.999, 1.999}));
  EXPECT_TRUE(lineOfSight(g, Point{2, 1}, Point{4, 1}));  // along the top of both cells
  // One ulp from lattice lines: decided exactly.
  const double justAbove = std::nextafter(1.0, 2.0);
  const double justBelow = std::nextafter(1.0, 0.0);
  EXPECT_TRUE(lineOfSight(g, Point{0.5, justAbove}, Point{5.5, justAbove}));
  EXPECT_FALSE(lineOfSight(g, Point{0.5, justBelow}, Point{5.5, justBelow}));
  EXPECT_TRUE(lineOfSight(g, Point{1, 0}, Point{2, 1}));  // to the corner of (2, 0)
  EXPECT_FALSE(lineOfSight(g, Point{1, 0}, Point{2.5, justBelow}));
  EXPECT_TRUE(lineOfSight(g, Point{1, 0}, Point{2, justAbove}));  // ends beside (2, 0)
}

TEST(LineOfSight, NotFiniteAndOutside) {
  const Grid g(3, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkSegment(g, Point{nan, 0}, Point{1, 1}).rule, SegmentRule::kNotFinite);
  EXPECT_EQ(checkSegment(g, Point{0, 0}, Point{1, inf}).rule, SegmentRule::kNotFinite);
  EXPECT_EQ(checkSegment(g, Point{-inf, 0}, Point{1, 1}).rule, SegmentRule::kNotFinite);
  // Outside the map everything is blocked.
  EXPECT_FALSE(lineOfSight(g, Vertex{-1, 0}, Vertex{1, 1}));
  EXPECT_FALSE(lineOfSight(g, Vertex{0, 0}, Vertex{4, 0}));
  EXPECT_FALSE(lineOfSight(g, Point{1.5, 1.5}, Point{1.5, 3.25}));
  EXPECT_FALSE(lineOfSight(g, Vertex{0, 4}, Vertex{3, 4}));
  EXPECT_FALSE(lineOfSight(g, Point{1e300, 0}, Point{0, 0}));
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 3}, Vertex{3, 3}));  // the top border beside free cells
  // A zero-length segment has no interior: nothing to break.
  EXPECT_TRUE(lineOfSight(g, Point{1.5, 1.5}, Point{1.5, 1.5}));
  // An empty map: every segment of positive length is outside.
  EXPECT_FALSE(lineOfSight(Grid(0, 0), Vertex{0, 0}, Vertex{1, 0}));
  EXPECT_FALSE(lineOfSight(Grid(1, 0), Vertex{0, 0}, Vertex{1, 0}));
}

TEST(LineOfSight, DescribeNamesTheRules) {
  EXPECT_STREQ(describe(SegmentRule::kValid), "valid");
  EXPECT_NE(std::string(describe(SegmentRule::kCrossesBlockedCell)).find("interior"),
            std::string::npos);
  EXPECT_NE(std::string(describe(SegmentRule::kBetweenBlockedCells)).find("pinch"),
            std::string::npos);
  EXPECT_NE(std::string(describe(SegmentRule::kNotFinite)).find("finite"), std::string::npos);
}

TEST(LineOfSight, LongSegmentsOnALargeMap) {
  // Word-level column tests across a 300 x 200 map: a wall with one gap at x = 150.
  Grid g(300, 200);
  for (int y = 0; y < 200; ++y)
    if (y != 100) g.setBlocked(150, y, true);
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 0}, Vertex{300, 200}));   // through (150, 100)
  EXPECT_FALSE(lineOfSight(g, Vertex{0, 1}, Vertex{300, 200}));  // misses the gap
  EXPECT_TRUE(lineOfSight(g, Point{0, 100.5}, Point{300, 100.5}));
  EXPECT_FALSE(lineOfSight(g, Point{0, 100.5}, Point{300, 101.5}));
  EXPECT_TRUE(lineOfSight(g, Vertex{0, 100}, Vertex{300, 101}));  // y from 100 to 101: in the gap
}

// The one predicate against the walk: lineOfSight gives checkSegment's verdict on every pair of
// lattice vertices of small random grids (pinches, borders, axis-parallel runs, diagonals through
// vertices, both directions), on random long pairs of larger ones, and on random segments with
// ends off the lattice (cell centres, arbitrary points, lattice points mixed), where its sampled
// pre-test must only ever reject segments the walk rejects.
TEST(LineOfSight, OnePredicateAgreesWithTheWalk) {
  size_t checked = 0;
  size_t clear = 0;
  for (int size : {1, 3, 9, 17}) {
    for (double density : {0.1, 0.3, 0.5}) {
      const Grid g = test::randomGrid(size, size + 2, density, 77 + size);
      for (int ay = 0; ay <= g.height(); ++ay)
        for (int ax = 0; ax <= g.width(); ++ax)
          for (int by = 0; by <= g.height(); ++by)
            for (int bx = 0; bx <= g.width(); ++bx) {
              const Vertex a{ax, ay};
              const Vertex b{bx, by};
              const bool expected = checkSegment(g, a, b).valid();
              ASSERT_EQ(lineOfSight(g, a, b), expected)
                  << size << " " << density << " (" << ax << "," << ay << ")-(" << bx << "," << by
                  << ")";
              ++checked;
              clear += expected;
            }
    }
  }
  std::mt19937 rng(5);
  for (double density : {0.02, 0.1, 0.4}) {
    const Grid g = test::randomGrid(300, 200, density, 9);
    std::uniform_int_distribution<int> x(0, g.width());
    std::uniform_int_distribution<int> y(0, g.height());
    for (int i = 0; i < 20000; ++i) {
      const Vertex a{x(rng), y(rng)};
      const Vertex b{x(rng), y(rng)};
      const bool expected = checkSegment(g, a, b).valid();
      ASSERT_EQ(lineOfSight(g, a, b), expected)
          << density << " (" << a.x << "," << a.y << ")-(" << b.x << "," << b.y << ")";
      ASSERT_EQ(lineOfSight(g, toPoint(a), toPoint(b)), expected);
      ++checked;
      clear += expected;
    }
  }
  EXPECT_GT(checked, 200000U);
  EXPECT_GT(clear, 10000U);  // both answers are exercised
  size_t blocked = 0;
  for (double density : {0.05, 0.2, 0.4}) {
    const Grid g = test::randomGrid(120, 90, density, 21);
    std::uniform_real_distribution<double> x(0.0, g.width());
    std::uniform_real_distribution<double> y(0.0, g.height());
    std::uniform_int_distribution<int> ix(0, g.width());
    std::uniform_int_distribution<int> iy(0, g.height());
    for (int i = 0; i < 20000; ++i) {
      const Point a = i % 3 == 0 ? Point{std::floor(x(rng)) + 0.5, std::floor(y(rng)) + 0.5}
                                 : Point{x(rng), y(rng)};
      const Point b = i % 2 == 0 ? Point{static_cast<double>(ix(rng)), static_cast<double>(iy(rng))}
                                 : Point{x(rng), y(rng)};
      const bool expected = checkSegment(g, a, b).valid();
      ASSERT_EQ(lineOfSight(g, a, b), expected)
          << density << " (" << a.x << "," << a.y << ")-(" << b.x << "," << b.y << ")";
      blocked += !expected;
    }
  }
  EXPECT_GT(blocked, 10000U);
}

}  // namespace
}  // namespace hvg
