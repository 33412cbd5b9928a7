// inflateGrid: equal to a brute-force exact reference (every free cell against every blocked cell
// and the outside, squared gaps against R^2 in exact rationals) on random small grids; the disc
// table and the exact R^2 comparison by hand; and clearance: every A*, JPS, Theta* and ANYA path on
// an inflated grid, and its HVG tautening, keeps distance >= R from every obstacle of the original
// map (exact segment-to-square distances, test/support/clearance.h).
#include "hvg/domain/inflate.h"

#include <gtest/gtest.h>

#include <CGAL/Gmpq.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "support/clearance.h"
#include "support/test_support.h"

namespace {

using Rational = CGAL::Gmpq;

bool lessThanSquareReference(int64_t n, double r) {
  const Rational rr(r);
  return Rational(static_cast<long>(n)) < rr * rr;
}

// Brute force: cell C is blocked iff blocked in g or some obstacle's closure is closer than r.
hvg::Grid inflateReference(const hvg::Grid& g, double r, hvg::InflateBorder border) {
  const int w = g.width();
  const int h = g.height();
  std::vector<uint8_t> mask(static_cast<size_t>(w) * h, 0);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx) {
      bool blocked = g.blocked(cx, cy);
      for (int by = 0; by < h && !blocked && r > 0; ++by)
        for (int bx = 0; bx < w && !blocked; ++bx) {
          if (!g.blocked(bx, by)) continue;
          const int64_t gx = std::max(0, std::abs(cx - bx) - 1);
          const int64_t gy = std::max(0, std::abs(cy - by) - 1);
          blocked = lessThanSquareReference(gx * gx + gy * gy, r);
        }
      if (!blocked && r > 0 && border == hvg::InflateBorder::kOutsideIsObstacle) {
        const int64_t gap = std::min({cx, cy, w - 1 - cx, h - 1 - cy});
        blocked = lessThanSquareReference(gap * gap, r);
      }
      mask[static_cast<size_t>(cy) * w + cx] = blocked;
    }
  return hvg::Grid(w, h, mask);
}

// Radii that sit on or next to integer squared gaps, where a rounded R^2 would be wrong.
std::vector<double> trickyRadii() {
  std::vector<double> radii = {0.0, 1e-9, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.2};
  for (const int n : {1, 2, 4, 5, 8, 9, 10, 13}) {
    const double s = std::sqrt(static_cast<double>(n));
    radii.push_back(s);
    radii.push_back(std::nextafter(s, 0.0));
    radii.push_back(std::nextafter(s, 10.0));
  }
  return radii;
}

TEST(LessThanSquare, MatchesExactRationalsNextToSquareRoots) {
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int64_t n = 0; n <= 2000; ++n) {
    const double s = std::sqrt(static_cast<double>(n));
    for (double r : {s, std::nextafter(s, 0.0), std::nextafter(s, 1e9), s + 0.25}) {
      for (int64_t m : {n - 1, n, n + 1}) {
        ASSERT_EQ(hvg::lessThanSquare(m, r), lessThanSquareReference(m, r))
            << "n " << m << " r " << r;
        ++checked;
      }
    }
  }
  std::uniform_real_distribution<double> u(0.0, 3000.0);
  for (int i = 0; i < 20000; ++i) {
    const double r = u(rng);
    const auto n = static_cast<int64_t>(std::floor(r * r)) + static_cast<int64_t>(i % 3) - 1;
    ASSERT_EQ(hvg::lessThanSquare(n, r), lessThanSquareReference(n, r)) << n << " " << r;
  }
  EXPECT_GT(checked, 20000);
}

TEST(InflationHalfWidths, SmallDiscsByHand) {
  // R = 1: rows 0 and 1 reach |dx| = 1 (gaps 0); row 2 has gap 1, not < 1.
  EXPECT_EQ(hvg::inflationHalfWidths(1.0), (std::vector<int>{1, 1}));
  // R = 1.5: gap (1, 1) has squared distance 2 < 2.25, gap (2, 0) has 4.
  EXPECT_EQ(hvg::inflationHalfWidths(1.5), (std::vector<int>{2, 2, 2}));
  // R = sqrt(2) rounds below 1.41421356...; its exact square is just over 2 or just under it.
  const double r = std::sqrt(2.0);
  const bool over = lessThanSquareReference(2, r);
  EXPECT_EQ(hvg::inflationHalfWidths(r),
            over ? std::vector<int>({2, 2, 2}) : std::vector<int>({2, 2, 1}));
  EXPECT_TRUE(hvg::inflationHalfWidths(0.0).empty());
  EXPECT_EQ(hvg::inflationHalfWidths(1e-12), (std::vector<int>{1, 1}));
}

