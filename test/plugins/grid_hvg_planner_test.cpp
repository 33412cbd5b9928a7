// The GridHVG planner: its length equals the engine's A* + HVG on the same query; exact joins of
// off-lattice starts and goals; parameters, termination, planner data, Benchmark.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "support/test_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct Query {
  og::SimpleSetupPtr ss;
  std::shared_ptr<og::GridHVG> planner;
};

Query makeQuery(const ob::GridMapPtr& map, og::GridSpaceType type) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  Query q;
  q.ss = og::makeGridSimpleSetup(map, type);
  q.planner = std::make_shared<og::GridHVG>(q.ss->getSpaceInformation());
  q.ss->setPlanner(q.planner);
  return q;
}

void setStartGoal(const ob::GridMapPtr& map, const og::SimpleSetupPtr& ss, hvg::Point s,
                  hvg::Point g) {
  ob::ScopedState<> start(ss->getStateSpace());
  ob::ScopedState<> goal(ss->getStateSpace());
  const ob::StateSpace* space = ss->getStateSpace().get();
  if (space->getType() == ob::STATE_SPACE_SE2) {
    start->as<ob::SE2StateSpace::StateType>()->setYaw(1.0);
    goal->as<ob::SE2StateSpace::StateType>()->setYaw(-1.0);
  }
  map->setCellPoint(space, start.get(), s);
  map->setCellPoint(space, goal.get(), g);
  ss->clear();
  ss->setStartAndGoalStates(start, goal);
}

class PlannerOnMaps : public ::testing::TestWithParam<og::GridSpaceType> {};

INSTANTIATE_TEST_SUITE_P(Spaces, PlannerOnMaps,
                         ::testing::Values(og::GRID_SPACE_REAL_VECTOR_2, og::GRID_SPACE_SE2),
                         [](const ::testing::TestParamInfo<og::GridSpaceType>& param) {
                           return param.param == og::GRID_SPACE_SE2 ? std::string("SE2")
                                                                    : std::string("RealVector2");
                         });

TEST_P(PlannerOnMaps, LengthEqualsTheEnginesAStarPlusHvg) {
  if (!hvg::test::haveSharedMaps())
    GTEST_SKIP() << "no shared maps at " << hvg::test::sharedMapsDir();
  const std::vector<std::string> maps = {"street/256/Berlin_0_256.map", "maze/maze512-1-0.map",
                                         "random/random512-30-0.map"};
  int compared = 0;
  for (const std::string& name : maps) {
    const std::string file = hvg::test::sharedMapsDir() + "/" + name;
    auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file));
    const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
    Query q = makeQuery(map, GetParam());
    auto astar = hvg::makeSearch("astar", map->getGrid());
    hvg::HvgEngine engine;
    for (size_t k = 0; k < 6; ++k) {
      const hvg::ScenarioQuery& sq = queries[(k * 997 + queries.size() / 2) % queries.size()];
      const hvg::Vertex s{sq.startX, sq.startY};
      const hvg::Vertex g{sq.goalX, sq.goalY};
      setStartGoal(map, q.ss, hvg::toPoint(s), hvg::toPoint(g));
      ASSERT_EQ(q.ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION)
          << name << " line " << sq.line;
      const og::PathGeometric& path = q.ss->getSolutionPath();
      EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
      EXPECT_TRUE(path.check());

      const hvg::SearchResult r = astar->search(s, g);
      ASSERT_TRUE(r.found);
      const hvg::HvgResult expected = engine.run(map->getGrid(), r.path);
      EXPECT_NEAR(map->planarLength(path), expected.length, 1e-9) << name << " line " << sq.line;
      EXPECT_NEAR(q.planner->getLastGridLength(), r.length, 1e-9);
      EXPECT_LE(expected.length, r.length + 1e-9);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 18);
}

class PlannerHand : public ::testing::Test {
 protected:
  // The wall of cells x = 2..3, rows 1..4 (y = 0 first), up to the map's top border.
  ob::GridMapPtr map = std::make_shared<ob::GridMap>(
      hvg::gridFromRows({"........", "..@@....", "..@@....", "..@@....", "..@@...."}));
};

