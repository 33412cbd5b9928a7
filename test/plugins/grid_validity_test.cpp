// GridMap, GridValidityChecker and GridMotionValidator: hand cases, including the corner cuts
// that OMPL's default (sampling) motion validator misses.
#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "hvg/domain/line_of_sight.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridMotionValidator.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/GridValidityChecker.h"
#include "support/test_support.h"

namespace ob = ompl::base;

namespace {

enum class Space { kRealVector, kSE2 };

// A SpaceInformation on the map, set up with the grid's checkers.
struct Fixture {
  ob::GridMapPtr map;
  ob::SpaceInformationPtr si;
  std::shared_ptr<ob::GridMotionValidator> validator;
  std::shared_ptr<ob::GridValidityChecker> checker;

  Fixture(const hvg::Grid& grid, Space space, double x0 = 0.0, double y0 = 0.0, double res = 1.0)
      : map(std::make_shared<ob::GridMap>(grid, x0, y0, res)) {
    si = std::make_shared<ob::SpaceInformation>(
        space == Space::kSE2 ? map->makeSE2StateSpace() : map->makeRealVectorStateSpace());
    ob::setGridValidity(si, map);
    si->setup();
    validator = std::dynamic_pointer_cast<ob::GridMotionValidator>(si->getMotionValidator());
    checker = std::dynamic_pointer_cast<ob::GridValidityChecker>(si->getStateValidityChecker());
  }

  // A state at the cell point (cx, cy), yaw 0.3 for SE2.
  ob::State* state(double cx, double cy) const {
    ob::State* s = si->allocState();
    if (si->getStateSpace()->getType() == ob::STATE_SPACE_SE2)
      s->as<ob::SE2StateSpace::StateType>()->setYaw(0.3);
    map->setCellPoint(si->getStateSpace().get(), s, {cx, cy});
    return s;
  }

  bool motion(hvg::Point a, hvg::Point b) const {
    ob::State* s1 = state(a.x, a.y);
    ob::State* s2 = state(b.x, b.y);
    const bool ok = validator->checkMotion(s1, s2);
    si->freeState(s1);
    si->freeState(s2);
    return ok;
  }

  // OMPL's default validator on the same space and checker.
  bool sampledMotion(hvg::Point a, hvg::Point b) const {
    ob::DiscreteMotionValidator sampled(si);
    ob::State* s1 = state(a.x, a.y);
    ob::State* s2 = state(b.x, b.y);
    const bool ok = sampled.checkMotion(s1, s2);
    si->freeState(s1);
    si->freeState(s2);
    return ok;
  }

