// hvgplus against the exact oracles: valid, never longer than HVG, never below the global
// optimum, optimal with the whole map; the corridor's "more blocked cells" rule; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "exact.h"
#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/length.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/anya.h"
#include "hvg/util/error.h"
#include "path_gen.h"
#include "support/test_support.h"

namespace hvg::exact {
namespace {

HvgPlusOptions corridorOf(int radius, int tile) {
  HvgPlusOptions o;
  o.corridor = radius;
  o.tile = tile;
  return o;
}

// A wall with a short way round (above) and a long one (below): the input goes below.
TEST(HvgPlusExact, LeavesTheInputsClassForTheShorterOne) {
  const Grid g =
      gridFromRows({"..........", "....@.....", "....@.....", "....@.....", "....@.....",
                    "....@.....", "....@.....", "....@.....", "..........", ".........."});
  // From (2, 3) to (8, 3): round the wall x = 4, y = 1..7 above is 7.43, below 12.2.
  const Path below{{2, 3}, {2, 8}, {8, 8}, {8, 3}};
  const Path above{{2, 3}, {2, 1}, {8, 1}, {8, 3}};
  ASSERT_TRUE(validatePath(g, below).valid());
  const HvgResult plain = tautenPath(g, below);
  const HvgResult plus = hvgPlus(g, below);
  const ExactPath opt = globalShortestPath(g, {2, 3}, {8, 3});
  ASSERT_TRUE(opt.found);
  std::string why;
  EXPECT_TRUE(pathValid(g, plus.path, &why)) << why;
  EXPECT_GT(plain.length, opt.length + 0.1);  // HVG keeps the long class
  EXPECT_NEAR(plus.length, opt.length, 1e-9);
  EXPECT_NEAR(plus.length, tautenPath(g, above).length, 1e-9);
  EXPECT_TRUE(isNotLonger(plus.path, plain.path));
  EXPECT_EQ(plus.path.front(), below.front());
  EXPECT_EQ(plus.path.back(), below.back());
}

// Random maps and paths: valid (both checkers), the input's ends, never longer than HVG
// (exactly), never below the global optimum; with the whole map the optimum itself.
TEST(HvgPlusExact, RandomMapsAgainstTheOracles) {
  std::mt19937_64 rng(17);
  HvgOptions one;
  one.threads = 1;
  HvgPlus whole(one, corridorOf(0, 1));
  HvgPlus automatic(one);
  HvgPlus narrow(one, corridorOf(1, 1));
  HvgPlus tiled(one, corridorOf(2, 4));
  HvgEngine engine(one);
  int checked = 0, improved = 0, narrowImproved = 0;
  for (int k = 0; k < 300; ++k) {
    const int w = 6 + static_cast<int>(rng() % 30), h = 6 + static_cast<int>(rng() % 30);
    const double density = 0.1 + 0.35 * static_cast<double>(rng() % 100) / 100.0;
    const Grid g = hvg::test::randomGrid(w, h, density, 5000 + k);
    const Vertex s = hvg::test::randomFreeVertex(g, rng);
    const Vertex t = hvg::test::randomFreeVertex(g, rng);
    const auto p = hvg::test::randomDetour(g, s, t, static_cast<int>(rng() % 3), rng);
    if (!p) continue;
    const ExactPath opt = globalShortestPath(g, toPoint(s), toPoint(t));
    ASSERT_TRUE(opt.found);
    const HvgResult plain = engine.run(g, *p);
    const std::string what = g.toString() + "P = " + hvg::test::pathText(*p);
    for (HvgPlus* post : {&whole, &automatic, &narrow, &tiled}) {
      const HvgResult r = post->run(g, *p);
      std::string why;
      ASSERT_TRUE(pathValid(g, r.path, &why)) << why << what;
      ASSERT_TRUE(validatePath(g, r.path).valid()) << what;
      ASSERT_EQ(r.path.front(), p->front()) << what;
      ASSERT_EQ(r.path.back(), p->back()) << what;
      ASSERT_TRUE(isNotLonger(r.path, plain.path)) << what;
      ASSERT_GE(r.length, opt.length - 1e-9) << what;
      ASSERT_NEAR(r.length, pathLength(r.path), 1e-9) << what;
      if (post == &whole) {
        ASSERT_NEAR(r.length, opt.length, 1e-9) << what;
        improved += r.length < plain.length - 1e-9;
      }
      if (post == &narrow) narrowImproved += r.length < plain.length - 1e-9;
    }
    ++checked;
  }
  std::cout << "[hvgplus] " << checked << " paths, whole map shorter than HVG on " << improved
            << ", one-cell corridor on " << narrowImproved << std::endl;
  EXPECT_GT(checked, 180);
  EXPECT_GT(improved, 10);       // random detours are often in a worse class
  EXPECT_GT(narrowImproved, 0);  // a one-cell corridor still finds neighbouring classes
}

// Inputs whose ends are not lattice points: the search runs between the first and last lattice
// points of HVG's path; the result keeps the exact ends and is still bounded both ways.
TEST(HvgPlusExact, NonLatticeEnds) {
  std::mt19937_64 rng(3);
  int checked = 0, optimal = 0, improved = 0;
  for (int k = 0; k < 80; ++k) {
    const Grid g = hvg::test::randomGrid(20, 20, 0.25, 700 + k);
    const Vertex s = hvg::test::randomFreeVertex(g, rng);
    const Vertex t = hvg::test::randomFreeVertex(g, rng);
    const auto p = hvg::test::nonLatticeDetour(g, s, t, 2, rng);
    if (!p || !pathValid(g, *p)) continue;
    const ExactPath opt = globalShortestPath(g, p->front(), p->back());
    const HvgResult plain = tautenPath(g, *p);
    const HvgResult r = hvgPlus(g, *p);
    std::string why;
    ASSERT_TRUE(pathValid(g, r.path, &why)) << why << g.toString();
    ASSERT_EQ(r.path.front(), p->front());
    ASSERT_EQ(r.path.back(), p->back());
    ASSERT_TRUE(isNotLonger(r.path, plain.path));
    ASSERT_GE(r.length, opt.length - 1e-9);
    optimal += r.length <= opt.length + 1e-9;
    improved += r.length < plain.length - 1e-9;
    ++checked;
  }
  std::cout << "[hvgplus] non-lattice ends: " << checked << " paths, optimal " << optimal
            << ", shorter than HVG " << improved << std::endl;
  EXPECT_GT(checked, 40);
  EXPECT_GT(improved, 0);
  EXPECT_GE(optimal * 10, checked * 9);  // the joins rarely cost the optimal class
}

// The corridor's premise (docs/algorithm.md, "hvgplus"): a path valid on a grid with more
// blocked cells is valid on the original. ANYA on random supersets of the blocked cells; also
// a pinch whose third cell is blocked in the superset, where the path bends.
TEST(HvgPlusExact, ValidWithMoreBlockedCellsMeansValid) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int k = 0; k < 150; ++k) {
    const Grid g = hvg::test::randomGrid(16, 16, 0.2, 900 + k);
    Grid more = g;
    for (int n = 0; n < 40; ++n)
      more.setBlocked(static_cast<int>(rng() % 16), static_cast<int>(rng() % 16), true);
    const Vertex s = hvg::test::randomFreeVertex(more, rng);
    const Vertex t = hvg::test::randomFreeVertex(more, rng);
    Anya anya(more);
    const SearchResult r = anya.search(s, t);
    if (!r.found) continue;
    const Path path = toPath(r.path);
    ASSERT_TRUE(validatePath(more, path).valid());
    std::string why;
    ASSERT_TRUE(pathValid(g, path, &why)) << why << g.toString() << more.toString();
    ASSERT_TRUE(validatePath(g, path).valid()) << g.toString();
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // (2, 2) is an SW+NE pinch of g; in `more` its SE cell is blocked too. A path from N to W of
  // it (both in the NW wedge) is valid in both; N to E is invalid in both.
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  Grid more = g;
  more.setBlocked(2, 1, true);
  ASSERT_TRUE(g.isPinch(2, 2));
  const Path bend{{2, 4}, {2, 2}, {0, 2}};
  EXPECT_TRUE(validatePath(more, bend).valid());
  EXPECT_TRUE(validatePath(g, bend).valid());
  EXPECT_TRUE(pathValid(g, bend));
  const Path across{{2, 4}, {2, 2}, {4, 2}};
  EXPECT_FALSE(validatePath(more, across).valid());
  EXPECT_FALSE(validatePath(g, across).valid());
}

TEST(HvgPlusExact, BadInput) {
  const Grid g = gridFromRows({"....", ".@..", "....", "...."});
  // An input through a blocked cell: HVG's error, naming the segment.
  try {
    hvgPlus(g, Path{{0, 0}, {2, 2}});
    ADD_FAILURE() << "no error for a path through a blocked cell";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("segment"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HvgPlus(HvgOptions{}, corridorOf(-2, 1)), Error);
  EXPECT_THROW(HvgPlus(HvgOptions{}, corridorOf(4, 0)), Error);
  EXPECT_TRUE(hvgPlus(g, Path{}).path.empty());
  EXPECT_EQ(hvgPlus(g, Path{{3, 3}}).path, (Path{{3, 3}}));
}

}  // namespace
}  // namespace hvg::exact
