// joinCandidates / joinVertex: the corners a point off the lattice joins the lattice through,
// against a brute force over every lattice vertex of small random maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hvg/domain/join.h"
#include "hvg/domain/line_of_sight.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// Every vertex that is a corner of a free cell whose closure holds p and that p sees.
std::vector<Vertex> bruteForce(const Grid& g, const Point& p) {
  std::vector<Vertex> out;
  for (int y = 0; y <= g.height(); ++y)
    for (int x = 0; x <= g.width(); ++x) {
      bool corner = false;
      for (int cy = y - 1; cy <= y; ++cy)
        for (int cx = x - 1; cx <= x; ++cx)
          corner = corner ||
                   (!g.blocked(cx, cy) && p.x >= cx && p.x <= cx + 1 && p.y >= cy && p.y <= cy + 1);
      if (corner && checkSegment(g, p, toPoint(Vertex{x, y})).valid()) out.push_back({x, y});
    }
  return out;
}

TEST(Join, CandidatesAreTheVisibleCornersInOrder) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> quarter(0, 4 * 12);
  int joined = 0, pinchesLast = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Grid g = test::randomGrid(12, 12, 0.35, seed);
    for (int k = 0; k < 200; ++k) {
      // Points on a quarter-cell lattice: inside cells, on edges and on vertices.
      const Point p{quarter(rng) / 4.0, quarter(rng) / 4.0};
      std::vector<Vertex> got = joinCandidates(g, p);
      std::vector<Vertex> want = bruteForce(g, p);
      ASSERT_EQ(got.size(), want.size()) << p.x << "," << p.y << "\n" << g.toString();
      // Order: p first if it is a vertex, non-pinches before pinches, nearer first.
      for (size_t i = 0; i + 1 < got.size(); ++i) {
        const Vertex a = got[i], b = got[i + 1];
        const bool aAtP = toPoint(a) == p, bAtP = toPoint(b) == p;
        ASSERT_FALSE(bAtP) << "p itself must come first";
        if (aAtP) continue;
        const bool ap = g.isPinch(a.x, a.y), bp = g.isPinch(b.x, b.y);
        ASSERT_TRUE(!ap || bp);
        if (ap == bp) {
          ASSERT_LE(distance(p, toPoint(a)), distance(p, toPoint(b)));
        }
        pinchesLast += ap != bp;
      }
      std::sort(got.begin(), got.end());
      std::sort(want.begin(), want.end());
      ASSERT_EQ(got, want);
      const std::optional<Vertex> v = joinVertex(g, p);
      if (isLattice(p)) {
        ASSERT_TRUE(v && toPoint(*v) == p);
        continue;
      }
      const bool anyNonPinch = std::any_of(want.begin(), want.end(),
                                           [&g](const Vertex& w) { return !g.isPinch(w.x, w.y); });
      ASSERT_EQ(v.has_value(), anyNonPinch);
      if (v) {
        EXPECT_FALSE(g.isPinch(v->x, v->y));
        ++joined;
      }
    }
  }
  EXPECT_GT(joined, 1000);
  EXPECT_GT(pinchesLast, 0);
}

TEST(Join, PointsOutsideTheFreeCellsJoinNothing) {
  Grid g(4, 4);
  g.setBlocked(1, 1, true);
  EXPECT_TRUE(joinCandidates(g, {1.5, 1.5}).empty());
  EXPECT_FALSE(joinVertex(g, {1.5, 1.5}));
  EXPECT_TRUE(joinCandidates(g, {-0.5, 2.0}).empty());
  EXPECT_TRUE(joinCandidates(g, {std::nan(""), 1.0}).empty());
  EXPECT_TRUE(joinCandidates(g, {1.0, std::numeric_limits<double>::infinity()}).empty());
  // A point on the blocked cell's edge joins through the free cell beside it.
  const std::vector<Vertex> edge = joinCandidates(g, {1.5, 1.0});
  ASSERT_EQ(edge.size(), 4U);
  EXPECT_TRUE(std::count(edge.begin(), edge.end(), Vertex{1, 0}) == 1);
}

}  // namespace
}  // namespace hvg
