// Robots' frames and spaces: maps far from the world origin (UTM-like frames) plan and tauten with
// the default snap tolerance at every origin and resolution tried; car-like spaces (Dubins,
// Reeds-Shepp, SE2 subclasses that curve) are refused by every class of the plugin.
#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/io/movingai.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/GridValidityChecker.h"
#include "hvg_ompl/HVGPathSimplifier.h"
#include "support/ompl_query.h"
#include "support/test_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using hvg::test::setStartGoal;

// The path is valid in cell units, by the exact rules, and by OMPL's own check.
void expectValid(const ob::GridMap& map, const og::PathGeometric& path, const std::string& where) {
  const hvg::PathCheck check = hvg::validatePath(map.getGrid(), map.cellPath(path));
  EXPECT_TRUE(check.valid()) << where << ": " << check.message;
  EXPECT_TRUE(path.check()) << where;
}

TEST(FarFrames, PlanAndTautenAtEveryOriginAndResolution) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(11);
  const hvg::Grid grid = hvg::readMovingAiMap(hvg::test::sourceDir() + "/data/Berlin_0_256.map");
  const hvg::Point s{41, 156};
  const hvg::Point g{252, 233};
  double nearLength = 0.0;  // GridHVG's length in cells at origin 0
  int combinations = 0;
  for (const double origin : {0.0, 1e5, 1e6, 5e6, 1e7}) {
    for (const double resolution : {0.001, 0.05, 0.1}) {
      const std::string where =
          "origin " + std::to_string(origin) + " m, " + std::to_string(resolution) + " m cells";
      auto map = std::make_shared<ob::GridMap>(grid, origin, -origin, resolution);
      EXPECT_LT(map->getSnapTolerance(), 1e-4) << where;
      og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
      setStartGoal(map, *ss, s, g);

      auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
      ss->setPlanner(planner);
      ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << where;
      expectValid(*map, ss->getSolutionPath(), where + ", GridHVG");
      const double cells = map->planarLength(ss->getSolutionPath()) / resolution;
      EXPECT_LT(cells, planner->getLastGridLength() / resolution - 1.0)
          << where << ": not tautened";
      if (origin == 0.0 && resolution == 0.001) nearLength = cells;
      EXPECT_NEAR(cells, nearLength, 1e-6 * nearLength) << where;

      ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
      og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
      for (int run = 0; run < 2; ++run) {
        setStartGoal(map, *ss, s, g);
        ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << where;
        og::PathGeometric& path = ss->getSolutionPath();
        const double raw = map->planarLength(path);
        EXPECT_TRUE(simplifier.hvg(path)) << where << ", RRTConnect run " << run;
        expectValid(*map, path, where + ", RRTConnect + hvg()");
        EXPECT_LT(map->planarLength(path), raw) << where;
      }
      ++combinations;
    }
  }
  EXPECT_EQ(combinations, 15);
}

TEST(FarFrames, LatticePointsRoundTripFarOut) {
  const hvg::Grid grid(300, 200);
  for (const double origin : {1e5, 5e6, 1e7, -1e7}) {
    for (const double resolution : {0.001, 0.03, 0.05, 0.1}) {
      const ob::GridMap map(grid, origin, origin / 2, resolution);
      for (int c = 0; c <= 300; ++c) {
        double x = 0.0;
        double y = 0.0;
        map.toWorld({static_cast<double>(c), static_cast<double>(c % 201)}, x, y);
        const hvg::Point back = map.toCell(x, y);
        ASSERT_EQ(back.x, c) << origin << " " << resolution;
        ASSERT_EQ(back.y, c % 201) << origin << " " << resolution;
      }
    }
  }
}

TEST(FarFrames, ToleranceFollowsTheFrame) {
  const hvg::Grid grid(256, 256);
  const ob::GridMap near(grid, 0.0, 0.0, 0.05);
  EXPECT_EQ(near.getSnapTolerance(), ob::GridMap::MIN_SNAP_TOLERANCE);
  const ob::GridMap far(grid, 5e6, 5e6, 0.05);
  EXPECT_EQ(far.getSnapTolerance(), ob::GridMap::frameTolerance(256, 256, 5e6, 5e6, 0.05));
  // The spacing of doubles at 5e6 m is 2^-30 m, 1.9e-8 cells of 0.05 m.
  EXPECT_GT(far.getSnapTolerance(), std::ldexp(1.0, -30) / 0.05);
  EXPECT_LT(far.getSnapTolerance(), 1e-6);
  EXPECT_EQ(far.inflated(0.1)->getSnapTolerance(), far.getSnapTolerance());
  // docs/ompl.md's table (256 x 256, the farthest coordinate origin + 256 r).
  const auto tolerance = [](double farthest, double r) {
    return ob::GridMap::frameTolerance(256, 256, farthest - 256 * r, 0.0, r);
  };
  EXPECT_NEAR(tolerance(5e6, 0.05), 7.5e-8, 0.05e-8);
  EXPECT_NEAR(tolerance(1e7, 0.001), 7.5e-6, 0.05e-6);
  EXPECT_NEAR(tolerance(1e6, 0.1), 4.7e-9, 0.05e-9);
  EXPECT_NEAR(tolerance(1e9, 0.001), 4.8e-4, 0.05e-4);
  EXPECT_EQ(tolerance(256 * 0.1, 0.1), ob::GridMap::MIN_SNAP_TOLERANCE);
  // A frame the doubles cannot resolve is refused, saying why.
  try {
    const ob::GridMap absurd(grid, 1e13, 0.0, 0.001);
    FAIL() << "a frame at 1e13 m with 0.001 m cells was accepted";
  } catch (const ompl::Exception& e) {
    EXPECT_NE(std::string(e.what()).find("too far from the world origin"), std::string::npos)
        << e.what();
  }
}

