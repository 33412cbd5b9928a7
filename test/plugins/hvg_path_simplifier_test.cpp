// HVGPathSimplifier: on RRTConnect paths over MovingAI maps (RealVector(2) and SE2), the HVG
// result is valid under the exact checker and never longer than simplifyMax on the same path,
// unless simplifyMax left the path's homotopy class (which the test then proves); hand cases for
// invalid input, grid paths, yaw, the world frame and simplifySolutionWithHVG.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"
#include "support/test_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

void setState(const ob::GridMapPtr& map, const og::SimpleSetupPtr& ss, ob::State* s, hvg::Point p,
              double yaw = 0.0) {
  const ob::StateSpace* space = ss->getStateSpace().get();
  if (space->getType() == ob::STATE_SPACE_SE2) s->as<ob::SE2StateSpace::StateType>()->setYaw(yaw);
  map->setCellPoint(space, s, p);
}

// A path through the given cell points.
og::PathGeometric makePath(const ob::GridMapPtr& map, const og::SimpleSetupPtr& ss,
                           const std::vector<hvg::Point>& points) {
  og::PathGeometric path(ss->getSpaceInformation());
  ob::State* s = ss->getSpaceInformation()->allocState();
  for (const hvg::Point& p : points) {
    setState(map, ss, s, p, 0.1 * static_cast<double>(path.getStateCount()));
    path.append(s);
  }
  ss->getSpaceInformation()->freeState(s);
  return path;
}

