// Robot maps through the OMPL plugin: a map_server map.yaml + PGM puts known cells at known world
// points; map edits are seen by the validity checker, the motion validator, RRTConnect + hvg() and
// GridHVG; and on inflated maps (metres) every RRTConnect, RRTConnect + hvg() and GridHVG path
// keeps distance >= R from every obstacle of the original map, checked exactly
// (test/support/clearance.h). HVG_ROBOT_STREET=N runs N queries per street map and radius (0.5, 1,
// 2, 3 cells) on every shared street map (256 and 512) and prints the violation counts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hvg/domain/inflate.h"
#include "hvg/domain/path_validator.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/io/ros_map.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/GridValidityChecker.h"
#include "hvg_ompl/HVGPathSimplifier.h"
#include "support/clearance.h"
#include "support/ompl_query.h"
#include "support/test_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace {

class RobotMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ompl::RNG::setSeed(14);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hvg_robot_map_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream((dir_ / name).string(), std::ios::binary) << bytes;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

// 6 x 4 PGM, top row first; three black pixels, the rest white.
std::string roomPgm() {
  std::string bytes = "P5\n6 4\n255\n";
  const int black[3][2] = {{0, 3}, {5, 0}, {2, 1}};  // (column, image row)
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 6; ++col) {
      bool isBlack = false;
      for (const auto& b : black) isBlack = isBlack || (b[0] == col && b[1] == row);
      bytes += static_cast<char>(isBlack ? 0 : 254);
    }
  return bytes;
}

const char* kRoomYaml =
    "image: room.pgm\n"
    "resolution: 0.05\n"
    "origin: [-2.0, 1.5, 0.0]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

bool validAt(const ob::SpaceInformationPtr& si, const ob::GridMapPtr& map, double x, double y) {
  ob::ScopedState<> s(si->getStateSpace());
  (void)map;
  s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
  s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
  return si->isValid(s.get());
}

TEST_F(RobotMap, RosMapPlacesKnownCellsAtKnownWorldPoints) {
  write("room.pgm", roomPgm());
  const std::string yaml = write("room.yaml", kRoomYaml);
  hvg::RosMapInfo info;
  const ob::GridMapPtr map = ob::GridMap::fromRosMap(yaml, {}, &info);
  EXPECT_EQ(info.image, "room.pgm");
  EXPECT_EQ(info.freeThresh, 0.196);
  EXPECT_EQ(map->getOriginX(), -2.0);
  EXPECT_EQ(map->getOriginY(), 1.5);
  EXPECT_EQ(map->getResolution(), 0.05);
  auto ss = og::makeGridSimpleSetup(map);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  // Black pixel (column, image row) -> cell (column, 3 - row) -> world centre
  // origin + (cell + 0.5) * 0.05.
  struct Known {
    int col, row, cx, cy;
    double wx, wy;
  };
  const Known known[3] = {
      {0, 3, 0, 0, -1.975, 1.525}, {5, 0, 5, 3, -1.725, 1.675}, {2, 1, 2, 2, -1.875, 1.625}};
  for (const Known& k : known) {
    EXPECT_TRUE(map->getGrid().blocked(k.cx, k.cy)) << k.cx << "," << k.cy;
    double wx = 0;
    double wy = 0;
    map->toWorld({k.cx + 0.5, k.cy + 0.5}, wx, wy);
    EXPECT_NEAR(wx, k.wx, 1e-12);
    EXPECT_NEAR(wy, k.wy, 1e-12);
    std::cout << "[ world    ] pixel (" << k.col << ", row " << k.row << ") -> cell (" << k.cx
              << ", " << k.cy << ") -> centre (" << wx << ", " << wy << ") m\n";
    EXPECT_FALSE(validAt(si, map, k.wx, k.wy));
    const hvg::Point back = map->toCell(k.wx, k.wy);
    EXPECT_NEAR(back.x, k.cx + 0.5, 1e-9);
    EXPECT_NEAR(back.y, k.cy + 0.5, 1e-9);
  }
  EXPECT_EQ(map->getGrid().freeCount(), 21u);
  EXPECT_TRUE(validAt(si, map, -1.925, 1.525));  // cell (1, 0), white
  EXPECT_FALSE(validAt(si, map, -2.01, 1.525));  // outside the map
  // The mirror of a y-down reading: the same image read top row first, at the same origin,
  // has a free cell where the robot's map has a wall.
  const auto mirrored = std::make_shared<ob::GridMap>(
      hvg::readImageMap((dir_ / "room.pgm").string()), -2.0, 1.5, 0.05);
  EXPECT_FALSE(mirrored->getGrid().blocked(0, 0));
  // fromImage with the ROS row order gives the ROS grid; the top-first order gives the mirror.
  const auto up = ob::GridMap::fromImage((dir_ / "room.pgm").string(),
                                         hvg::ImageRowOrder::kBottomRowIsY0, -2.0, 1.5, 0.05);
  EXPECT_EQ(up->getGrid().toString(), map->getGrid().toString());
  const auto down = ob::GridMap::fromImage((dir_ / "room.pgm").string(),
                                           hvg::ImageRowOrder::kTopRowIsY0, -2.0, 1.5, 0.05);
  EXPECT_EQ(down->getGrid().toString(), mirrored->getGrid().toString());
  // A rotated map is refused.
  write("rot.yaml", std::string(kRoomYaml).replace(std::string(kRoomYaml).find("0.0]"), 4, "0.3]"));
  EXPECT_THROW(ob::GridMap::fromRosMap((dir_ / "rot.yaml").string()), hvg::ParseError);
}