  // checkMotion with lastValid: returns the fraction; checks the state it gives is consistent.
  double lastValidFraction(hvg::Point a, hvg::Point b) const {
    ob::State* s1 = state(a.x, a.y);
    ob::State* s2 = state(b.x, b.y);
    ob::State* last = si->allocState();
    std::pair<ob::State*, double> lastValid{last, -1.0};
    EXPECT_FALSE(validator->checkMotion(s1, s2, lastValid));
    // The returned state is valid and reachable from s1 by a valid motion (unless s1 is invalid:
    // then it is s1).
    if (checker->isValid(s1)) {
      EXPECT_TRUE(checker->isValid(last));
      EXPECT_TRUE(validator->checkMotion(s1, last));
    } else {
      EXPECT_TRUE(si->equalStates(s1, last));
    }
    // It is the interpolated state at the fraction.
    ob::State* expected = si->allocState();
    si->getStateSpace()->interpolate(s1, s2, lastValid.second, expected);
    EXPECT_LT(si->distance(expected, last), 1e-12);
    const double f = lastValid.second;
    si->freeState(expected);
    si->freeState(last);
    si->freeState(s1);
    si->freeState(s2);
    return f;
  }
};

class GridValidity : public ::testing::TestWithParam<Space> {};

INSTANTIATE_TEST_SUITE_P(Spaces, GridValidity, ::testing::Values(Space::kRealVector, Space::kSE2),
                         [](const ::testing::TestParamInfo<Space>& param) {
                           return param.param == Space::kSE2 ? std::string("SE2")
                                                             : std::string("RealVector2");
                         });

TEST_P(GridValidity, StatesInTheClosureOfAFreeCellAreValid) {
  // y = 0 first: (0,0) and (1,1) blocked; (1,1) is a pinch vertex.
  const Fixture f(hvg::gridFromRows({"@..", ".@.", "..."}), GetParam());
  auto valid = [&](double x, double y) {
    ob::State* s = f.state(x, y);
    const bool ok = f.checker->isValid(s);
    f.si->freeState(s);
    return ok;
  };
  EXPECT_FALSE(valid(0.5, 0.5));  // inside a blocked cell
  EXPECT_TRUE(valid(1.0, 0.5));   // on the edge between a blocked and a free cell
  EXPECT_TRUE(valid(1.0, 1.0));   // on the pinch vertex
  EXPECT_FALSE(valid(1.5, 1.5));  // inside the other blocked cell
  EXPECT_TRUE(valid(3.0, 3.0));   // the map's far corner
  EXPECT_FALSE(valid(3.5, 1.0));  // outside the map
  EXPECT_FALSE(valid(-0.0001, 2.0));
  EXPECT_FALSE(valid(0.0, 0.5));  // map border beside a blocked cell
  EXPECT_TRUE(valid(0.0, 1.5));   // map border beside a free cell
}

TEST_P(GridValidity, MotionThroughAPinchIsInvalidAlthoughEverySampleIsValid) {
  const Fixture f(hvg::gridFromRows({"@.", ".@"}), GetParam());
  const hvg::Point a{0.5, 1.5};
  const hvg::Point b{1.5, 0.5};
  EXPECT_FALSE(f.motion(a, b));
  EXPECT_TRUE(f.sampledMotion(a, b)) << "OMPL's sampling validator squeezes through the pinch";
  // Ending at the pinch is fine; leaving it into the same wedge too.
  EXPECT_TRUE(f.motion(a, {1.0, 1.0}));
  EXPECT_TRUE(f.motion({1.0, 1.0}, {0.2, 1.9}));
}

TEST_P(GridValidity, ClippingABlockedCornerIsInvalidAlthoughEverySampleIsValid) {
  // Cell (1, 1) blocked in a 3 x 3 map; the segment cuts 1e-4 into its top-left corner.
  const Fixture f(hvg::gridFromRows({"...", ".@.", "..."}), GetParam());
  const hvg::Point a{0.5, 1.4999};
  const hvg::Point b{1.5, 2.4999};
  EXPECT_FALSE(f.motion(a, b));
  EXPECT_TRUE(f.sampledMotion(a, b)) << "OMPL's sampling validator cuts the corner";
  // Grazing the corner exactly (a convex corner) is valid.
  EXPECT_TRUE(f.motion({0.5, 1.5}, {1.5, 2.5}));
}

TEST_P(GridValidity, MotionsBetweenBlockedCellsAreInvalid) {
  // Row 1 has cells (0,1) and (1,1) blocked: the edge x = 1, y in [1, 2] lies between them.
  const Fixture f(hvg::gridFromRows({"@..", "@@.", "..."}), GetParam());
  EXPECT_FALSE(f.motion({1.0, 1.0}, {1.0, 2.0}));
  // Along the map border beside blocked cell (0,0), then beside free cells.
  EXPECT_FALSE(f.motion({0.0, 0.0}, {0.0, 3.0}));
  EXPECT_TRUE(f.motion({1.0, 0.0}, {3.0, 0.0}));
  EXPECT_TRUE(f.motion({0.0, 2.0}, {0.0, 3.0}));
  // Along an edge between a blocked and a free cell.
  EXPECT_TRUE(f.motion({1.0, 0.0}, {1.0, 1.0}));
  // Ends outside the map or in a blocked cell.
  EXPECT_FALSE(f.motion({2.5, 2.5}, {3.5, 2.5}));
  EXPECT_FALSE(f.motion({2.5, 2.5}, {0.5, 1.5}));
  EXPECT_FALSE(f.motion({0.5, 0.5}, {0.5, 0.5}));
  EXPECT_TRUE(f.motion({2.5, 2.5}, {2.5, 2.5}));
}

TEST_P(GridValidity, LastValidIsFoundByBisectionToTheTolerance) {
  const Fixture f(hvg::gridFromRows({"..@."}), GetParam());
  // The blocked cell starts at x = 2: t* = (2 - 0.5) / 3.
  EXPECT_NEAR(f.lastValidFraction({0.5, 0.5}, {3.5, 0.5}), 0.5, 1e-9);
  // Backwards, from the right of the blocked cell.
  EXPECT_NEAR(f.lastValidFraction({3.9, 0.2}, {0.1, 0.2}), 0.9 / 3.8, 1e-9);
  // Leaving the map: the border is at y = 1.
  EXPECT_NEAR(f.lastValidFraction({0.5, 0.25}, {0.5, 1.25}), 0.75, 1e-9);
  // A start inside a blocked cell: fraction 0.
  EXPECT_EQ(f.lastValidFraction({2.5, 0.5}, {0.5, 0.5}), 0.0);

  const Fixture p(hvg::gridFromRows({"@.", ".@"}), GetParam());
  EXPECT_NEAR(p.lastValidFraction({0.5, 1.5}, {1.5, 0.5}), 0.5, 1e-9);
  // A coarser tolerance stops earlier but still returns a verified state.
  p.validator->setTolerance(0.01);
  const double coarse = p.lastValidFraction({0.5, 1.5}, {1.5, 0.5});
  EXPECT_LE(coarse, 0.5);
  EXPECT_GT(coarse, 0.5 - 0.01);
  EXPECT_THROW(p.validator->setTolerance(0.0), ompl::Exception);
}

TEST_P(GridValidity, ClearanceIsTheDistanceToTheNearestBlockedCell) {
  const hvg::Grid grid = hvg::gridFromRows({".....", ".....", "..@..", ".....", "....."});
  const Fixture f(grid, GetParam(), 10.0, -3.0, 0.5);
  auto clearance = [&](double x, double y) {
    ob::State* s = f.state(x, y);
    const double c = f.checker->clearance(s);
    f.si->freeState(s);
    return c;
  };
  EXPECT_NEAR(clearance(1.5, 1.5), 0.5 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(clearance(0.25, 4.0), 0.5 * 0.25, 1e-12);  // the map border
  EXPECT_NEAR(clearance(2.5, 0.9), 0.5 * 0.9, 1e-12);    // border below, cell (2,2) 1.1 above
  EXPECT_EQ(clearance(2.0, 2.5), 0.0);                   // on the blocked cell's edge
  EXPECT_EQ(clearance(2.5, 2.5), 0.0);                   // inside it: invalid

  // Against brute force over every blocked cell (and the border) on random maps.
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const hvg::Grid random = hvg::test::randomGrid(40, 30, 0.05 * static_cast<double>(seed), seed);
    const Fixture r(random, GetParam());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, 40.0);
    std::uniform_real_distribution<double> uy(0.0, 30.0);
    for (int k = 0; k < 200; ++k) {
      const hvg::Point p{ux(rng), uy(rng)};
      if (!random.inFreeClosure(p)) continue;
      double brute = std::min({p.x, 40.0 - p.x, p.y, 30.0 - p.y});
      for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x)
          if (random.blocked(x, y)) {
            const double dx = std::max({x - p.x, 0.0, p.x - (x + 1)});
            const double dy = std::max({y - p.y, 0.0, p.y - (y + 1)});
            brute = std::min(brute, std::hypot(dx, dy));
          }
      ob::State* s = r.state(p.x, p.y);
      EXPECT_NEAR(r.checker->clearance(s), brute, 1e-12) << p.x << "," << p.y;
      r.si->freeState(s);
    }
  }
}