TEST_F(PlannerHand, OffLatticeStartAndGoalAreJoinedExactly) {
  for (const auto type : {og::GRID_SPACE_REAL_VECTOR_2, og::GRID_SPACE_SE2}) {
    Query q = makeQuery(map, type);
    const hvg::Point s{0.3, 4.7};
    const hvg::Point g{7.6, 4.2};
    setStartGoal(map, q.ss, s, g);
    ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric& path = q.ss->getSolutionPath();
    const std::vector<hvg::Point> points = map->cellPath(path);
    EXPECT_EQ(points.front(), s);
    EXPECT_EQ(points.back(), g);
    EXPECT_TRUE(hvg::validatePath(map->getGrid(), points).valid());
    // Taut under the wall, around its corners (2, 1) and (4, 1).
    EXPECT_NEAR(map->planarLength(path), hvg::distance(s, {2, 1}) + 2.0 + hvg::distance({4, 1}, g),
                1e-9);
    EXPECT_LE(map->planarLength(path), q.planner->getLastGridLength());
    const hvg::Vertex sv = q.planner->getLastStartVertex();
    EXPECT_TRUE((sv == hvg::Vertex{0, 5}) || (sv == hvg::Vertex{0, 4}) ||
                (sv == hvg::Vertex{1, 5}) || (sv == hvg::Vertex{1, 4}));
    if (type == og::GRID_SPACE_SE2) {
      EXPECT_EQ(path.getState(0)->as<ob::SE2StateSpace::StateType>()->getYaw(), 1.0);
      EXPECT_EQ(
          path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>()->getYaw(),
          -1.0);
    }
  }
}

TEST_F(PlannerHand, SearchesAndPostProcessingAreParameters) {
  Query q = makeQuery(map, og::GRID_SPACE_REAL_VECTOR_2);
  setStartGoal(map, q.ss, {0, 5}, {8, 5});
  ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const double taut = map->planarLength(q.ss->getSolutionPath());
  for (const char* search : {"jps", "wastar", "astar"}) {
    EXPECT_TRUE(q.planner->params().setParam("search", search));
    q.ss->getProblemDefinition()->clearSolutionPaths();
    q.planner->clear();
    ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION) << search;
    EXPECT_NEAR(map->planarLength(q.ss->getSolutionPath()), taut, 1e-9) << search;
  }
  EXPECT_TRUE(q.planner->params().setParam("weight", "2.5"));
  EXPECT_EQ(q.planner->getWeight(), 2.5);
  EXPECT_TRUE(q.planner->params().setParam("threads", "2"));
  EXPECT_TRUE(q.planner->params().setParam("post_process", "0"));
  EXPECT_FALSE(q.planner->getPostProcess());
  q.ss->getProblemDefinition()->clearSolutionPaths();
  q.planner->clear();
  ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& grid = q.ss->getSolutionPath();
  EXPECT_NEAR(map->planarLength(grid), q.planner->getLastGridLength(), 1e-12);
  EXPECT_GT(map->planarLength(grid), taut + 0.1);
  for (const hvg::Point& p : map->cellPath(grid)) EXPECT_TRUE(hvg::isLattice(p));

  EXPECT_THROW(q.planner->setSearch("bogus"), ompl::Exception);
  EXPECT_THROW(q.planner->setWeight(0.5), ompl::Exception);
  EXPECT_EQ(q.planner->getName(), "GridHVG");
}

