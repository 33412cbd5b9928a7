// A ROS map_server map, a disc robot of radius 0.15 m, and a map that changes (hvg::ompl).
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <string>

#include "hvg/domain/path_validator.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The solution, tautened, must keep the robot's clearance: valid on the inflated map.
static bool solvedWithClearance(og::SimpleSetup& ss, const ob::GridMapPtr& body) {
  if (ss.solve(2.0) != ob::PlannerStatus::EXACT_SOLUTION) return false;
  og::simplifySolutionWithHVG(ss);
  const og::PathGeometric& path = ss.getSolutionPath();
  std::cout << path.getStateCount() << " states, " << body->planarLength(path) << " m\n";
  return hvg::validatePath(body->getGrid(), body->cellPath(path)).valid();
}

int main(int argc, char** argv) {
  const std::string yaml = argc > 1 ? argv[1] : "data/floorplan.yaml";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  ob::GridMapPtr map;
  try {
    // The image's lower-left pixel is cell (0, 0) at the YAML's origin, y up (as ROS).
    map = ob::GridMap::fromRosMap(yaml);
  } catch (const hvg::Error& e)  // file:line: key: what was expected
  {
    std::cerr << e.what() << "\n";
    return 1;
  }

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
  if (!solvedWithClearance(*ss, body)) return 1;

  // The map changes: a pallet in front of a door (a world rectangle, metres). Edit the map,
  // inflate it again, give the planner's SpaceInformation the new map, and clear() the
  // planner, whose tree was checked against the old one.
  map->setBlockedWorldRect(-4.25, 0.45, -3.45, 1.05, true);
  body = map->inflated(0.15);
  ob::setGridValidity(ss->getSpaceInformation(), body);
  ss->clear();
  return solvedWithClearance(*ss, body) ? 0 : 1;
}
