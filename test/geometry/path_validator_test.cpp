// Hand cases for the path rules (docs/geometry.md): ends on free closures, segments, and the
// pinch-wedge rule in both pinch orientations, plus the messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "hvg/domain/path_validator.h"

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

/// The free cell (dx, dy in {0, 1} offsets of SW corner) whose closed quadrant at the pinch v holds
/// the direction d, or -1: written from the definition, independently of pinchWedge.
int freeQuadrant(const Grid& g, const Vertex& v, double dx, double dy) {
  int found = -1;
  for (int q = 0; q < 4; ++q) {
    const int cx = q & 1;   // 0: west cells, 1: east cells
    const int cy = q >> 1;  // 0: south cells, 1: north cells
    const bool inX = cx ? dx >= 0 : dx <= 0;
    const bool inY = cy ? dy >= 0 : dy <= 0;
    if (inX && inY && (dx != 0 || dy != 0) && g.free(v.x - 1 + cx, v.y - 1 + cy)) found = q;
  }
  return found;
}

TEST(PathValidator, RandomPathsAgainstTheRules) {
  // Random short paths on pinch-rich maps, with lattice, quarter-integer and repeated points; the
  // expected verdict is assembled from the rules: finite points, free ends, valid segments
  // (checkSegment, itself checked against a brute force), and the wedge rule from the definition.
  std::mt19937_64 rng(99);
  long long paths = 0;
  long long squeezes = 0;
  long long valid = 0;
  for (int m = 0; m < 40; ++m) {
    Grid g(6, 6);
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x)
        if (((x + y) % 2 == 0) != (rng() % 6 == 0)) g.setBlocked(x, y, true);
    for (int t = 0; t < 2000; ++t) {
      Path p;
      const int n = 1 + static_cast<int>(rng() % 5);
      for (int i = 0; i < n; ++i) {
        if (i > 0 && rng() % 5 == 0) {
          p.push_back(p.back());  // a repeat
          continue;
        }
        p.push_back({static_cast<double>(rng() % 25) / 4.0, static_cast<double>(rng() % 25) / 4.0});
        if (rng() % 2) p.back() = {std::round(p.back().x), std::round(p.back().y)};
      }
      if (t % 3 == 1) {  // a walk of unit moves (a grid path), border and outside included
        p = {{static_cast<double>(rng() % 8) - 1.0, static_cast<double>(rng() % 8) - 1.0}};
        for (int i = 0; i < 6; ++i)
          p.push_back({p.back().x + static_cast<double>(static_cast<int>(rng() % 3) - 1),
                       p.back().y + static_cast<double>(static_cast<int>(rng() % 3) - 1)});
      }
      if (t % 3 == 0) {  // a bend at a pinch, from and to points near it
        std::vector<Vertex> pinches;
        for (int y = 1; y < 6; ++y)
          for (int x = 1; x < 6; ++x)
            if (g.isPinch(x, y)) pinches.push_back({x, y});
        if (!pinches.empty()) {
          const Vertex v = pinches[rng() % pinches.size()];
          const auto near = [&] {
            return Point{v.x + static_cast<double>(static_cast<int>(rng() % 9) - 4) / 4.0,
                         v.y + static_cast<double>(static_cast<int>(rng() % 9) - 4) / 4.0};
          };
          p = {near(), toPoint(v), near()};
        }
      }
      // Expected verdict.
      PathRule expected = PathRule::kValid;
      if (!g.inFreeClosure(p.front())) {
        expected = PathRule::kStartNotFree;
      } else if (!g.inFreeClosure(p.back())) {
        expected = PathRule::kGoalNotFree;
      } else {
        Path d;  // distinct consecutive points
        for (const Point& q : p)
          if (d.empty() || q != d.back()) d.push_back(q);
        for (size_t k = 1; k < d.size() && expected == PathRule::kValid; ++k) {
          const SegmentCheck c = checkSegment(g, d[k - 1], d[k]);
          if (!c.valid()) {
            expected = c.rule == SegmentRule::kCrossesBlockedCell
                           ? PathRule::kSegmentCrossesBlockedCell
                           : PathRule::kSegmentBetweenBlockedCells;
            break;
          }
          if (k < 2 || !isLattice(d[k - 1])) continue;
          const Vertex v = toVertex(d[k - 1]);
          if (!g.isPinch(v.x, v.y)) continue;
          const int in = freeQuadrant(g, v, d[k - 2].x - d[k - 1].x, d[k - 2].y - d[k - 1].y);
          const int out = freeQuadrant(g, v, d[k].x - d[k - 1].x, d[k].y - d[k - 1].y);
          if (in != out) expected = PathRule::kSqueezesThroughPinch;
        }
      }
      const PathCheck c = validatePath(g, p);
      ++paths;
      squeezes += expected == PathRule::kSqueezesThroughPinch;
      valid += expected == PathRule::kValid;
      ASSERT_EQ(c.rule, expected) << c.message << "\n"
                                  << g.toString() << "path of " << p.size() << " points";
      ASSERT_EQ(c.valid(), c.message.empty());
    }
  }
  std::printf("[ info ] %lld random paths, %lld valid, %lld squeeze through a pinch\n", paths,
              valid, squeezes);
  EXPECT_GT(squeezes, 100);
  EXPECT_GT(valid, 1000);
}

}  // namespace
}  // namespace hvg