TEST_F(PlannerHand, BadParameterValuesReturnFalseAndChangeNothing) {
  Query q = makeQuery(map, og::GRID_SPACE_REAL_VECTOR_2);
  ompl::base::ParamSet& params = q.planner->params();
  // Every name of the registry is accepted, under the parameter and the setter alike.
  for (const std::string& name : hvg::searchNames()) {
    EXPECT_TRUE(params.setParam("search", name)) << name;
    EXPECT_EQ(q.planner->getSearch(), name);
  }
  EXPECT_TRUE(params.setParam("search", "jps"));
  for (const char* bad : {"bogus", "", "JPS", "jps "}) {
    EXPECT_FALSE(params.setParam("search", bad)) << bad;
    EXPECT_EQ(q.planner->getSearch(), "jps");
  }
  EXPECT_TRUE(params.setParam("weight", "2"));
  for (const char* bad : {"0.5", "-3", "nan", "inf", "abc", "", "2x", " 2"}) {
    EXPECT_FALSE(params.setParam("weight", bad)) << bad;
    EXPECT_EQ(q.planner->getWeight(), 2.0);
  }
  EXPECT_TRUE(params.setParam("threads", "0"));  // one per hardware thread
  EXPECT_TRUE(params.setParam("threads", "1024"));
  EXPECT_TRUE(params.setParam("threads", "2"));
  for (const char* bad : {"-1", "1025", "4294967295", "99999999999", "1.5", "two", ""}) {
    EXPECT_FALSE(params.setParam("threads", bad)) << bad;
    EXPECT_EQ(q.planner->getThreads(), 2u);
  }
  EXPECT_THROW(q.planner->setThreads(4000000000u), ompl::Exception);
  // The range suggestion is the range the check accepts.
  EXPECT_EQ(params["threads"].getRangeSuggestion(),
            "0:1:" + std::to_string(ob::GridMap::MAX_THREADS));
  for (const char* bad : {"2", "yes", "", "HVGPLUS", "hvgplus "})
    EXPECT_FALSE(params.setParam("post_process", bad)) << bad;
  EXPECT_TRUE(q.planner->getPostProcess());
  EXPECT_FALSE(q.planner->getHvgPlus());
  EXPECT_TRUE(params.setParam("post_process", "hvgplus"));
  EXPECT_TRUE(q.planner->getPostProcess());
  EXPECT_TRUE(q.planner->getHvgPlus());
  std::string post;
  EXPECT_TRUE(params.getParam("post_process", post));
  EXPECT_EQ(post, "hvgplus");
  EXPECT_FALSE(params.setParam("post_process", "bogus"));
  EXPECT_TRUE(q.planner->getHvgPlus());
  EXPECT_TRUE(params.setParam("post_process", "1"));  // plain HVG again
  EXPECT_FALSE(q.planner->getHvgPlus());
  EXPECT_TRUE(params.setParam("post_process", "false"));
  EXPECT_FALSE(q.planner->getPostProcess());
  std::string value;
  EXPECT_TRUE(params.getParam("threads", value));
  EXPECT_EQ(value, "2");
  // The rejected values left a planner that solves.
  setStartGoal(map, q.ss, {0, 5}, {8, 5});
  EXPECT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

// post_process = hvgplus: below an island the grid path's class (JPS) is the long one on this
// map; hvgplus returns the optimum (ANYA's length), plain HVG stays in the long class.
TEST(PlannerPlus, PostProcessHvgPlusLeavesTheGridPathsClass) {
  auto map = std::make_shared<ob::GridMap>(
      hvg::gridFromRows({"..........", "..........", "...@@@@...", "...@@@@...", "...@@@@...",
                         "...@@@@...", "..........", ".........."}));
  const hvg::Vertex s{0, 3}, g{10, 5};
  auto anya = hvg::makeSearch("anya", map->getGrid());
  const double optimum = anya->search(s, g).length;
  double lengths[2];
  for (int plus = 0; plus < 2; ++plus) {
    Query q = makeQuery(map, og::GRID_SPACE_REAL_VECTOR_2);
    ASSERT_TRUE(q.planner->params().setParam("post_process", plus ? "hvgplus" : "true"));
    ASSERT_TRUE(q.planner->params().setParam("search", "astar"));
    setStartGoal(map, q.ss, hvg::toPoint(s), hvg::toPoint(g));
    ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric& path = q.ss->getSolutionPath();
    EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(path)).valid());
    lengths[plus] = map->planarLength(path);
    EXPECT_GE(lengths[plus], optimum - 1e-9);
  }
  EXPECT_LE(lengths[1], lengths[0] + 1e-9);
  EXPECT_NEAR(lengths[1], optimum, 1e-9);
}

TEST_F(PlannerHand, AGridEditedInPlaceGetsANewSearch) {
  // A wall from the bottom border to the top one: start and goal are apart.
  auto walled = std::make_shared<ob::GridMap>(
      hvg::gridFromRows({"..@@....", "..@@....", "..@@....", "..@@....", "..@@...."}));
  for (const char* search : {"astar", "jps", "anya"}) {
    Query q = makeQuery(walled, og::GRID_SPACE_REAL_VECTOR_2);
    ASSERT_TRUE(q.planner->params().setParam("search", search));
    setStartGoal(walled, q.ss, {0.5, 0.5}, {7.5, 0.5});
    EXPECT_EQ(q.ss->solve(1.0), ob::PlannerStatus::ABORT) << search;
    // Open a gap in the wall, in place (GridMap hands out its grid; the edit bumps revision()).
    auto& grid = const_cast<hvg::Grid&>(walled->getGrid());
    const uint64_t revision = grid.revision();
    grid.setBlockedRect(2, 4, 3, 4, false);
    ASSERT_GT(grid.revision(), revision);
    q.ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION) << search;
    const std::vector<hvg::Point> points = walled->cellPath(q.ss->getSolutionPath());
    EXPECT_TRUE(hvg::validatePath(grid, points).valid());
    // Close it again: the planner must see the wall again.
    grid.setBlockedRect(2, 4, 3, 4, true);
    q.ss->getProblemDefinition()->clearSolutionPaths();
    EXPECT_EQ(q.ss->solve(1.0), ob::PlannerStatus::ABORT) << search;
  }
}

