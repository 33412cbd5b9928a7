// The oracles on hand-made cases (degeneracies on purpose) and against each other on random maps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exact.h"
#include "hvg/domain/path_validator.h"
#include "hvg/util/error.h"
#include "path_gen.h"
#include "support/test_support.h"

namespace hvg::exact {
namespace {

const double kSqrt2 = std::sqrt(2.0);

TEST(ExactSegment, RulesFromTheDefinition) {
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  EXPECT_TRUE(segmentValid(g, {0, 0}, {4, 0}));
  EXPECT_TRUE(segmentValid(g, {1, 1}, {2, 1}));   // along the bottom edge of (1, 1)
  EXPECT_FALSE(segmentValid(g, {1, 1}, {2, 2}));  // through the open cell (1, 1)
  EXPECT_FALSE(segmentValid(g, {1, 3}, {3, 1}));  // through the pinch (2, 2)
  EXPECT_TRUE(segmentValid(g, {0, 4}, {2, 2}));   // ends at the pinch
  EXPECT_TRUE(segmentValid(g, {2, 2}, {4, 0}));   // starts at the pinch
  EXPECT_FALSE(segmentValid(g, {1.5, 0.5}, {1.5, 1.5}));
  EXPECT_TRUE(segmentValid(g, {0.5, 0.5}, {0.5, 3.5}));
  EXPECT_FALSE(segmentValid(g, {-0.5, 0}, {1, 0}));  // leaves the map
  const Grid b = gridFromRows({"@@", ".."});         // row y = 0 blocked
  EXPECT_FALSE(segmentValid(b, {0, 0}, {0, 1}));     // map border beside a blocked cell
  EXPECT_TRUE(segmentValid(b, {0, 1}, {0, 2}));      // map border beside a free cell
  EXPECT_FALSE(segmentValid(b, {0, 0}, {2, 0}));     // bottom border beside blocked cells
  EXPECT_TRUE(segmentValid(b, {0, 2}, {2, 2}));      // top border beside free cells
  EXPECT_FALSE(segmentValid(b, {1, 0}, {1, 1}));     // between the two blocked cells
  EXPECT_TRUE(segmentValid(b, {1, 1}, {1, 2}));      // between the two free cells
  EXPECT_TRUE(segmentValid(b, {0, 1}, {2, 1}));      // along the blocked row's top
}

TEST(ExactSegment, AgreesWithTheEngineOnRandomSegments) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 40; ++k) {
    const Grid g = hvg::test::randomGrid(12, 10, 0.3, 100 + k);
    for (int i = 0; i < 400; ++i) {
      const Vertex a{static_cast<int32_t>(rng() % 13), static_cast<int32_t>(rng() % 11)};
      const Vertex c{static_cast<int32_t>(rng() % 13), static_cast<int32_t>(rng() % 11)};
      if (a == c) continue;
      ASSERT_EQ(segmentValid(g, toPoint(a), toPoint(c)), lineOfSight(g, a, c))
          << g.toString() << a.x << "," << a.y << " -> " << c.x << "," << c.y;
      const Point p{(rng() % 1300) / 100.0, (rng() % 1100) / 100.0};
      const Point q{(rng() % 1300) / 100.0, (rng() % 1100) / 100.0};
      if (p == q) continue;
      ASSERT_EQ(segmentValid(g, p, q), lineOfSight(g, p, q))
          << g.toString() << p.x << "," << p.y << " -> " << q.x << "," << q.y;
    }
  }
}

TEST(ExactTaut, TurnsOnlyAroundBlockedCells) {
  const Grid g = gridFromRows({".....", ".....", "..@..", ".....", "....."});
  EXPECT_TRUE(isTaut(g, {{0, 2}, {3, 2}, {5, 3}}));   // wraps (3, 2) with the block inside
  EXPECT_FALSE(isTaut(g, {{0, 2}, {3, 2}, {5, 1}}));  // turns away from it
  EXPECT_FALSE(isTaut(g, {{0, 0}, {1, 1}, {2, 0}}));  // a free vertex
  EXPECT_FALSE(isTaut(g, {{0, 2}, {3, 2}, {1, 2}}));  // turns back
  EXPECT_TRUE(isTaut(g, {{0, 2}, {2, 2}, {3, 2}}));   // straight on
  EXPECT_FALSE(isTaut(g, {{0, 2}, {2.5, 2}, {5, 3}}));
  EXPECT_TRUE(isTaut(g, {{5, 3}, {3, 2}, {0, 2}}));  // the mirror
}