// An SE2 space with SE2's motions but its own metric (yaw counts as much as position).
class YawHeavySpace : public ob::SE2StateSpace {
 public:
  double distance(const ob::State* a, const ob::State* b) const override {
    return 2.0 * ob::SE2StateSpace::distance(a, b);
  }
};

// An SE2 space that adds nothing: its motions are SE2's.
class PlainSubclass : public ob::SE2StateSpace {};

template <class F>
std::string refusal(F call) {
  try {
    call();
  } catch (const ompl::Exception& e) {
    return e.what();
  }
  return "";
}

TEST(CarLikeSpaces, AreRefusedSayingWhyAndWhatToUse) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto map = std::make_shared<ob::GridMap>(hvg::gridFromRows({"......", "..@@..", "......"}), 2.0,
                                           3.0, 0.5);
  const std::vector<std::shared_ptr<ob::SE2StateSpace>> cars = {
      std::make_shared<ob::DubinsStateSpace>(1.0),
      std::make_shared<ob::DubinsStateSpace>(0.2, true),
      std::make_shared<ob::ReedsSheppStateSpace>(0.5), std::make_shared<YawHeavySpace>()};
  for (const auto& space : cars) {
    space->setBounds(map->makeSE2StateSpace()->as<ob::SE2StateSpace>()->getBounds());
    SCOPED_TRACE(space->getName());
    const std::string why = ob::GridMap::whyUnsupported(space.get());
    EXPECT_FALSE(ob::GridMap::isSupportedSpace(space.get()));
    EXPECT_NE(why.find("car-like"), std::string::npos) << why;
    EXPECT_NE(why.find("HVGPathSimplifier"), std::string::npos) << why;
    EXPECT_NE(why.find("MotionValidator"), std::string::npos) << why;
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const std::string motion = refusal([&] { ob::setGridValidity(si, map); });
    EXPECT_EQ(motion, "GridMotionValidator: " + why);
    // Points are points: the validity checker is fine, and what comes after it refuses.
    si->setStateValidityChecker(std::make_shared<ob::GridValidityChecker>(si, map));
    si->setup();
    og::GridHVG planner(si);
    EXPECT_EQ(refusal([&] { planner.setup(); }), "GridHVG: " + why);
    og::PathGeometric path(si);
    ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
    a->setXY(2.25, 3.25), b->setXY(4.75, 4.25);
    path.append(a.get());
    path.append(b.get());
    og::HVGPathSimplifier simplifier(si);
    EXPECT_EQ(refusal([&] { simplifier.hvg(path); }), "HVGPathSimplifier: " + why);
  }
  EXPECT_NE(ob::GridMap::whyUnsupported(cars.front().get()).find("interpolate()"),
            std::string::npos);
  EXPECT_NE(ob::GridMap::whyUnsupported(cars.back().get()).find("distance()"), std::string::npos);

  // Spaces whose motions are straight segments are supported, with or without bounds.
  const std::vector<ob::StateSpacePtr> straight = {
      std::make_shared<ob::SE2StateSpace>(), std::make_shared<PlainSubclass>(),
      std::make_shared<ob::RealVectorStateSpace>(3), map->makeRealVectorStateSpace(),
      map->makeSE2StateSpace()};
  for (const ob::StateSpacePtr& space : straight) {
    EXPECT_EQ(ob::GridMap::whyUnsupported(space.get()), "") << space->getName();
    EXPECT_TRUE(ob::GridMap::isSupportedSpace(space.get()));
  }
  auto rv1 = std::make_shared<ob::RealVectorStateSpace>(1);
  EXPECT_FALSE(ob::GridMap::readsPoints(rv1.get()));
  EXPECT_NE(ob::GridMap::whyUnsupported(rv1.get()).find("neither RealVector"), std::string::npos);
}

}  // namespace