class SimplifierOnMaps : public ::testing::TestWithParam<og::GridSpaceType> {
 protected:
  static void SetUpTestSuite() {
    ompl::RNG::setSeed(42);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
};

INSTANTIATE_TEST_SUITE_P(Spaces, SimplifierOnMaps,
                         ::testing::Values(og::GRID_SPACE_REAL_VECTOR_2, og::GRID_SPACE_SE2),
                         [](const ::testing::TestParamInfo<og::GridSpaceType>& param) {
                           return param.param == og::GRID_SPACE_SE2 ? std::string("SE2")
                                                                    : std::string("RealVector2");
                         });

TEST_P(SimplifierOnMaps, RrtConnectPathsBecomeValidAndBeatSimplifyMaxWithinTheirClass) {
  if (!hvg::test::haveSharedMaps())
    GTEST_SKIP() << "no shared maps at " << hvg::test::sharedMapsDir();
  const std::vector<std::string> maps = {
      "street/256/Berlin_0_256.map", "street/256/Paris_1_256.map", "street/512/Denver_2_512.map",
      "random/random512-10-0.map", "bg512/AR0011SR.map"};
  constexpr int kQueriesPerMap = 4;
  int solved = 0;
  int strictlyShorter = 0;
  int otherClass = 0;
  int combinedBetter = 0;
  double sumGainVsMax = 0.0;    // relative to simplifyMax
  double sumGainVsInput = 0.0;  // relative to RRTConnect's raw path
  for (const std::string& name : maps) {
    const std::string file = hvg::test::sharedMapsDir() + "/" + name;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file));
    const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
    auto ss = og::makeGridSimpleSetup(map, GetParam());
    ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
    og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
    og::PathSimplifier reference(ss->getSpaceInformation());
    for (int k = 0; k < kQueriesPerMap; ++k) {
      // Long queries (the last buckets), cell centres: off the lattice on purpose.
      const hvg::ScenarioQuery& q = queries[queries.size() - 1 - static_cast<size_t>(k) * 7];
      ob::ScopedState<> start(ss->getStateSpace());
      ob::ScopedState<> goal(ss->getStateSpace());
      setState(map, ss, start.get(), {q.startX + 0.5, q.startY + 0.5}, 0.5);
      setState(map, ss, goal.get(), {q.goalX + 0.5, q.goalY + 0.5}, -2.0);
      ss->clear();
      ss->setStartAndGoalStates(start, goal);
      if (ss->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) {
        std::cout << "[ unsolved ] " << name << " line " << q.line << "\n";
        continue;
      }
      ++solved;
      const og::PathGeometric raw = ss->getSolutionPath();
      ASSERT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(raw)).valid());

      og::PathGeometric viaHvg = raw;
      og::PathGeometric viaMax = raw;
      simplifier.hvg(viaHvg);
      reference.simplifyMax(viaMax);
      const hvg::PathCheck check = hvg::validatePath(map->getGrid(), map->cellPath(viaHvg));
      EXPECT_TRUE(check.valid()) << name << " query line " << q.line << ": " << check.message;
      EXPECT_TRUE(ss->getSpaceInformation()->equalStates(viaHvg.getState(0), raw.getState(0)));
      EXPECT_TRUE(ss->getSpaceInformation()->equalStates(viaHvg.getStates().back(),
                                                         raw.getState(raw.getStateCount() - 1)));
      EXPECT_TRUE(viaHvg.check());  // OMPL's own check, with the exact motion validator

      const double lHvg = map->planarLength(viaHvg);
      const double lMax = map->planarLength(viaMax);
      const double lRaw = map->planarLength(raw);
      EXPECT_LE(lHvg, lRaw + 1e-9);
      if (lHvg > lMax + 1e-9) {
        // Only possible if simplifyMax's shortcuts left the input's homotopy class: the taut
        // path of a class is unique, so tautening simplifyMax's path must then give a different,
        // shorter length.
        og::PathGeometric tautMax = viaMax;
        simplifier.hvg(tautMax);
        EXPECT_LT(map->planarLength(tautMax), lHvg - 1e-9) << name << " query line " << q.line;
        ++otherClass;
      }
      if (lHvg < lMax - 1e-9) ++strictlyShorter;
      sumGainVsMax += (lMax - lHvg) / lMax;
      sumGainVsInput += (lRaw - lHvg) / lRaw;

      // The combination is never longer than hvg() alone (nor than its own simplifyMax run,
      // which draws other random shortcuts than `reference` did, so it is not compared here).
      og::PathGeometric combined = raw;
      simplifier.hvgWithShortcuts(combined);
      EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(combined)).valid());
      const double lCombined = map->planarLength(combined);
      EXPECT_LE(lCombined, lHvg + 1e-9) << name << " query line " << q.line;
      if (lCombined < lHvg - 1e-9) ++combinedBetter;
    }
  }
  ASSERT_GT(solved, 0);
  std::cout << "[ figures  ] " << solved
            << " RRTConnect paths; hvg strictly shorter than simplifyMax on " << strictlyShorter
            << ", longer on " << otherClass << " (simplifyMax left the homotopy class); mean gain "
            << 100.0 * sumGainVsMax / solved << "% of simplifyMax's length, "
            << 100.0 * sumGainVsInput / solved
            << "% of the raw path's; hvgWithShortcuts beat hvg on " << combinedBetter << "\n";
  RecordProperty("solved", solved);
  RecordProperty("strictly_shorter_than_simplifyMax", strictlyShorter);
  RecordProperty("simplifyMax_left_the_class", otherClass);
}