using hvg::test::setStartGoal;

TEST_F(RobotMap, EditsAreSeenByTheCheckersAndThePlanners) {
  auto map = std::make_shared<ob::GridMap>(hvg::Grid(20, 20), 10.0, 20.0, 0.5);
  auto rrt = og::makeGridSimpleSetup(map);
  rrt->setPlanner(std::make_shared<og::RRTConnect>(rrt->getSpaceInformation()));
  auto grid = og::makeGridSimpleSetup(map);
  auto gridHvg = std::make_shared<og::GridHVG>(grid->getSpaceInformation());
  grid->setPlanner(gridHvg);
  og::HVGPathSimplifier simplifier(rrt->getSpaceInformation());
  const ob::SpaceInformationPtr si = rrt->getSpaceInformation();

  // Before the edit: the straight line.
  setStartGoal(map, *grid, {1, 10}, {19, 10});
  ASSERT_EQ(grid->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(map->planarLength(grid->getSolutionPath()), 18 * 0.5, 1e-9);
  setStartGoal(map, *rrt, {1, 10}, {19, 10});
  ASSERT_EQ(rrt->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric before = rrt->getSolutionPath();

  // A door closes: a wall at x = 10 with one gap at the top (cells y = 0..18).
  const uint64_t revision = map->getRevision();
  map->setBlockedRect(10, 0, 10, 18, true);
  EXPECT_EQ(map->getRevision(), revision + 19);
  EXPECT_FALSE(validAt(si, map, 10.0 + 10.5 * 0.5, 20.0 + 5.5 * 0.5));
  EXPECT_TRUE(validAt(si, map, 10.0 + 10.5 * 0.5, 20.0 + 19.5 * 0.5));
  EXPECT_FALSE(before.check());  // the motion validator sees the wall

  // The planners' trees and the problem definitions' solutions were checked on the old map:
  // clear() them (SimpleSetup::clear keeps the start and goal).
  rrt->clear();
  grid->clear();
  ASSERT_EQ(rrt->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  og::PathGeometric after = rrt->getSolutionPath();
  EXPECT_TRUE(after.check());
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(after)).valid());
  ASSERT_TRUE(simplifier.hvg(after));
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(after)).valid());
  EXPECT_TRUE(after.check());
  // Over the wall's top corners (10, 19) and (11, 19), in cells, then metres.
  const double around = (std::hypot(9.0, 9.0) + 1.0 + std::hypot(8.0, 9.0)) * 0.5;
  EXPECT_NEAR(map->planarLength(after), around, 1e-9);

  {
    // A GridHVG made after the edit, as the reference for the one that planned before it.
    auto fresh = og::makeGridSimpleSetup(map);
    fresh->setPlanner(std::make_shared<og::GridHVG>(fresh->getSpaceInformation()));
    setStartGoal(map, *fresh, {1, 10}, {19, 10});
    ASSERT_EQ(fresh->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(map->planarLength(fresh->getSolutionPath()), around, 1e-9);
  }
  // The GridHVG that planned before the edit must see it too: its grid search and HVG engine are
  // reused across solves (and clear()), so they must notice the grid's revision.
  ASSERT_EQ(grid->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric viaGrid = grid->getSolutionPath();
  EXPECT_TRUE(hvg::validatePath(map->getGrid(), map->cellPath(viaGrid)).valid())
      << "GridHVG planned on the map before the edit";
  EXPECT_NEAR(map->planarLength(viaGrid), around, 1e-9);

  // The door opens again (a world rectangle in metres: cells x = 10, y = 0..18).
  EXPECT_EQ(map->setBlockedWorldRect(15.1, 20.0, 15.4, 29.5, false), 19u);
  EXPECT_EQ(map->getGrid().freeCount(), 400u);
  grid->clear();
  ASSERT_EQ(grid->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(map->planarLength(grid->getSolutionPath()), 18 * 0.5, 1e-9)
      << "GridHVG planned on the map before the second edit";
  EXPECT_EQ(map->setBlockedWorldRect(0.0, 0.0, 1.0, 1.0, true), 0u);  // misses the map
  EXPECT_THROW(map->setBlockedRect(-1, 0, 3, 3, true), hvg::Error);
}

struct ClearanceCounts {
  int rrt = 0;  // RRTConnect paths checked
  int rrtHvg = 0;
  int gridHvg = 0;
  int violations = 0;
  int unsolved = 0;
  std::string firstViolation;
};

// Queries between random lattice points of the inflated map that GridHVG connects; each GridHVG,
// RRTConnect and RRTConnect + hvg() path is checked against the original map at rCells.
void checkQueries(const ob::GridMapPtr& original, const ob::GridMapPtr& inflated, double rCells,
                  int queries, uint64_t seed, ClearanceCounts& out) {
  std::mt19937_64 rng(seed);
  auto grid = og::makeGridSimpleSetup(inflated);
  grid->setPlanner(std::make_shared<og::GridHVG>(grid->getSpaceInformation()));
  auto rrt = og::makeGridSimpleSetup(inflated);
  rrt->setPlanner(std::make_shared<og::RRTConnect>(rrt->getSpaceInformation()));
  og::HVGPathSimplifier simplifier(rrt->getSpaceInformation());
  const auto check = [&](const og::PathGeometric& path, const char* what) {
    const hvg::test::ClearanceCheck c =
        hvg::test::checkClearance(original->getGrid(), inflated->cellPath(path), rCells);
    if (!c.ok && out.violations++ == 0) out.firstViolation = std::string(what) + ": " + c.why;
  };
  if (inflated->getGrid().freeCount() == 0) return;
  for (int q = 0; q < queries; ++q) {
    bool connected = false;
    hvg::Vertex s;
    hvg::Vertex g;
    for (int attempt = 0; attempt < 20 && !connected; ++attempt) {
      s = hvg::test::randomVertexTouchingFree(inflated->getGrid(), rng);
      g = hvg::test::randomVertexTouchingFree(inflated->getGrid(), rng);
      if (s == g) continue;
      setStartGoal(inflated, *grid, hvg::toPoint(s), hvg::toPoint(g));
      connected = grid->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (!connected) {
      ++out.unsolved;
      continue;
    }
    check(grid->getSolutionPath(), "GridHVG");
    ++out.gridHvg;
    setStartGoal(inflated, *rrt, hvg::toPoint(s), hvg::toPoint(g));
    if (rrt->solve(2.0) != ob::PlannerStatus::EXACT_SOLUTION) {
      ++out.unsolved;
      continue;
    }
    og::PathGeometric path = rrt->getSolutionPath();
    check(path, "RRTConnect");
    ++out.rrt;
    simplifier.hvg(path);
    check(path, "RRTConnect + hvg()");
    ++out.rrtHvg;
  }
}

TEST_F(RobotMap, InflatedMapInMetresKeepsClearanceForEveryPlanner) {
  // A 0.05 m map with its origin off zero; radii 0.07 m (1.4 cells) and 0.1 m (2 cells).
  const hvg::Grid g = hvg::test::randomGrid(60, 50, 0.05, 1414);
  const auto original = std::make_shared<ob::GridMap>(g, 1.0, -2.0, 0.05);
  ClearanceCounts counts;
  for (const double radius : {0.07, 0.1}) {
    const ob::GridMapPtr inflated = original->inflated(radius);
    EXPECT_EQ(inflated->getOriginX(), 1.0);
    EXPECT_EQ(inflated->getResolution(), 0.05);
    EXPECT_EQ(inflated->getGrid().toString(),
              hvg::inflateGrid(g, hvg::radiusInCells(radius, 0.05)).toString());
    EXPECT_LT(inflated->getGrid().freeCount(), g.freeCount());
    checkQueries(original, inflated, radius / 0.05, 6, 7, counts);  // unrounded R
  }
  EXPECT_EQ(counts.violations, 0) << counts.firstViolation;
  EXPECT_GE(counts.gridHvg, 8);
  EXPECT_GE(counts.rrtHvg, 8);
  EXPECT_THROW(original->inflated(-0.1), ompl::Exception);
  // Without inflation, the same planners do pass closer than R: the check has teeth here.
  ClearanceCounts bare;
  checkQueries(original, original, 0.1 / 0.05, 6, 7, bare);
  EXPECT_GT(bare.violations, 0);
}

TEST_F(RobotMap, StreetMapsKeepClearance) {
  if (!hvg::test::haveSharedMaps())
    GTEST_SKIP() << "no shared maps at " << hvg::test::sharedMapsDir();
  const char* env = std::getenv("HVG_ROBOT_STREET");
  const int perRadius = env ? std::atoi(env) : 0;
  std::vector<std::string> maps;
  std::vector<double> radii;
  if (perRadius > 0) {
    for (const char* size : {"/street/256", "/street/512"})
      for (const auto& e : fs::directory_iterator(hvg::test::sharedMapsDir() + size))
        if (e.path().extension() == ".map") maps.push_back(e.path().string());
    std::sort(maps.begin(), maps.end());
    radii = {0.5, 1.0, 2.0, 3.0};
  } else {
    maps = {hvg::test::sharedMapsDir() + "/street/256/Berlin_0_256.map"};
    radii = {1.0};
  }
  const int queries = perRadius > 0 ? perRadius : 3;
  for (const double r : radii) {
    ClearanceCounts counts;
    for (const std::string& file : maps) {
      const auto original = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file));
      checkQueries(original, original->inflated(r), r, queries, 99, counts);
    }
    std::cout << "[ street   ] radius " << r << " cells, " << maps.size() << " maps: " << counts.rrt
              << " RRTConnect, " << counts.rrtHvg << " RRTConnect + hvg(), " << counts.gridHvg
              << " GridHVG paths checked, " << counts.violations << " violations, "
              << counts.unsolved << " unsolved\n";
    EXPECT_EQ(counts.violations, 0) << counts.firstViolation;
    EXPECT_GT(counts.gridHvg, 0);
  }
}

// The scenario of docs/examples/robot_maps.cpp (docs/ompl.md, "Robot maps"), checked with the
// exact clearance distance on the original map.
TEST_F(RobotMap, FloorplanWithPalletKeepsClearance) {
  const std::string dataDir = HVG_DATA_DIR;
  // A map_server map: the image's lower-left pixel is cell (0, 0) at the YAML's origin, y up.
  ob::GridMapPtr map = ob::GridMap::fromRosMap(dataDir + "/floorplan.yaml");

  // A disc robot of radius 0.15 m plans on the inflated map (same origin and resolution).
  ob::GridMapPtr body = map->inflated(0.15);
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(body);
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
  start[0] = -4.7;  // metres
  start[1] = 1.75;
  goal[0] = 4.7;
  goal[1] = -3.25;
  ss->setStartAndGoalStates(start, goal);
  if (ss->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION)
    og::simplifySolutionWithHVG(*ss);  // >= 0.15 m from every wall of map
  ASSERT_TRUE(ss->haveExactSolutionPath());
  const og::PathGeometric first = ss->getSolutionPath();
  const hvg::test::ClearanceCheck c1 =
      hvg::test::checkClearance(map->getGrid(), map->cellPath(first), 3.0);
  EXPECT_TRUE(c1.ok) << c1.why;
  EXPECT_EQ(body->getGrid().freeCount(), 18528u);  // as the CLI's docs example

  // The map changes: a pallet in front of a door (a world rectangle, metres). Edit the map,
  // inflate it again and give the planner's SpaceInformation the new map; clear() the planner,
  // whose tree was checked against the old one.
  map->setBlockedWorldRect(-4.25, 0.45, -3.45, 1.05, true);
  body = map->inflated(0.15);
  ob::setGridValidity(ss->getSpaceInformation(), body);
  ss->clear();
  if (ss->solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION) og::simplifySolutionWithHVG(*ss);
  ASSERT_TRUE(ss->haveExactSolutionPath());
  EXPECT_EQ(body->getGrid().freeCount(), 18276u);  // as the CLI's --block 15,84,30,95
  const og::PathGeometric second = ss->getSolutionPath();
  const hvg::test::ClearanceCheck c2 =
      hvg::test::checkClearance(map->getGrid(), map->cellPath(second), 3.0);
  EXPECT_TRUE(c2.ok) << c2.why;
  EXPECT_TRUE(hvg::validatePath(body->getGrid(), body->cellPath(second)).valid());
  EXPECT_GT(map->planarLength(second), map->planarLength(first));
  std::cout << "[ docs     ] " << map->planarLength(first) << " m, with the pallet "
            << map->planarLength(second) << " m\n";
}

}  // namespace
