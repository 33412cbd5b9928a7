// Many queries with OMPL on every core: one SimpleSetup (and so one GridHVG planner, one
// validity checker, one motion validator) per thread, all on one shared GridMap (hvg::ompl).
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridSetup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Query k, k + threads, k + 2 threads, ... on this thread's own SimpleSetup; lengths[i] in metres.
void planShare(const ob::GridMapPtr& map, const std::vector<hvg::ScenarioQuery>& queries,
               unsigned k, unsigned threads, std::vector<double>& lengths) {
  og::SimpleSetupPtr ss = og::makeGridSimpleSetup(map);
  auto planner = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
  planner->params().setParam("search", "jps");
  ss->setPlanner(planner);
  ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
  for (size_t i = k; i < queries.size(); i += threads) {
    start[0] = queries[i].startX;  // the map's world frame: 1 m per cell, origin at (0, 0)
    start[1] = queries[i].startY;
    goal[0] = queries[i].goalX;
    goal[1] = queries[i].goalY;
    ss->clear();
    ss->setStartAndGoalStates(start, goal);
    const bool solved = ss->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION;
    lengths[i] = solved ? map->planarLength(ss->getSolutionPath()) : -1.0;
  }
}

std::vector<double> planAll(const ob::GridMapPtr& map,
                            const std::vector<hvg::ScenarioQuery>& queries, unsigned threads) {
  std::vector<double> lengths(queries.size());
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < threads; ++k)
    pool.emplace_back(planShare, std::cref(map), std::cref(queries), k, threads, std::ref(lengths));
  for (std::thread& t : pool) t.join();
  return lengths;
}

int main(int argc, char** argv) try {
  const std::string file = argc > 1 ? argv[1] : "data/Berlin_0_256.map";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file), 0.0, 0.0, 1.0);
  std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
  queries.resize(200);
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  const std::vector<double> one = planAll(map, queries, 1);
  const std::vector<double> many = planAll(map, queries, cores);
  size_t solved = 0;
  for (double l : many) solved += l >= 0.0;
  std::cout << solved << " of " << queries.size() << " queries solved on " << cores << " threads, "
            << (many == one ? "the same lengths as on one thread" : "DIFFERENT") << "\n";
  return many == one && solved == queries.size() ? 0 : 1;
} catch (const hvg::Error& e) {  // a missing or malformed map or scenario
  std::cerr << e.what() << "\n";
  return 1;
}
