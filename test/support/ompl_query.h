// Queries for the OMPL plugin's tests: start and goal states placed at cell points of a GridMap.
#pragma once

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>

#include "hvg/geometry/point.h"
#include "hvg_ompl/GridMap.h"

namespace hvg::test {

/// Clears ss and sets its start and goal to the world states of the cell points s and g.
inline void setStartGoal(const ompl::base::GridMapPtr& map, ompl::geometric::SimpleSetup& ss,
                         Point s, Point g) {
  ompl::base::ScopedState<> start(ss.getStateSpace());
  ompl::base::ScopedState<> goal(ss.getStateSpace());
  map->setCellPoint(ss.getStateSpace().get(), start.get(), s);
  map->setCellPoint(ss.getStateSpace().get(), goal.get(), g);
  ss.clear();
  ss.setStartAndGoalStates(start, goal);
}

}  // namespace hvg::test
