// Bounded time: GridHVG stops its grid search and its post-processing when the termination
// condition fires and says what it returns; hvg(path, ptc), hvgPlus(path, ptc) and
// hvgWithShortcuts(path, ptc) return soon after it fires with a valid path never longer than
// their input. The time bounds are on the CPU time of the calling thread (the engines run on
// it: one thread), so a loaded machine, which delays the return in wall time, cannot fail them;
// a wall-clock bound far above them catches a call that waits instead of working.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/domain/random_map.h"
#include "hvg/geometry/length.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"
#include "support/clocks.h"
#include "support/ompl_query.h"
#include "support/test_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using hvg::test::Clocks;
using hvg::test::kHangMs;
using hvg::test::setStartGoal;

// A condition that fires on its n-th evaluation (n = 1: the first), counting them in *calls.
ob::PlannerTerminationCondition firesOnCall(int n, const std::shared_ptr<int>& calls) {
  return ob::PlannerTerminationCondition([n, calls] { return ++*calls >= n; });
}

og::PathGeometric statePath(const ob::GridMapPtr& map, const ob::SpaceInformationPtr& si,
                            const hvg::Path& cells) {
  og::PathGeometric path(si);
  ob::State* s = si->allocState();
  for (const hvg::Point& p : cells) {
    map->setCellPoint(si->getStateSpace().get(), s, p);
    path.append(s);
  }
  si->freeState(s);
  return path;
}

TEST(GridHvgTimeLimit, FiveMillisecondsStopAStarOnA2000Map) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto map = std::make_shared<ob::GridMap>(hvg::randomMap(2000, 2000, 0.3, 1));
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
  auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  // A first, short query builds the search's tables for this map (not interruptible).
  setStartGoal(map, *ss, {2, 2}, {5, 5});
  ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);

  setStartGoal(map, *ss, {2, 2}, {1998, 1998});
  const Clocks clocks;
  const ob::PlannerStatus status = ss->solve(0.005);
  const double cpu = clocks.cpuMs();
  EXPECT_LT(cpu, 60.0 * hvg::test::kSanitizerSlowdown)
      << "solve(0.005) took " << cpu << " ms of CPU";
  EXPECT_LT(clocks.wallMs(), kHangMs);
  // The full A* search expands about 1.2 million vertices: it cannot finish in 5 ms.
  EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
  EXPECT_TRUE(planner->getLastStoppedEarly());
  EXPECT_FALSE(ss->getProblemDefinition()->hasSolution());
}