TEST_P(SimplifierOnMaps, RrtStarAndPrmPathsAreAcceptedToo) {
  if (!hvg::test::haveSharedMaps())
    GTEST_SKIP() << "no shared maps at " << hvg::test::sharedMapsDir();
  const std::string file = hvg::test::sharedMapsDir() + "/street/256/Boston_0_256.map";
  auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file));
  const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
  const hvg::ScenarioQuery& q = queries[queries.size() - 1];
  int checked = 0;
  for (int which = 0; which < 2; ++which) {
    auto ss = og::makeGridSimpleSetup(map, GetParam());
    if (which == 0)
      ss->setPlanner(std::make_shared<og::RRTstar>(ss->getSpaceInformation()));
    else
      ss->setPlanner(std::make_shared<og::PRM>(ss->getSpaceInformation()));
    ob::ScopedState<> start(ss->getStateSpace());
    ob::ScopedState<> goal(ss->getStateSpace());
    setState(map, ss, start.get(), {q.startX + 0.5, q.startY + 0.5});
    setState(map, ss, goal.get(), {q.goalX + 0.5, q.goalY + 0.5});
    ss->setStartAndGoalStates(start, goal);
    if (ss->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    og::PathGeometric path = ss->getSolutionPath();
    const double before = map->planarLength(path);
    og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
    simplifier.hvg(path);
    EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
    EXPECT_LE(map->planarLength(path), before + 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 2) << "RRT* or PRM found no path in 1 s";
}

class SimplifierHand : public ::testing::Test {
 protected:
  // A 6 x 5 map with a wall: cells x = 2..3 of rows 1..4 blocked (y = 0 first).
  ob::GridMapPtr map = std::make_shared<ob::GridMap>(
      hvg::gridFromRows({"......", "..@@..", "..@@..", "..@@..", "..@@.."}));
};

TEST_F(SimplifierHand, InvalidInputIsLeftUntouched) {
  auto ss = og::makeGridSimpleSetup(map);
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  og::PathGeometric path = makePath(map, ss, {{0.5, 3.5}, {5.5, 3.5}});  // through the wall
  const og::PathGeometric before = path;
  EXPECT_FALSE(simplifier.hvg(path));
  ASSERT_EQ(path.getStateCount(), before.getStateCount());
  for (unsigned i = 0; i < path.getStateCount(); ++i)
    EXPECT_TRUE(ss->getSpaceInformation()->equalStates(path.getState(i), before.getState(i)));
  // Too short to simplify.
  og::PathGeometric one = makePath(map, ss, {{0.5, 3.5}});
  EXPECT_FALSE(simplifier.hvg(one));
  EXPECT_EQ(one.getStateCount(), 1u);
}

TEST_F(SimplifierHand, WithoutAGridItWarnsAndReturnsFalse) {
  auto space = map->makeRealVectorStateSpace();
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  og::HVGPathSimplifier simplifier(si);
  EXPECT_EQ(simplifier.getGridMap(), nullptr);
  og::PathGeometric path(si);
  ob::ScopedState<> s(space);
  s[0] = 0.5;
  s[1] = 0.5;
  path.append(s.get());
  s[0] = 5.5;
  path.append(s.get());
  EXPECT_FALSE(simplifier.hvg(path));
  // With the map passed explicitly it works.
  og::HVGPathSimplifier withMap(si, map);
  og::PathGeometric detour = path;
  detour.getStates().insert(detour.getStates().begin() + 1, si->cloneState(detour.getState(0)));
  detour.getState(1)->as<ob::RealVectorStateSpace::StateType>()->values[1] = 0.2;
  EXPECT_TRUE(withMap.hvg(detour));
  EXPECT_EQ(detour.getStateCount(), 2u);
}

TEST_F(SimplifierHand, GridPathGivesTheEnginesResult) {
  auto ss = og::makeGridSimpleSetup(map);
  auto search = hvg::makeSearch("astar", map->getGrid());
  const hvg::SearchResult r = search->search({0, 4}, {6, 4});
  ASSERT_TRUE(r.found);
  og::PathGeometric path = makePath(map, ss, hvg::toPath(r.path));
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  EXPECT_TRUE(simplifier.hvg(path));
  const hvg::HvgResult expected = hvg::tautenPath(map->getGrid(), hvg::toPath(r.path));
  const std::vector<hvg::Point> got = map->cellPath(path);
  EXPECT_EQ(got.size(), expected.path.size());
  EXPECT_NEAR(hvg::pathLength(got), expected.length, 1e-12);
  // Around the wall's bottom: (0,4) -> (2,1) -> (4,1) -> (6,4).
  EXPECT_NEAR(hvg::pathLength(got), 2.0 * std::hypot(2.0, 3.0) + 2.0, 1e-12);
  EXPECT_GT(simplifier.getLastHvgStats().graphVertices, 0u);
  EXPECT_EQ(&simplifier.lastStats(), &simplifier.getLastHvgStats());  // the old name, kept
  // Already taut: unchanged.
  EXPECT_FALSE(simplifier.hvg(path));
}

TEST_F(SimplifierHand, SE2EndsKeepTheirYawAndYawModesApply) {
  auto ss = og::makeGridSimpleSetup(map, og::GRID_SPACE_SE2);
  const std::vector<hvg::Point> points = {{0.5, 4.5}, {0.5, 0.5}, {5.5, 0.5}, {5.5, 4.5}};
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  for (const auto mode : {ob::GridMap::YAW_INTERPOLATE, ob::GridMap::YAW_ALONG_SEGMENT}) {
    map->setYawMode(mode);
    og::PathGeometric path = makePath(map, ss, points);
    const double yaw0 = path.getState(0)->as<ob::SE2StateSpace::StateType>()->getYaw();
    const double yaw1 = path.getStates().back()->as<ob::SE2StateSpace::StateType>()->getYaw();
    ASSERT_TRUE(simplifier.hvg(path));
    ASSERT_GE(path.getStateCount(), 3u);
    EXPECT_EQ(path.getState(0)->as<ob::SE2StateSpace::StateType>()->getYaw(), yaw0);
    EXPECT_EQ(path.getStates().back()->as<ob::SE2StateSpace::StateType>()->getYaw(), yaw1);
    const auto* s = path.getState(1)->as<ob::SE2StateSpace::StateType>();
    const auto* t = path.getState(2)->as<ob::SE2StateSpace::StateType>();
    if (mode == ob::GridMap::YAW_ALONG_SEGMENT)
      EXPECT_NEAR(s->getYaw(), std::atan2(t->getY() - s->getY(), t->getX() - s->getX()), 1e-12);
    else
      EXPECT_GT(std::fabs(std::remainder(s->getYaw() - yaw0, 2 * M_PI)), 0.0);
  }
}

// The states a path (RealVector(2)) held, with copies of their values, to check after a simplifier
// ran that the ones it dropped were neither freed (under AddressSanitizer a read of a freed state
// fails) nor kept in the path, and to free them as OMPL's freeStates(false) contract asks.
struct KeptStates {
  ob::SpaceInformationPtr si;
  std::vector<ob::State*> states;
  std::vector<ob::State*> copies;

  KeptStates(const ob::SpaceInformationPtr& space, const og::PathGeometric& path) : si(space) {
    for (ob::State* s : const_cast<og::PathGeometric&>(path).getStates()) {
      states.push_back(s);
      copies.push_back(si->cloneState(s));
    }
  }

  // Checks every kept state against its copy; frees those not in the path (the caller's now).
  int checkAndFreeDropped(const og::PathGeometric& path) {
    const std::vector<ob::State*>& now = const_cast<og::PathGeometric&>(path).getStates();
    int dropped = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      // Read here, in instrumented code (OMPL's own equalStates is not built with ASan).
      const double* v = states[i]->as<ob::RealVectorStateSpace::StateType>()->values;
      const double* c = copies[i]->as<ob::RealVectorStateSpace::StateType>()->values;
      EXPECT_TRUE(v[0] == c[0] && v[1] == c[1]) << "state " << i << " changed";
      if (std::find(now.begin(), now.end(), states[i]) == now.end()) {
        si->freeState(states[i]);
        ++dropped;
      }
      si->freeState(copies[i]);
    }
    return dropped;
  }
};