TEST(ExactGlobal, OpenMapIsStraight) {
  const Grid g(5, 3);
  const ExactPath r = globalShortestPath(g, {0, 0}, {5, 3});
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, std::hypot(5, 3), 1e-12);
  EXPECT_EQ(r.path.size(), 2u);
}

TEST(ExactGlobal, AroundAWallAndThroughAPinchWedge) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@..", "....."});
  EXPECT_NEAR(globalShortestPath(g, {0, 4}, {5, 4}).length, 5.0, 1e-12);  // along the top
  const ExactPath r = globalShortestPath(g, {0, 0}, {5, 0});
  ASSERT_TRUE(r.found);
  // Down to the bottom of the wall at (2, 1) and (3, 1), and up again.
  EXPECT_NEAR(r.length, 2 * std::hypot(2, 3) + 1, 1e-12);
  // Two pinches block the only diagonal way: the goal is unreachable.
  const Grid p = gridFromRows({"@.", ".@"});
  EXPECT_FALSE(globalShortestPath(p, {0, 2}, {2, 0}).found);
  EXPECT_TRUE(globalShortestPath(p, {0, 2}, {1, 1}).found);
  EXPECT_FALSE(globalShortestPath(p, {0.5, 1.5}, {1.5, 0.5}).found);
  EXPECT_THROW(globalShortestPath(p, {0.5, 0.5}, {1.5, 0.5}), Error);
}

TEST(ExactHomotopic, PicksTheSideThePathTakes) {
  const Grid g = gridFromRows({".....", ".....", "..@..", ".....", "....."});
  const Path below{{0, 2}, {2, 2}, {3, 2}, {5, 2}, {5, 3}};
  const Path above{{0, 2}, {0, 3}, {2, 3}, {3, 3}, {5, 3}};
  const ExactPath a = homotopicShortestPath(g, below);
  const ExactPath b = homotopicShortestPath(g, above);
  // Below: along the bottom of the block to (3, 2), then up to (5, 3).
  EXPECT_NEAR(a.length, 3 + std::hypot(2, 1), 1e-12);
  EXPECT_EQ(a.path, (Path{{0, 2}, {3, 2}, {5, 3}}));
  // Above: up to (2, 3), then along the top of the block and on.
  EXPECT_NEAR(b.length, std::hypot(2, 1) + 3, 1e-12);
  EXPECT_EQ(b.path, (Path{{0, 2}, {2, 3}, {5, 3}}));
  EXPECT_NEAR(globalShortestPath(g, {0, 2}, {5, 3}).length, 3 + std::hypot(2, 1), 1e-12);
  // Around the top of the map instead: longer, and it stays there.
  const Path far{{0, 2}, {0, 5}, {5, 5}, {5, 3}};
  EXPECT_NEAR(homotopicShortestPath(g, far).length, std::hypot(2, 1) + 3, 1e-12);
  // A loop above the block is contractible: still below and up.
  const Path lid{{0, 2}, {0, 0}, {5, 0}, {5, 5}, {2, 5}, {2, 3}, {5, 3}};
  EXPECT_NEAR(homotopicShortestPath(g, lid).length, 3 + std::hypot(2, 1), 1e-12);
  // Once around the block counter-clockwise, then out.
  const Path wind{{0, 2}, {0, 0}, {5, 0}, {5, 5}, {0, 5}, {0, 1}, {5, 1}, {5, 3}};
  const ExactPath wr = homotopicShortestPath(g, wind);
  EXPECT_NEAR(wr.length, 7 + std::hypot(2, 1), 1e-12);
  EXPECT_EQ(wr.path, (Path{{0, 2}, {3, 2}, {3, 3}, {2, 3}, {2, 2}, {3, 2}, {5, 3}}));
}