TEST_F(PlannerHand, ErrorsThatPrintPositionsNameTheFrame) {
  // The start is inside a blocked cell of a map whose origin and resolution are not the
  // identity: the message gives the cell units and the world frame in metres.
  auto placed = std::make_shared<ob::GridMap>(hvg::gridFromRows({"..@.", "...."}), 10.0, 20.0, 0.5);
  auto space = placed->makeRealVectorStateSpace();
  og::SimpleSetup loose(space);
  loose.setStateValidityChecker([](const ob::State*) { return true; });
  loose.setPlanner(std::make_shared<og::GridHVG>(loose.getSpaceInformation(), placed));
  ob::ScopedState<> a(space), b(space);
  a[0] = 11.25, a[1] = 20.25, b[0] = 10.25, b[1] = 20.25;  // cell point (2.5, 0.5): blocked
  loose.setStartAndGoalStates(a, b);
  ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
  struct Capture : ompl::msg::OutputHandler {
    std::string text;
    void log(const std::string& t, ompl::msg::LogLevel, const char*, int) override { text += t; }
  };
  auto capture = std::make_shared<Capture>();
  ompl::msg::useOutputHandler(capture.get());
  const ob::PlannerStatus status = loose.solve(1.0);
  ompl::msg::restorePreviousOutputHandler();
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
  EXPECT_NE(capture->text.find("(2.5, 0.5) in cell units"), std::string::npos) << capture->text;
  EXPECT_NE(capture->text.find("(11.25, 20.25) m in the world frame"), std::string::npos)
      << capture->text;
}