TEST_F(SimplifierHand, FreeStatesFalseLeavesTheDroppedStatesToTheCaller) {
  auto ss = og::makeGridSimpleSetup(map);
  const std::vector<hvg::Point> detour = {
      {0.5, 4.5}, {0.5, 0.5}, {1.5, 0.2}, {5.5, 0.5}, {5.5, 4.5}};
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  simplifier.freeStates(false);
  og::PathGeometric path = makePath(map, ss, detour);
  KeptStates kept(ss->getSpaceInformation(), path);
  ASSERT_TRUE(simplifier.hvg(path));
  EXPECT_EQ(path.getStates().front(), kept.states.front());  // the ends are the input's objects
  EXPECT_EQ(path.getStates().back(), kept.states.back());
  EXPECT_EQ(kept.checkAndFreeDropped(path), 3);  // the three intermediate states
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
}

TEST_F(SimplifierHand, FreeStatesFalseIsHonouredWithShortcutsToo) {
  auto ss = og::makeGridSimpleSetup(map);
  const std::vector<hvg::Point> detour = {
      {0.5, 4.5}, {0.5, 0.5}, {1.5, 0.2}, {5.5, 0.5}, {5.5, 4.5}};
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  simplifier.freeStates(false);
  og::PathGeometric path = makePath(map, ss, detour);
  KeptStates kept(ss->getSpaceInformation(), path);
  ASSERT_TRUE(simplifier.hvgWithShortcuts(path));
  EXPECT_EQ(path.getStates().front(), kept.states.front());
  EXPECT_EQ(path.getStates().back(), kept.states.back());
  EXPECT_EQ(kept.checkAndFreeDropped(path), 3);
  // Under the wall, round its corners (2, 1) and (4, 1).
  EXPECT_NEAR(map->planarLength(path),
              hvg::distance(hvg::Point{0.5, 4.5}, hvg::Point{2, 1}) + 2.0 +
                  hvg::distance(hvg::Point{4, 1}, hvg::Point{5.5, 4.5}),
              1e-9);
  // With the default (free the dropped states) LeakSanitizer sees no leak and nothing is freed
  // twice.
  og::HVGPathSimplifier freeing(ss->getSpaceInformation());
  og::PathGeometric other = makePath(map, ss, detour);
  EXPECT_TRUE(freeing.hvgWithShortcuts(other));
  EXPECT_TRUE(freeing.hvg(other) == false);
}