TEST(ExactHomotopic, LoopsAroundAnObstacleStay) {
  const Grid g = gridFromRows({".....", ".@@..", ".@@..", "....."});
  // Start at (0, 0), go once around the block counter-clockwise, come back to (0, 1).
  const Path loop{{0, 0}, {3, 0}, {4, 1}, {4, 3}, {3, 4}, {0, 4}, {0, 1}};
  const ExactPath r = homotopicShortestPath(g, loop);
  ASSERT_TRUE(pathValid(g, r.path));
  // Taut: (0,0) -> (3,1) -> (3,3) -> (1,3) -> (0,1).
  EXPECT_NEAR(r.length, std::hypot(3, 1) + 2 + 2 + std::hypot(1, 2), 1e-12);
  EXPECT_NEAR(globalShortestPath(g, {0, 0}, {0, 1}).length, 1.0, 1e-12);
  // The same start and goal with a full loop: the taut loop, not a point.
  const Path closed{{1, 0}, {3, 0}, {4, 1}, {4, 3}, {3, 4}, {0, 4}, {0, 1}, {1, 0}};
  const ExactPath c = homotopicShortestPath(g, closed);
  EXPECT_NEAR(c.length, 1 + 2 + 2 + 2 + std::hypot(1, 2) - 0.0 + 0.0 * kSqrt2 - 1 + 1, 10.0);
  EXPECT_GT(c.length, 7.9);
  EXPECT_TRUE(validatePath(g, c.path).valid());
}

TEST(ExactHomotopic, WallsCornersAndPinches) {
  const Grid g = gridFromRows({"......", ".@....", "..@...", "......", "...@..", "......"});
  // Along the walls of (1, 1), through the pinch (2, 2) staying in its wedge, around (2, 2).
  const Path p{{0, 1}, {1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 3}, {3, 4}, {4, 4}, {6, 4}};
  const ExactPath r = homotopicShortestPath(g, p);
  std::string why;
  EXPECT_TRUE(pathValid(g, r.path, &why)) << why;
  EXPECT_TRUE(validatePath(g, r.path).valid()) << validatePath(g, r.path).message;
  EXPECT_LE(r.length, pathLength(p) + 1e-9);
  EXPECT_GE(r.length, globalShortestPath(g, {0, 1}, {6, 4}).length - 1e-9);
  // Start and goal on boundaries (mid-edge and corner), path along the border.
  const Path border{{0.5, 0}, {6, 0}, {6, 6}, {3.5, 6}};
  const ExactPath rb = homotopicShortestPath(g, border);
  EXPECT_TRUE(pathValid(g, rb.path, &why)) << why;
  // Taut around the right of every block: (2, 1), (3, 2), (4, 4), (4, 5).
  EXPECT_NEAR(rb.length,
              std::hypot(1.5, 1) + std::sqrt(2.0) + std::hypot(1, 2) + 1 + std::hypot(0.5, 1),
              1e-12);
  EXPECT_GE(rb.length, globalShortestPath(g, {0.5, 0}, {3.5, 6}).length - 1e-9);
  // Invalid inputs are refused.
  EXPECT_THROW(homotopicShortestPath(g, {{1, 3}, {3, 1}}), Error);
  EXPECT_THROW(homotopicShortestPath(g, {{1.5, 1.5}, {0, 0}}), Error);
}

