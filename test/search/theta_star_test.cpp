#include "hvg/search/theta_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hvg/domain/path_validator.h"
#include "hvg/search/anya.h"
#include "hvg/util/error.h"
#include "support/search_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

using test::expectValidSearch;

TEST(ThetaStar, Names) {
  const Grid g(3, 3);
  EXPECT_STREQ(ThetaStar(g).name(), "theta");
  EXPECT_STREQ(LazyThetaStar(g).name(), "lazytheta");
}

TEST(ThetaStar, StraightLineInFreeSpace) {
  const Grid g(12, 12);
  ThetaStar theta(g);
  LazyThetaStar lazy(g);
  for (GridSearch* s : {static_cast<GridSearch*>(&theta), static_cast<GridSearch*>(&lazy)}) {
    const SearchResult r = s->search({1, 1}, {10, 4});
    expectValidSearch(g, r, {1, 1}, {10, 4});
    EXPECT_EQ(r.path.size(), 2u) << s->name();
    EXPECT_NEAR(r.length, std::hypot(9.0, 3.0), 1e-12);
  }
}

TEST(ThetaStar, StartEqualsGoalAndUnreachable) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@.."});
  ThetaStar theta(g);
  LazyThetaStar lazy(g);
  for (GridSearch* s : {static_cast<GridSearch*>(&theta), static_cast<GridSearch*>(&lazy)}) {
    const SearchResult same = s->search({1, 1}, {1, 1});
    ASSERT_TRUE(same.found);
    EXPECT_EQ(same.path.size(), 1u);
    EXPECT_EQ(same.length, 0.0);
    const SearchResult none = s->search({0, 0}, {5, 3});
    EXPECT_FALSE(none.found) << s->name();
    EXPECT_TRUE(none.path.empty());
  }
}

TEST(ThetaStar, BadEndpointsThrow) {
  const Grid g = gridFromRows({"@@@", "@@@", "..."});
  ThetaStar theta(g);
  EXPECT_THROW(theta.search({-1, 0}, {1, 3}), Error);
  EXPECT_THROW(theta.search({0, 3}, {1, 4}), Error);
  EXPECT_THROW(theta.search({1, 1}, {0, 3}), Error);  // touches no free cell
  LazyThetaStar lazy(g);
  EXPECT_THROW(lazy.search({0, 3}, {9, 9}), Error);
}

TEST(ThetaStar, RespectsPinches) {
  // Cells (1, 1) and (2, 2) touch at the pinch (2, 2); the straight diagonal is forbidden, and so
  // is a shortcut that bends there from one wedge into the other.
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  ASSERT_TRUE(g.isPinch(2, 2));
  ThetaStar theta(g);
  LazyThetaStar lazy(g);
  Anya anya(g);
  const double best = anya.search({1, 3}, {3, 1}).length;
  for (GridSearch* s : {static_cast<GridSearch*>(&theta), static_cast<GridSearch*>(&lazy)}) {
    const SearchResult r = s->search({1, 3}, {3, 1});
    expectValidSearch(g, r, {1, 3}, {3, 1});
    EXPECT_GE(r.length, best - 1e-9);
    // Starting and ending at the pinch itself is allowed.
    expectValidSearch(g, s->search({2, 2}, {0, 0}), {2, 2}, {0, 0});
    expectValidSearch(g, s->search({4, 4}, {2, 2}), {4, 4}, {2, 2});
  }
}

TEST(ThetaStar, ValidAndNeverShorterThanAnyaOnRandomGrids) {
  std::mt19937_64 rng(4242);
  int instances = 0;
  for (int map = 0; map < 150; ++map) {
    const int w = 8 + static_cast<int>(rng() % 41);
    const int h = 8 + static_cast<int>(rng() % 41);
    const double density = 0.05 + 0.40 * static_cast<double>(rng() % 1000) / 999.0;
    const Grid g = test::randomGrid(w, h, density, rng());
    ThetaStar theta(g);
    LazyThetaStar lazy(g);
    Anya anya(g);
    for (int q = 0; q < 10; ++q) {
      const Vertex s = test::randomVertexTouchingFree(g, rng);
      const Vertex t = test::randomVertexTouchingFree(g, rng);
      const SearchResult best = anya.search(s, t);
      for (GridSearch* srch : {static_cast<GridSearch*>(&theta), static_cast<GridSearch*>(&lazy)}) {
        const SearchResult r = srch->search(s, t);
        ASSERT_EQ(r.found, best.found) << srch->name() << "\n" << g.toString();
        if (!r.found) continue;
        ++instances;
        expectValidSearch(g, r, s, t);
        ASSERT_GE(r.length, best.length - 1e-9) << srch->name();
        // Deterministic and memory reuse does not leak between queries.
        const SearchResult again = srch->search(s, t);
        ASSERT_EQ(again.path.size(), r.path.size());
        EXPECT_EQ(again.length, r.length);
      }
    }
  }
  EXPECT_GT(instances, 1500);
}

}  // namespace
}  // namespace hvg