// hvgPlus() on a path below an island: hvg() keeps the long class below, hvgPlus() takes the
// short one above; with freeStates(false) the dropped states are the caller's.
TEST(SimplifierPlus, LeavesTheClassAndHonoursFreeStates) {
  auto map = std::make_shared<ob::GridMap>(
      hvg::gridFromRows({"..........", "....@@....", "....@@....", "....@@....", "....@@....",
                         "....@@....", "..........", ".........."}));
  auto ss = og::makeGridSimpleSetup(map);
  const std::vector<hvg::Point> below = {{1.5, 2.5}, {1.5, 7.5}, {8.5, 7.5}, {8.5, 2.5}};
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  og::PathGeometric plain = makePath(map, ss, below);
  ASSERT_TRUE(simplifier.hvg(plain));
  const double hvgLength = map->planarLength(plain);
  // Round (4, 6) and (6, 6) below; round (4, 1) and (6, 1) above.
  EXPECT_NEAR(hvgLength, 2 * hvg::distance(hvg::Point{1.5, 2.5}, hvg::Point{4, 6}) + 2, 1e-9);
  simplifier.freeStates(false);
  og::PathGeometric path = makePath(map, ss, below);
  KeptStates kept(ss->getSpaceInformation(), path);
  ASSERT_TRUE(simplifier.hvgPlus(path));
  const double above = 2 * hvg::distance(hvg::Point{1.5, 2.5}, hvg::Point{4, 1}) + 2;
  EXPECT_NEAR(map->planarLength(path), above, 1e-9);
  EXPECT_LT(map->planarLength(path), hvgLength - 1);
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
  EXPECT_EQ(path.getStates().front(), kept.states.front());  // the ends are the input's objects
  EXPECT_EQ(path.getStates().back(), kept.states.back());
  EXPECT_EQ(kept.checkAndFreeDropped(path), 2);  // the two intermediate states
  EXPECT_GT(simplifier.getLastHvgStats().graphVertices, 0u);
  EXPECT_FALSE(simplifier.hvgPlus(path));  // already optimal: unchanged
  // An invalid input is left untouched, as by hvg().
  og::PathGeometric through = makePath(map, ss, {{1.5, 2.5}, {8.5, 2.5}});
  EXPECT_FALSE(simplifier.hvgPlus(through));
  EXPECT_EQ(through.getStateCount(), 2u);
}