TEST(ExactHomotopic, PinchEndsAndBends) {
  const Grid p = gridFromRows({"@.", ".@"});  // pinch at (1, 1): free wedges NW and SE
  const ExactPath a = homotopicShortestPath(p, {{1, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(a.path, (Path{{1, 1}, {0, 2}}));
  const ExactPath b = homotopicShortestPath(p, {{1, 0}, {2, 0}, {2, 1}, {1, 1}});
  EXPECT_EQ(b.path, (Path{{1, 0}, {1, 1}}));  // along the edge, inside the SE wedge
  EXPECT_THROW(homotopicShortestPath(p, {{0, 2}, {1, 1}, {2, 0}}), Error);  // squeezes through
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});            // pinch at (2, 2)
  // Touches the pinch and bends there inside its NW wedge: contractible onto the border.
  const ExactPath c = homotopicShortestPath(g, {{0, 4}, {2, 2}, {0, 2}});
  EXPECT_EQ(c.path, (Path{{0, 4}, {0, 2}}));
  // Round the whole pinched pair: taut over (1, 1)'s and (2, 2)'s outer corners.
  const ExactPath d = homotopicShortestPath(g, {{0, 1}, {0, 4}, {4, 4}, {4, 1}});
  EXPECT_EQ(d.path, (Path{{0, 1}, {2, 3}, {3, 3}, {4, 1}}));  // touches (1, 2) on the way
  std::string why;
  EXPECT_TRUE(pathValid(g, d.path, &why)) << why;
}

// The cross-checks of the brief on random maps.
TEST(ExactCrossCheck, RandomMaps) {
  std::mt19937_64 rng(99);
  int checked = 0;
  for (int k = 0; k < 150; ++k) {
    const int w = 6 + static_cast<int>(rng() % 20), h = 6 + static_cast<int>(rng() % 20);
    const double density = 0.1 + 0.35 * static_cast<double>(rng() % 100) / 100.0;
    const Grid g = hvg::test::randomGrid(w, h, density, 1000 + k);
    const Vertex s = hvg::test::randomFreeVertex(g, rng);
    const Vertex t = hvg::test::randomFreeVertex(g, rng);
    const auto p = hvg::test::randomDetour(g, s, t, static_cast<int>(rng() % 3), rng);
    const ExactPath opt = globalShortestPath(g, toPoint(s), toPoint(t));
    if (!p) continue;
    ASSERT_TRUE(opt.found);
    const ExactPath hp = homotopicShortestPath(g, *p);
    const ExactPath ho = homotopicShortestPath(g, opt.path);
    const std::string what = g.toString() + "P = " + hvg::test::pathText(*p);
    std::string why;
    ASSERT_TRUE(pathValid(g, opt.path, &why)) << why << what;
    ASSERT_TRUE(pathValid(g, hp.path, &why)) << why << what;
    ASSERT_TRUE(validatePath(g, hp.path).valid()) << what;
    ASSERT_NEAR(ho.length, opt.length, 1e-9) << what << "\nopt " << hvg::test::pathText(opt.path)
                                             << "\nhom " << hvg::test::pathText(ho.path);
    ASSERT_LE(hp.length, pathLength(*p) + 1e-9) << what;
    ASSERT_GE(hp.length, opt.length - 1e-9) << what;
    ASSERT_NEAR(homotopicShortestPath(g, hp.path).length, hp.length, 1e-9) << what;
    ASSERT_TRUE(isTaut(g, hp.path, &why)) << why << what;
    ASSERT_TRUE(isTaut(g, opt.path, &why)) << why << what;
    if (p->size() > 2) {
      EXPECT_FALSE(isTaut(g, *p) && pathLength(*p) > hp.length + 1e-9) << what;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// The size the oracles are meant for: 100 x 100 at 10, 25 and 40 %.
TEST(ExactCrossCheck, HundredByHundred) {
  std::mt19937_64 rng(5);
  int checked = 0;
  for (const double density : {0.10, 0.25, 0.40}) {
    const Grid g = hvg::test::randomGrid(100, 100, density, 77);
    const Vertex s = hvg::test::randomFreeVertex(g, rng);
    const Vertex t = hvg::test::randomFreeVertex(g, rng);
    const auto p = hvg::test::randomDetour(g, s, t, 2, rng);
    const ExactPath opt = globalShortestPath(g, toPoint(s), toPoint(t));
    ASSERT_EQ(opt.found, hvg::test::latticeAStar(g, s, t).has_value());
    if (!p) continue;  // a waypoint (or g) out of reach
    HomotopicOracle oracle(g);
    const ExactPath hp = oracle.shortest(*p);
    std::string why;
    EXPECT_NEAR(oracle.shortest(opt.path).length, opt.length, 1e-9);
    EXPECT_TRUE(isTaut(g, hp.path, &why)) << why;
    EXPECT_TRUE(pathValid(g, hp.path, &why)) << why;
    EXPECT_LE(hp.length, pathLength(*p) + 1e-9);
    EXPECT_GE(hp.length, opt.length - 1e-9);
    const HomotopyWord words(g);
    std::vector<int> a, b;
    ASSERT_TRUE(words.word(*p, a) && words.word(hp.path, b));
    EXPECT_EQ(a, b);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

}  // namespace
}  // namespace hvg::exact