TEST_P(GridValidity, MotionsAgreeWithTheEngineOnRandomSegments) {
  const hvg::Grid grid = hvg::test::randomGrid(30, 20, 0.25, 7);
  const Fixture f(grid, GetParam(), -4.0, 2.5, 0.25);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 30.0);
  std::uniform_real_distribution<double> uy(0.0, 20.0);
  std::uniform_int_distribution<int> ix(0, 30);
  std::uniform_int_distribution<int> iy(0, 20);
  int valid = 0;
  for (int k = 0; k < 2000; ++k) {
    // Half the segments between lattice vertices, where corners and pinches are met exactly.
    const bool lattice = k % 2 == 0;
    const hvg::Point a =
        lattice ? hvg::Point{double(ix(rng)), double(iy(rng))} : hvg::Point{ux(rng), uy(rng)};
    const hvg::Point b =
        lattice ? hvg::Point{double(ix(rng)), double(iy(rng))} : hvg::Point{ux(rng), uy(rng)};
    const bool expected =
        grid.inFreeClosure(a) && grid.inFreeClosure(b) && hvg::checkSegment(grid, a, b).valid();
    ASSERT_EQ(f.motion(a, b), expected) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
    valid += expected ? 1 : 0;
  }
  EXPECT_GT(valid, 100);
}