TEST(InflateGrid, EqualsTheBruteForceReferenceOnRandomGrids) {
  std::mt19937_64 rng(2026);
  int grids = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 14);
    const int h = 1 + static_cast<int>(rng() % 14);
    const double density = std::vector<double>{0.02, 0.1, 0.25, 0.5}[trial % 4];
    const hvg::Grid g = hvg::test::randomGrid(w, h, density, rng());
    for (const double r : trickyRadii())
      for (const auto border :
           {hvg::InflateBorder::kOutsideIsObstacle, hvg::InflateBorder::kOutsideIgnored}) {
        const hvg::Grid got = hvg::inflateGrid(g, r, border);
        const hvg::Grid want = inflateReference(g, r, border);
        ASSERT_EQ(got.toString(), want.toString())
            << "radius " << r << " border " << static_cast<int>(border) << " on\n"
            << g.toString();
        ++grids;
      }
  }
  EXPECT_EQ(grids, 120 * static_cast<int>(trickyRadii().size()) * 2);
}

// The disc of inflationHalfWidths stamped around every blocked cell (and the border strip): the
// rule as a table, for grids and radii too large for the brute force.
hvg::Grid inflateByStamps(const hvg::Grid& g, double r, hvg::InflateBorder border) {
  const int w = g.width();
  const int h = g.height();
  std::vector<uint8_t> mask(static_cast<size_t>(w) * h, 0);
  const std::vector<int> table = hvg::inflationHalfWidths(r);
  for (int by = 0; by < h; ++by)
    for (int bx = 0; bx < w; ++bx) {
      if (!g.blocked(bx, by)) continue;
      mask[static_cast<size_t>(by) * w + bx] = 1;
      for (size_t k = 0; k < table.size() && static_cast<int>(k) < h; ++k)
        for (const int y : {by - static_cast<int>(k), by + static_cast<int>(k)}) {
          if (y < 0 || y >= h) continue;
          const int x0 = std::max(0, bx - table[k]);
          const int x1 = std::min(w - 1, bx + table[k]);
          for (int x = x0; x <= x1; ++x) mask[static_cast<size_t>(y) * w + x] = 1;
        }
    }
  if (border == hvg::InflateBorder::kOutsideIsObstacle && r > 0)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int64_t gap = std::min({x, y, w - 1 - x, h - 1 - y});
        if (hvg::lessThanSquare(gap * gap, r)) mask[static_cast<size_t>(y) * w + x] = 1;
      }
  return hvg::Grid(w, h, mask);
}

TEST(InflateGrid, EqualsTheDiscStampsOnLargerGridsAndRadii) {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 16; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 180);
    const int h = 20 + static_cast<int>(rng() % 120);
    const double density = std::vector<double>{0.001, 0.01, 0.05, 0.3}[trial % 4];
    const hvg::Grid g = hvg::test::randomGrid(w, h, density, rng());
    for (const double r :
         {1.5, 7.3, 25.0, std::sqrt(1000.0), std::nextafter(40.0, 0.0), 80.0, 300.0})
      for (const auto border :
           {hvg::InflateBorder::kOutsideIsObstacle, hvg::InflateBorder::kOutsideIgnored})
        ASSERT_EQ(hvg::inflateGrid(g, r, border).toString(),
                  inflateByStamps(g, r, border).toString())
            << "trial " << trial << " (" << w << " x " << h << ") radius " << r;
  }
}