TEST_F(SimplifierHand, CoordinatesBeyondXyAreInterpolatedByArcLength) {
  // RealVector(3): z goes from 5 at the start to 6 at the goal along the tautened path.
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, 0.0), bounds.setHigh(0, 6.0), bounds.setLow(1, 0.0), bounds.setHigh(1, 5.0);
  bounds.setLow(2, 0.0), bounds.setHigh(2, 10.0);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  ob::setGridValidity(si, map);
  si->setup();
  og::PathGeometric path(si);
  ob::ScopedState<> s(space);
  const std::vector<std::array<double, 3>> points = {
      {0.5, 4.5, 5.0}, {0.5, 0.5, 9.0}, {5.5, 0.5, 1.0}, {5.5, 4.5, 6.0}};
  for (const auto& p : points) {
    s[0] = p[0], s[1] = p[1], s[2] = p[2];
    path.append(s.get());
  }
  og::HVGPathSimplifier simplifier(si);
  ASSERT_TRUE(simplifier.hvg(path));
  ASSERT_EQ(path.getStateCount(), 4u);  // start, (2, 1), (4, 1), goal
  const std::vector<hvg::Point> cells = map->cellPath(path);
  const double total = hvg::pathLength(cells);
  double along = 0.0;
  for (unsigned i = 0; i < path.getStateCount(); ++i) {
    if (i > 0) along += hvg::distance(cells[i - 1], cells[i]);
    const double z = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values[2];
    EXPECT_NEAR(z, 5.0 + along / total, 1e-12) << "state " << i;
  }
  EXPECT_TRUE(path.check());
}

TEST_F(SimplifierHand, AGridEditedInPlaceIsSeenByTheNextCall) {
  auto ss = og::makeGridSimpleSetup(map);
  const std::vector<hvg::Point> around = {{0.5, 4.5}, {0.5, 0.5}, {5.5, 0.5}, {5.5, 4.5}};
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  og::PathGeometric first = makePath(map, ss, around);
  ASSERT_TRUE(simplifier.hvg(first));  // round the wall's corners (2, 1) and (4, 1)
  // Block cell (1, 1) in place: the taut path now bends at (1, 1) instead of (2, 1).
  auto& grid = const_cast<hvg::Grid&>(map->getGrid());
  grid.setBlocked(1, 1, true);
  og::PathGeometric second = makePath(map, ss, around);
  ASSERT_TRUE(simplifier.hvg(second));
  EXPECT_TRUE(hvg::validatePath(grid, map->cellPath(second)).valid());
  EXPECT_NEAR(map->planarLength(second),
              hvg::distance(hvg::Point{0.5, 4.5}, hvg::Point{1, 1}) + 3.0 +
                  hvg::distance(hvg::Point{4, 1}, hvg::Point{5.5, 4.5}),
              1e-12);
}

TEST(SimplifierClasses, LoopRoundAnIslandMayEndInAShorterClass) {
  // An island of 4 x 4 blocked cells in a 20 x 20 map; the input goes round it once on its way
  // from (2, 2) to (18, 2). Every path homotopic to it winds round the island and so reaches
  // y >= 12 (the island's top), which costs at least 2 x (12 - 2) = 20; hvg() ends at the
  // straight segment, length 16, in a shorter class.
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (int y = 8; y < 12; ++y) rows[static_cast<std::size_t>(y)].replace(8, 4, "@@@@");
  auto map = std::make_shared<ob::GridMap>(hvg::gridFromRows(rows));
  auto ss = og::makeGridSimpleSetup(map);
  const std::vector<hvg::Point> loop = {{2, 2},  {7, 7}, {13, 7}, {13, 13},
                                        {7, 13}, {7, 7}, {18, 2}};
  og::PathGeometric path = makePath(map, ss, loop);
  ASSERT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  ASSERT_TRUE(simplifier.hvg(path));
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
  EXPECT_LT(map->planarLength(path), 20.0);
  EXPECT_NEAR(map->planarLength(path), 16.0, 1e-12);
}

