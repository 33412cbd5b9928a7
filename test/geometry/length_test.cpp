// isNotLonger: exact ties with different geometry, differences far below double rounding, and
// random lattice paths against a 100-digit reference.
#include "hvg/geometry/length.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <random>
#include <vector>

namespace hvg {
namespace {

using Big = boost::multiprecision::cpp_bin_float_100;

Big bigLength(const Path& p) {
  Big len = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    const Big dx = Big(p[i].x) - Big(p[i - 1].x);
    const Big dy = Big(p[i].y) - Big(p[i - 1].y);
    len += sqrt(dx * dx + dy * dy);
  }
  return len;
}

// A path from (0, 0) through the given steps.
Path walk(const std::vector<Point>& steps) {
  Path p{{0, 0}};
  for (const Point& s : steps) p.push_back({p.back().x + s.x, p.back().y + s.y});
  return p;
}

TEST(Length, DiagonalRunEqualsItsSegment) {
  for (int k = 1; k <= 300; ++k) {
    Path run{{0, 0}};
    for (int i = 1; i <= k; ++i) run.push_back({static_cast<double>(i), static_cast<double>(i)});
    const Path chord{{0, 0}, {static_cast<double>(k), static_cast<double>(k)}};
    EXPECT_TRUE(isNotLonger(chord, run)) << k;
    EXPECT_TRUE(isNotLonger(run, chord)) << k;
  }
}

TEST(Length, TiesBetweenDependentRoots) {
  // 35 sqrt13 + 36 sqrt13 = 25 sqrt13 + 46 sqrt13, along different vectors.
  const Path a = walk({{7, 126}, {72, 108}});
  const Path b = walk({{5, 90}, {92, 138}});
  EXPECT_TRUE(isNotLonger(a, b));
  EXPECT_TRUE(isNotLonger(b, a));
  // sqrt(50) = 5 sqrt(2).
  EXPECT_TRUE(isNotLonger(walk({{7, 1}}), walk({{5, 5}})));
  EXPECT_TRUE(isNotLonger(walk({{5, 5}}), walk({{1, 7}})));
}

TEST(Length, DifferenceBelowTheDoubleFilter) {
  // sqrt(5437) + sqrt(25636) is sqrt(6770) + sqrt(22973) - 4.9e-14 (relative 2e-16).
  const Path shorter = walk({{26, 69}, {6, 160}});
  const Path longer = walk({{23, 79}, {53, 142}});
  ASSERT_LT(bigLength(shorter), bigLength(longer));
  EXPECT_TRUE(isNotLonger(shorter, longer));
  EXPECT_FALSE(isNotLonger(longer, shorter));
  // sqrt(13381) + sqrt(29768) is sqrt(17289) + sqrt(24562) - 8.0e-14.
  const Path s2 = walk({{66, 95}, {98, 142}});
  const Path l2 = walk({{60, 117}, {89, 129}});
  ASSERT_LT(bigLength(s2), bigLength(l2));
  EXPECT_TRUE(isNotLonger(s2, l2));
  EXPECT_FALSE(isNotLonger(l2, s2));
}

TEST(Length, RandomLatticePathsAgreeWithTheReference) {
  std::mt19937_64 rng(20261213);
  std::uniform_int_distribution<int> coord(-60, 60);
  size_t ties = 0, strict = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    std::vector<Point> steps(1 + rng() % 12);
    for (Point& s : steps) s = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    const Path a = walk(steps);
    // Same segments, shuffled and mirrored: the same length exactly, other doubles on the way.
    std::vector<Point> moved = steps;
    std::shuffle(moved.begin(), moved.end(), rng);
    for (Point& s : moved) {
      if (rng() & 1) std::swap(s.x, s.y);
      if (rng() & 1) s.x = -s.x;
    }
    const Path b = walk(moved);
    EXPECT_TRUE(isNotLonger(a, b));
    EXPECT_TRUE(isNotLonger(b, a));
    ++ties;
    // One step nudged by a unit: decided as the reference says.
    moved[rng() % moved.size()].x += (rng() & 1) ? 1 : -1;
    const Path c = walk(moved);
    const Big la = bigLength(a), lc = bigLength(c);
    EXPECT_EQ(isNotLonger(a, c), la <= lc) << iter;
    EXPECT_EQ(isNotLonger(c, a), lc <= la) << iter;
    strict += la != lc;
  }
  EXPECT_EQ(ties, 4000U);
  EXPECT_GT(strict, 3000U);
}

TEST(Length, NonLatticePaths) {
  const Path a{{0.5, 0.25}, {3.75, 2.125}, {9.25, 4.375}};
  Path b{a[0], a[0], {2.125, 1.1875}, a[1], {6.5, 3.25}, a[2]};  // midpoints, a repeat
  EXPECT_EQ(dropStraightPoints(b), a);
  EXPECT_TRUE(isNotLonger(a, b));
  EXPECT_TRUE(isNotLonger(b, a));
  const Path detour{{0.5, 0.25}, {3.75, 2.5}, {9.25, 4.375}};
  EXPECT_TRUE(isNotLonger(a, detour));
  EXPECT_FALSE(isNotLonger(detour, a));
  // A point past the end of a run is a turn back, not a straight point.
  const Path back{{0, 0}, {4, 0}, {2, 0}};
  EXPECT_EQ(dropStraightPoints(back), back);
  // Off the line by one ulp: kept.
  const Path bent{{0, 0}, {1, std::nextafter(1.0, 2.0)}, {2, 2}};
  EXPECT_EQ(dropStraightPoints(bent), bent);
}

}  // namespace
}  // namespace hvg