TEST(GridMap, WorldFrameRoundTripsLatticePointsExactly) {
  for (const double res : {0.1, 0.05, 0.3, 1.0 / 3.0, 2.5}) {
    const ob::GridMap map(hvg::gridFromRows({"...."}), 0.3, -7.7, res);
    for (int i = -2; i <= 6000; i += (i < 600 ? 1 : 37)) {
      const hvg::Point p{double(i), double(6000 - i)};
      double x = 0.0;
      double y = 0.0;
      map.toWorld(p, x, y);
      ASSERT_EQ(map.toCell(x, y), p) << "resolution " << res << ", lattice point " << i;
      // Off-lattice points come back to within rounding.
      const hvg::Point q{i + 0.25, 0.5 * i + 0.5};
      map.toWorld(q, x, y);
      const hvg::Point back = map.toCell(x, y);
      EXPECT_NEAR(back.x, q.x, 1e-11);
      EXPECT_NEAR(back.y, q.y, 1e-11);
    }
  }
  // Without the snap, lattice points do not survive the round trip at such resolutions.
  ob::GridMap raw(hvg::gridFromRows({"...."}), 0.3, -7.7, 0.1);
  raw.setSnapTolerance(0.0);
  int exact = 0;
  for (int i = 0; i <= 600; ++i) {
    double x = 0.0;
    double y = 0.0;
    raw.toWorld({double(i), double(i)}, x, y);
    exact += raw.toCell(x, y) == hvg::Point{double(i), double(i)} ? 1 : 0;
  }
  EXPECT_LT(exact, 601);
  EXPECT_THROW(raw.setSnapTolerance(0.5), ompl::Exception);
}

TEST(GridMap, RejectsBadFramesAndSpaces) {
  const hvg::Grid grid = hvg::gridFromRows({"..", ".."});
  EXPECT_THROW(ob::GridMap(grid, 0.0, 0.0, 0.0), ompl::Exception);
  EXPECT_THROW(ob::GridMap(grid, 0.0, 0.0, -1.0), ompl::Exception);
  EXPECT_THROW(ob::GridMap(grid, std::nan(""), 0.0, 1.0), ompl::Exception);
  EXPECT_THROW(ob::GridMap(hvg::Grid(), 0.0, 0.0, 1.0), ompl::Exception);
  auto map = std::make_shared<ob::GridMap>(grid);
  auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(1));
  EXPECT_THROW(ob::GridValidityChecker(si, map), ompl::Exception);
  EXPECT_THROW(ob::GridMotionValidator(si, map), ompl::Exception);
  auto si2 = std::make_shared<ob::SpaceInformation>(map->makeRealVectorStateSpace());
  EXPECT_THROW(ob::GridValidityChecker(si2, nullptr), ompl::Exception);
}

TEST(GridMap, SpacesCoverTheMap) {
  const ob::GridMap map(hvg::gridFromRows({"...", "..."}), -1.0, 2.0, 0.5);
  const ob::StateSpacePtr rvSpace = map.makeRealVectorStateSpace();
  const ob::StateSpacePtr se2Space = map.makeSE2StateSpace();
  auto rv = rvSpace->as<ob::RealVectorStateSpace>();
  EXPECT_EQ(rv->getBounds().low[0], -1.0);
  EXPECT_EQ(rv->getBounds().high[0], 0.5);
  EXPECT_EQ(rv->getBounds().low[1], 2.0);
  EXPECT_EQ(rv->getBounds().high[1], 3.0);
  auto se2 = se2Space->as<ob::SE2StateSpace>();
  EXPECT_EQ(se2->getBounds().high[0], 0.5);
  EXPECT_EQ(se2->getBounds().high[1], 3.0);
}

}  // namespace