TEST_F(PlannerHand, PlannerDataHoldsTheSolution) {
  Query q = makeQuery(map, og::GRID_SPACE_REAL_VECTOR_2);
  setStartGoal(map, q.ss, {0.5, 4.5}, {7.5, 4.5});
  ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(q.ss->getSpaceInformation());
  q.ss->getPlannerData(data);
  const unsigned n = q.ss->getSolutionPath().getStateCount();
  EXPECT_EQ(data.numVertices(), n);
  EXPECT_EQ(data.numEdges(), n - 1);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST_F(PlannerHand, HonoursTerminationAndReportsFailures) {
  Query q = makeQuery(map, og::GRID_SPACE_REAL_VECTOR_2);
  setStartGoal(map, q.ss, {0.5, 4.5}, {7.5, 4.5});
  q.ss->setup();
  EXPECT_EQ(q.planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(q.ss->getProblemDefinition()->hasSolution());

  // An enclosed goal: the search proves there is no path.
  auto closed = std::make_shared<ob::GridMap>(hvg::gridFromRows({"..@@@.", "..@.@.", "..@@@."}));
  Query c = makeQuery(closed, og::GRID_SPACE_REAL_VECTOR_2);
  setStartGoal(closed, c.ss, {0.5, 0.5}, {3.5, 1.5});
  EXPECT_EQ(c.ss->solve(1.0), ob::PlannerStatus::ABORT);
  EXPECT_FALSE(c.ss->getProblemDefinition()->hasSolution());
  // An invalid start.
  setStartGoal(closed, c.ss, {2.5, 0.5}, {0.5, 0.5});
  EXPECT_EQ(c.ss->solve(1.0), ob::PlannerStatus::INVALID_START);

  // A SpaceInformation whose own checker accepts everything: the planner still refuses a start
  // that touches no free cell of its map, and a goal far outside it.
  auto space = closed->makeRealVectorStateSpace();
  space->as<ob::RealVectorStateSpace>()->setBounds(-1e9, 1e9);
  og::SimpleSetup loose(space);
  loose.setStateValidityChecker([](const ob::State*) { return true; });
  auto planner = std::make_shared<og::GridHVG>(loose.getSpaceInformation(), closed);
  loose.setPlanner(planner);
  ob::ScopedState<> a(space), b(space);
  a[0] = 2.5, a[1] = 0.5, b[0] = 0.5, b[1] = 0.5;
  loose.setStartAndGoalStates(a, b);
  EXPECT_EQ(loose.solve(1.0), ob::PlannerStatus::INVALID_START);
  a[0] = 0.5, b[0] = 5e8;
  loose.setStartAndGoalStates(a, b);
  EXPECT_EQ(loose.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
  // Without a map at all, setup says so.
  og::SimpleSetup none(space);
  none.setStateValidityChecker([](const ob::State*) { return true; });
  none.setPlanner(std::make_shared<og::GridHVG>(none.getSpaceInformation()));
  none.setStartAndGoalStates(a, b);
  EXPECT_THROW(none.setup(), ompl::Exception);
}

TEST_F(PlannerHand, JoinsAtAPinchStayInTheirWedge) {
  // Vertex (1, 1) is a pinch between blocked cells (0, 0) and (1, 1).
  auto pinch = std::make_shared<ob::GridMap>(hvg::gridFromRows({"@...", ".@..", "....", "...."}));
  Query q = makeQuery(pinch, og::GRID_SPACE_REAL_VECTOR_2);
  for (const hvg::Point s : {hvg::Point{0.7, 1.2}, hvg::Point{1.0, 1.0}}) {
    for (const hvg::Point g : {hvg::Point{0.5, 1.5}, hvg::Point{1.5, 0.5}, hvg::Point{3.5, 3.5}}) {
      setStartGoal(pinch, q.ss, s, g);
      ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
      const std::vector<hvg::Point> points = pinch->cellPath(q.ss->getSolutionPath());
      EXPECT_TRUE(hvg::validatePath(pinch->getGrid(), points).valid());
      EXPECT_EQ(points.front(), s);
      EXPECT_EQ(points.back(), g);
    }
  }
  // From the pinch vertex itself into either wedge: one straight segment.
  for (const hvg::Point g : {hvg::Point{1.5, 0.5}, hvg::Point{0.5, 1.5}}) {
    setStartGoal(pinch, q.ss, {1, 1}, g);
    ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(pinch->planarLength(q.ss->getSolutionPath()), std::sqrt(0.5), 1e-12);
  }
  // From one wedge to the other the path goes round a blocked cell.
  setStartGoal(pinch, q.ss, {0.5, 1.5}, {1.5, 0.5});
  ASSERT_EQ(q.ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(pinch->planarLength(q.ss->getSolutionPath()), 2.0);
}

TEST(PlannerBenchmark, RunsBesideRrtConnectAndWritesALog) {
  ompl::RNG::setSeed(3);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // Three staggered walls: a connected maze of long corridors.
  hvg::Grid grid(64, 64);
  for (int y = 0; y < 48; ++y) {
    grid.setBlocked(16, y, true);
    grid.setBlocked(48, y, true);
    grid.setBlocked(32, 63 - y, true);
  }
  auto map = std::make_shared<ob::GridMap>(grid);
  auto ss = og::makeGridSimpleSetup(map);
  setStartGoal(map, ss, {0.5, 0.5}, {63.5, 63.5});
  ompl::tools::Benchmark benchmark(*ss, "plugin test");
  benchmark.addPlanner(std::make_shared<og::GridHVG>(ss->getSpaceInformation()));
  benchmark.addPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ompl::tools::Benchmark::Request request(1.0, 1024.0, 2);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  benchmark.benchmark(request);
  const std::string file =
      (std::filesystem::temp_directory_path() / "hvg_plugin_benchmark_test.log").string();
  ASSERT_TRUE(benchmark.saveResultsToFile(file.c_str()));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("geometric_GridHVG"), std::string::npos);
  EXPECT_NE(text.str().find("geometric_RRTConnect"), std::string::npos);
  const auto& experiment = benchmark.getRecordedExperimentData();
  ASSERT_EQ(experiment.planners.size(), 2u);
  ASSERT_EQ(experiment.planners[0].runs.size(), 2u);
  EXPECT_EQ(experiment.planners[0].runs[0].at("solved BOOLEAN"), "1");
  std::filesystem::remove(file);
}

}  // namespace