// Counts the condition's evaluations of a full solve, then fires it on each of them in turn.
TEST(GridHvgTimeLimit, StoppedPostProcessingReturnsAValidPathAndSaysSo) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto map = std::make_shared<ob::GridMap>(
      hvg::readMovingAiMap(hvg::test::sourceDir() + "/data/Berlin_0_256.map"));
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
  auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  const auto solve = [&](const ob::PlannerTerminationCondition& ptc) {
    setStartGoal(map, *ss, {41, 156}, {252, 233});
    ss->setup();
    return planner->solve(ptc);
  };

  // The grid path alone: how many evaluations the search makes.
  ASSERT_TRUE(planner->params().setParam("post_process", "0"));
  auto searchCalls = std::make_shared<int>(0);
  ASSERT_EQ(solve(firesOnCall(1 << 30, searchCalls)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(planner->getLastTautened());
  EXPECT_FALSE(planner->getLastStoppedEarly());
  const double gridLength = planner->getLastGridLength();
  ASSERT_TRUE(planner->params().setParam("post_process", "1"));
  auto allCalls = std::make_shared<int>(0);
  ASSERT_EQ(solve(firesOnCall(1 << 30, allCalls)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(planner->getLastTautened());
  EXPECT_FALSE(planner->getLastHvgStats().stopped);
  const double tautLength = map->planarLength(ss->getSolutionPath());
  ASSERT_LT(tautLength, gridLength - 1.0);
  ASSERT_GT(*allCalls, *searchCalls + 2);

  for (int n = 1; n <= *allCalls; ++n) {
    SCOPED_TRACE("fired on evaluation " + std::to_string(n));
    const ob::PlannerStatus status = solve(firesOnCall(n, std::make_shared<int>(0)));
    EXPECT_TRUE(planner->getLastStoppedEarly());
    if (n <= *searchCalls) {  // during the search: nothing to return
      EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
      continue;
    }
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(ss->getProblemDefinition()->hasApproximateSolution());
    EXPECT_FALSE(planner->getLastTautened());
    const og::PathGeometric& path = ss->getSolutionPath();
    EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
    EXPECT_TRUE(path.check());
    // The grid path, or HVG's best path so far.
    const double length = map->planarLength(path);
    EXPECT_LE(length, gridLength + 1e-9);
    EXPECT_GE(length, tautLength - 1e-9);

    ob::PlannerData data(ss->getSpaceInformation());
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties["tautened BOOLEAN"], "0");
    EXPECT_EQ(data.properties["stopped early BOOLEAN"], "1");
  }
}

TEST(GridHvgTimeLimit, BenchmarkRecordsWhetherThePathWasTautened) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto map = std::make_shared<ob::GridMap>(
      hvg::readMovingAiMap(hvg::test::sourceDir() + "/data/Berlin_0_256.map"));
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
  setStartGoal(map, *ss, {41, 156}, {252, 233});
  ompl::tools::Benchmark benchmark(*ss, "time limit test");
  auto taut = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  auto raw = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  raw->setName("GridHVG_raw");
  ASSERT_TRUE(raw->params().setParam("post_process", "0"));
  benchmark.addPlanner(taut);
  benchmark.addPlanner(raw);
  ompl::tools::Benchmark::Request request(10.0, 1024.0, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  benchmark.benchmark(request);
  const auto& planners = benchmark.getRecordedExperimentData().planners;
  ASSERT_EQ(planners.size(), 2u);
  const auto& tautRun = planners[0].runs.at(0);
  const auto& rawRun = planners[1].runs.at(0);
  EXPECT_EQ(tautRun.at("solved BOOLEAN"), "1");
  EXPECT_EQ(rawRun.at("solved BOOLEAN"), "1");
  EXPECT_EQ(tautRun.at("tautened BOOLEAN"), "1");
  EXPECT_EQ(rawRun.at("tautened BOOLEAN"), "0");
  EXPECT_EQ(tautRun.at("stopped early BOOLEAN"), "0");
  EXPECT_EQ(tautRun.at("grid path length REAL"), rawRun.at("grid path length REAL"));
}

class SimplifierTimeLimit : public ::testing::Test {
 protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    map = std::make_shared<ob::GridMap>(hvg::randomMap(2000, 2000, 0.1, 1));
    ss = og::makeGridSimpleSetup(map);
    ss->getSpaceInformation()->setup();
    const hvg::SearchResult r =
        hvg::makeSearch("astar", map->getGrid())->search({2, 2}, {1998, 1998});
    ASSERT_TRUE(r.found);
    input = hvg::toPath(r.path);
  }
  ob::GridMapPtr map;
  og::SimpleSetupPtr ss;
  hvg::Path input;
};

TEST_F(SimplifierTimeLimit, OneMillisecondReturnsAValidPathNoLonger) {
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  using Call =
      bool (og::HVGPathSimplifier::*)(og::PathGeometric&, const ob::PlannerTerminationCondition&);
  const std::vector<std::pair<std::string, Call>> calls = {
      {"hvg", &og::HVGPathSimplifier::hvg},
      {"hvgPlus", &og::HVGPathSimplifier::hvgPlus},
      {"hvgWithShortcuts", &og::HVGPathSimplifier::hvgWithShortcuts}};
  for (const auto& [name, call] : calls) {
    SCOPED_TRACE(name);
    og::PathGeometric path = statePath(map, ss->getSpaceInformation(), input);
    const ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(0.001);
    const Clocks clocks;
    (simplifier.*call)(path, ptc);
    const double cpu = clocks.cpuMs();
    EXPECT_LT(cpu, 30.0 * hvg::test::kSanitizerSlowdown)
        << name << "(path, 1 ms) took " << cpu << " ms of CPU";
    EXPECT_LT(clocks.wallMs(), kHangMs);
    EXPECT_TRUE(simplifier.getLastHvgStats().stopped);
    const hvg::Path cells = map->cellPath(path);
    EXPECT_TRUE(hvg::validatePath(map->getGrid(), cells).valid());
    EXPECT_TRUE(hvg::isNotLonger(cells, input));
    EXPECT_EQ(cells.front(), input.front());
    EXPECT_EQ(cells.back(), input.back());
  }
}

TEST_F(SimplifierTimeLimit, AConditionThatNeverFiresChangesNothing) {
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  og::PathGeometric plain = statePath(map, ss->getSpaceInformation(), input);
  og::PathGeometric bounded = statePath(map, ss->getSpaceInformation(), input);
  EXPECT_TRUE(simplifier.hvg(plain));
  EXPECT_TRUE(simplifier.hvg(bounded, ob::plannerNonTerminatingCondition()));
  EXPECT_FALSE(simplifier.getLastHvgStats().stopped);
  EXPECT_EQ(map->cellPath(plain), map->cellPath(bounded));
  EXPECT_LT(hvg::pathLength(map->cellPath(bounded)), hvg::pathLength(input) - 1.0);
}

TEST_F(SimplifierTimeLimit, FiredBeforeTheCallLeavesThePath) {
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  og::PathGeometric path = statePath(map, ss->getSpaceInformation(), input);
  EXPECT_FALSE(simplifier.hvgWithShortcuts(path, ob::plannerAlwaysTerminatingCondition()));
  EXPECT_TRUE(simplifier.getLastHvgStats().stopped);
  EXPECT_EQ(map->cellPath(path), input);
}

}  // namespace
