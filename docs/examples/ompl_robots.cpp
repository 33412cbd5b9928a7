// A robot's frame, space and deadline (hvg::ompl): a map 5,000 km from its frame's origin, a
// planner and a simplifier given a time limit, and a car-like space refused.
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <string>

#include "hvg/io/movingai.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
  const char* file = argc > 1 ? argv[1] : "data/Berlin_0_256.map";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  // 1. A UTM-like frame: the map's corner at (5e6, 5e6) m, 0.05 m cells. The snap tolerance
  //    follows the frame (the spacing of doubles out there, in cells).
  const double x0 = 5e6, y0 = 5e6, r = 0.05;
  auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file), x0, y0, r);
  std::cout << "snap tolerance " << map->getSnapTolerance() << " cells\n";
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
  ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
  start[0] = x0 + 41 * r, start[1] = y0 + 156 * r;
  goal[0] = x0 + 252 * r, goal[1] = y0 + 233 * r;
  ss->setStartAndGoalStates(start, goal);

  // 2. GridHVG within 5 s; its planner data say whether the path was tautened (a Benchmark
  //    records the same properties with each run).
  auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  std::cout << "GridHVG " << map->planarLength(ss->getSolutionPath()) << " m (grid path "
            << planner->getLastGridLength() << " m), tautened "
            << data.properties["tautened BOOLEAN"] << ", stopped early "
            << data.properties["stopped early BOOLEAN"] << "\n";
  const bool planned = ss->getSolutionPath().check() && planner->getLastTautened();

  // 3. RRTConnect, then HVG given at most 1 s (as OMPL's simplify(path, ptc)).
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ss->clear();
  if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  og::PathGeometric& path = ss->getSolutionPath();
  const double raw = map->planarLength(path);
  og::HVGPathSimplifier simplifier(ss->getSpaceInformation());
  simplifier.hvg(path, ob::timedPlannerTerminationCondition(1.0));
  std::cout << "RRTConnect " << raw << " m -> hvg(path, 1 s) " << map->planarLength(path) << " m, "
            << (path.check() ? "valid" : "INVALID") << ", stopped early "
            << simplifier.getLastHvgStats().stopped << "\n";
  const bool tautened = path.check() && map->planarLength(path) <= raw;

  // 4. A car-like space: its motions are curves, which the grid's straight segments are not.
  auto car = std::make_shared<ob::DubinsStateSpace>(0.5);
  car->setBounds(map->makeSE2StateSpace()->as<ob::SE2StateSpace>()->getBounds());
  auto carInfo = std::make_shared<ob::SpaceInformation>(car);
  bool refused = false;
  try {
    ob::setGridValidity(carInfo, map);
  } catch (const ompl::Exception& e) {
    const std::string why = e.what();
    std::cout << why.substr(0, why.find(" (")) << "\n";
    refused = true;
  }
  return planned && tautened && refused ? 0 : 1;
}