TEST(SimplifierThreads, CountsAreBounded) {
  auto map = std::make_shared<ob::GridMap>(hvg::gridFromRows({"..", ".."}));
  auto ss = og::makeGridSimpleSetup(map);
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  simplifier.setThreads(0);
  simplifier.setThreads(ob::GridMap::MAX_THREADS);
  EXPECT_THROW(simplifier.setThreads(ob::GridMap::MAX_THREADS + 1), ompl::Exception);
  EXPECT_THROW(simplifier.setThreads(static_cast<unsigned>(-1)), ompl::Exception);
  EXPECT_EQ(simplifier.getThreads(), ob::GridMap::MAX_THREADS);
}

TEST(SimplifierThreads, EngineFactoriesShareTheBound) {
  EXPECT_NE(ob::GridMap::makeEngine(ob::GridMap::MAX_THREADS, true), nullptr);
  EXPECT_NE(ob::GridMap::makeHvgPlus(ob::GridMap::MAX_THREADS, false), nullptr);
  EXPECT_THROW(ob::GridMap::makeEngine(ob::GridMap::MAX_THREADS + 1, true), ompl::Exception);
  EXPECT_THROW(ob::GridMap::makeHvgPlus(ob::GridMap::MAX_THREADS + 1, true), ompl::Exception);
  // validateInput reaches the engine: without it an invalid path is not reported as such.
  const hvg::Grid grid = hvg::gridFromRows({"...", ".#.", "..."});
  const hvg::Path through{{0.5, 1.5}, {2.5, 1.5}};
  EXPECT_THROW(ob::GridMap::makeHvgPlus(1, true)->run(grid, through), hvg::Error);
  EXPECT_NO_THROW(ob::GridMap::makeHvgPlus(1, false)->run(grid, through));
}

TEST(SimplifierWorldFrame, FineResolutionPathsWrapCornersExactly) {
  ompl::RNG::setSeed(7);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // 0.1 m cells with an odd origin: corners only survive the world round trip thanks to the snap.
  const hvg::Grid grid = hvg::test::randomGrid(60, 40, 0.2, 3);
  auto map = std::make_shared<ob::GridMap>(grid, 0.3, -7.7, 0.1);
  auto ss = og::makeGridSimpleSetup(map);
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  int done = 0;
  for (int k = 0; k < 6; ++k) {
    const hvg::Point a{0.5 + k, 0.5}, b{59.5 - k, 39.5};
    if (!grid.inFreeClosure(a) || !grid.inFreeClosure(b)) continue;
    ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
    map->setCellPoint(ss->getStateSpace().get(), start.get(), a);
    map->setCellPoint(ss->getStateSpace().get(), goal.get(), b);
    ss->clear();
    ss->setStartAndGoalStates(start, goal);
    if (ss->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    const double before = map->planarLength(ss->getSolutionPath());
    hvg::HvgStats stats;
    EXPECT_TRUE(og::simplifySolutionWithHVG(*ss, nullptr, &stats));
    const og::PathGeometric& after = ss->getSolutionPath();
    EXPECT_TRUE(hvg::validatePath(grid, map->cellPath(after)).valid());
    EXPECT_LT(map->planarLength(after), before);
    EXPECT_GT(stats.graphVertices, 0u);
    ++done;
  }
  EXPECT_GT(done, 0);
}

TEST(SimplifierWorldFrame, SimplifySolutionWithoutASolutionIsFalse) {
  auto map = std::make_shared<ob::GridMap>(hvg::gridFromRows({"..", ".."}));
  auto ss = og::makeGridSimpleSetup(map);
  EXPECT_FALSE(og::simplifySolutionWithHVG(*ss));
}

}  // namespace