TEST(InflateGrid, LongRowsAndColumnsAtTheSideLimit) {
  // One blocked cell in a row (column) of 2^20 cells: the cells with a gap below R, |d| - 1 < R.
  const int n = 1 << 20;
  hvg::Grid row(n, 1);
  row.setBlocked(n / 2, 0, true);
  hvg::Grid column(1, n);
  column.setBlocked(0, n / 3, true);
  for (const double r : {1000.5, 1001.0, 4e5, 1e7}) {
    const auto reach = static_cast<size_t>(std::min<double>(std::ceil(r), n));  // |d| <= ceil(R)
    const auto ignored = hvg::InflateBorder::kOutsideIgnored;
    const hvg::Grid a = hvg::inflateGrid(row, r, ignored);
    const hvg::Grid b = hvg::inflateGrid(column, r, ignored);
    const auto freeOf = [&](size_t at) {
      const size_t lo = at >= reach ? at - reach : 0;
      const size_t hi = std::min<size_t>(n - 1, at + reach);
      return static_cast<size_t>(n) - (hi - lo + 1);
    };
    EXPECT_EQ(a.freeCount(), freeOf(n / 2)) << r;
    EXPECT_EQ(b.freeCount(), freeOf(n / 3)) << r;
    if (n / 2 + reach + 1 < static_cast<size_t>(n)) {
      EXPECT_TRUE(a.blocked(static_cast<int>(n / 2 + reach), 0)) << r;
      EXPECT_TRUE(a.free(static_cast<int>(n / 2 + reach + 1), 0)) << r;
    }
  }
}

TEST(InflateGrid, BorderRuleAndErrors) {
  const hvg::Grid open(6, 5);
  EXPECT_EQ(hvg::inflateGrid(open, 0.0).toString(), open.toString());
  EXPECT_EQ(hvg::inflateGrid(open, 1.0, hvg::InflateBorder::kOutsideIgnored).freeCount(), 30u);
  // The outside is an obstacle: a ring one cell wide for 0 < R <= 1, two for 1 < R <= 2.
  EXPECT_EQ(hvg::inflateGrid(open, 1.0).freeCount(), 4u * 3u);
  EXPECT_EQ(hvg::inflateGrid(open, 1.0000001).freeCount(), 2u * 1u);
  EXPECT_EQ(hvg::inflateGrid(open, 3.0).freeCount(), 0u);
  EXPECT_THROW(hvg::inflateGrid(open, -1.0), hvg::Error);
  EXPECT_THROW(hvg::inflateGrid(open, std::nan("")), hvg::Error);
  EXPECT_THROW(hvg::inflateGrid(open, INFINITY), hvg::Error);
  // A huge radius is clamped by the map, not looped over.
  const hvg::Grid one = hvg::gridFromRows({"....@...."});
  EXPECT_EQ(hvg::inflateGrid(one, 1e12, hvg::InflateBorder::kOutsideIgnored).freeCount(), 0u);
}

TEST(RadiusInCells, RoundsUpOnlyWhenJustBelowAnInteger) {
  EXPECT_EQ(0.15 / 0.05, 2.9999999999999996);  // why the rounding exists
  EXPECT_EQ(hvg::radiusInCells(0.15, 0.05), 3.0);
  EXPECT_EQ(hvg::radiusInCells(0.1, 0.05), 2.0);
  EXPECT_EQ(hvg::radiusInCells(0.07, 0.05), 0.07 / 0.05);
  EXPECT_EQ(hvg::radiusInCells(1.0 + 1e-6, 1.0), 1.0 + 1e-6);  // above an integer: kept
  EXPECT_EQ(hvg::radiusInCells(0.0, 0.05), 0.0);
  EXPECT_THROW(hvg::radiusInCells(-1.0, 0.05), hvg::Error);
  EXPECT_THROW(hvg::radiusInCells(1.0, 0.0), hvg::Error);
  EXPECT_THROW(hvg::radiusInCells(1.0, std::nan("")), hvg::Error);
}

