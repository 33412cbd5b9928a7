// RRTConnect on a grid map, its path tautened by HVG; then the GridHVG planner (hvg::ompl).
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>

#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
  const char* file = argc > 1 ? argv[1] : "data/Berlin_0_256.map";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  ob::GridMapPtr map;
  try {
    map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file),
                                        /*x0=*/0.0, /*y0=*/0.0, /*metres per cell=*/1.0);
  } catch (const hvg::Error& e)  // a missing or malformed map: file:line: what was expected
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);  // or og::GRID_SPACE_SE2
  ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
  start[0] = 41.0;  // metres, in the map's world frame
  start[1] = 156.0;
  goal[0] = 252.0;
  goal[1] = 233.0;
  ss->setStartAndGoalStates(start, goal);

  // 1. Any OMPL planner, then HVG on its solution.
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  og::PathGeometric& path = ss->getSolutionPath();
  const double raw = map->planarLength(path);
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  simplifier.hvg(path);  // or og::simplifySolutionWithHVG(*ss)
  const double tautened = map->planarLength(path);
  std::cout << "RRTConnect " << raw << " m -> HVG " << tautened << " m, "
            << (path.check() ? "valid" : "INVALID") << "\n";

  // 2. The grid planner: JPS on the corner lattice, then HVG.
  auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  if (!planner->params().setParam("search", "jps")) return 1;
  ss->setPlanner(planner);
  if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  const double grid = map->planarLength(ss->getSolutionPath());
  std::cout << "GridHVG (JPS + HVG) " << grid << " m\n";
  return path.check() && tautened <= raw && ss->getSolutionPath().check() ? 0 : 1;
}