// Every planner's path on the inflated grid, and HVG's tautening of it, stays >= R away from the
// original obstacles (and the outside).
TEST(InflateGrid, PlannerAndHvgPathsKeepTheirClearance) {
  std::mt19937_64 rng(14);
  hvg::HvgEngine engine;
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const hvg::Grid original = hvg::test::randomGrid(48, 40, trial % 2 ? 0.04 : 0.08, rng());
    for (const double r : {0.5, 1.0, std::sqrt(2.0), 2.3}) {
      const hvg::Grid inflated = hvg::inflateGrid(original, r);
      if (inflated.freeCount() < 20) continue;
      for (const char* name : {"astar", "jps", "theta", "anya"}) {
        std::unique_ptr<hvg::GridSearch> search = hvg::makeSearch(name, inflated);
        for (int q = 0; q < 3; ++q) {
          const hvg::Vertex s = hvg::test::randomVertexTouchingFree(inflated, rng);
          const hvg::Vertex t = hvg::test::randomVertexTouchingFree(inflated, rng);
          const hvg::SearchResult found = search->search(s, t);
          if (!found.found) continue;
          const hvg::Path path = hvg::toPath(found.path);
          ASSERT_TRUE(hvg::validatePath(inflated, path).valid());
          const hvg::test::ClearanceCheck c = hvg::test::checkClearance(original, path, r);
          EXPECT_TRUE(c.ok) << name << " radius " << r << ": " << c.why;
          const hvg::HvgResult taut = engine.run(inflated, path);
          const hvg::test::ClearanceCheck ct = hvg::test::checkClearance(original, taut.path, r);
          EXPECT_TRUE(ct.ok) << name << " + hvg radius " << r << ": " << ct.why;
          EXPECT_LE(taut.length, found.length + 1e-9);
          checked += 2;
        }
      }
    }
  }
  EXPECT_GT(checked, 300);
}

// HVG_INFLATE_TIMING=1 prints inflateGrid's wall time on large maps (no timed assertion).
TEST(InflateGrid, TimingOnLargeMaps) {
  if (!std::getenv("HVG_INFLATE_TIMING")) GTEST_SKIP() << "set HVG_INFLATE_TIMING=1 to run";
  std::vector<std::pair<std::string, hvg::Grid>> maps;
  if (hvg::test::haveSharedMaps())
    maps.emplace_back("Berlin_0_512", hvg::readMovingAiMap(hvg::test::sharedMapsDir() +
                                                           "/street/512/Berlin_0_512.map"));
  for (const int side : {512, 4096})
    for (const double density : {0.1, 0.3})
      maps.emplace_back(std::to_string(side) + "^2 at " + std::to_string(density),
                        hvg::test::randomGrid(side, side, density, 5));
  for (const auto& [name, g] : maps) {
    for (const double r : {1.0, 3.0, 10.0}) {
      std::vector<double> ms;
      size_t free = 0;
      for (int rep = 0; rep < 5; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        free = hvg::inflateGrid(g, r).freeCount();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
      std::sort(ms.begin(), ms.end());
      std::cout << "[ timing   ] " << name << ", radius " << r << ": median " << ms[2] << " ms ("
                << free << " of " << g.freeCount() << " free cells left)\n";
    }
  }
}

// The check itself can fail: a path on the original grid grazing an obstacle is caught.
TEST(Clearance, CatchesPathsThatPassTooClose) {
  const hvg::Grid g = hvg::gridFromRows({"......", "..@...", "......", "......"});
  // Along the top edge of the block (y = 2): distance 0.
  EXPECT_FALSE(hvg::test::checkClearance(g, {{0.5, 2.0}, {5.5, 2.0}}, 0.5, false).ok);
  // One unit above it: distance exactly 1 is allowed for R = 1, not for R = 1 + 1e-12.
  EXPECT_TRUE(hvg::test::checkClearance(g, {{0.0, 3.0}, {6.0, 3.0}}, 1.0, false).ok);
  EXPECT_FALSE(hvg::test::checkClearance(g, {{0.0, 3.0}, {6.0, 3.0}}, 1.0 + 1e-12, false).ok);
  // A diagonal past the corner (3, 2): its squared distance to the line x + y = 6 is 1/2, the
  // foot (3.5, 2.5) inside the segment.
  EXPECT_TRUE(
      hvg::test::checkClearance(g, {{3.0, 3.0}, {5.0, 1.0}}, std::sqrt(0.5) - 1e-9, false).ok);
  EXPECT_FALSE(
      hvg::test::checkClearance(g, {{3.0, 3.0}, {5.0, 1.0}}, std::sqrt(0.5) + 1e-9, false).ok);
  // The outside counts when asked: y = 3 is 1 from the top edge y = 4.
  EXPECT_FALSE(hvg::test::checkClearance(g, {{0.0, 3.0}, {6.0, 3.0}}, 1.0, true).ok);
  EXPECT_TRUE(hvg::test::checkClearance(g, {{2.0, 3.0}, {4.0, 3.0}}, 1.0, true).ok);
}

}  // namespace
