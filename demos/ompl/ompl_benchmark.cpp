/* ompl::tools::Benchmark on one MovingAI map: the GridHVG planner (A* and JPS) beside RRTConnect
   and RRT*, all with the grid's exact validity checker and motion validator. Writes an OMPL
   benchmark log that ompl_benchmark_statistics (Debian package ompl-demos) turns into a database.

   Each run also records, through the Benchmark's post-run event, the x-y length of the solution
   after HVGPathSimplifier::hvg() ("hvg solution length REAL") and its time ("hvg time REAL"):
   Benchmark simplifies solutions with OMPL's own simplifier before that event, so this is HVG
   applied to OMPL's simplified path.

   Usage: ompl_benchmark [map = street/512/Berlin_0_512.map] [runs = 10] [time limit s = 2]
                         [log = ompl_benchmark.log] [scenario query index = last]
   The map is a path, or relative to the shared maps folder. Start and goal are the centres of the
   scenario query's cells. */
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    std::string mapFile = argc > 1 ? argv[1] : "street/512/Berlin_0_512.map";
    const unsigned runs = argc > 2 ? static_cast<unsigned>(std::stoul(argv[2])) : 10;
    const double timeLimit = argc > 3 ? std::stod(argv[3]) : 2.0;
    const std::string logFile = argc > 4 ? argv[4] : "ompl_benchmark.log";
    if (!std::filesystem::exists(mapFile))
        mapFile = std::string(HVG_SHARED_MAPS_DIR) + "/" + mapFile;
    try
    {
        auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(mapFile));
        const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(mapFile + ".scen");
        hvg::checkScenario(queries, map->getGrid(), mapFile + ".scen");
        if (queries.empty())
            throw hvg::Error(mapFile + ".scen has no query");
        const std::size_t index = argc > 5 ? std::stoul(argv[5]) : queries.size() - 1;
        if (index >= queries.size())
            throw hvg::Error("query index " + std::to_string(index) + " out of range (the scenario has " +
                             std::to_string(queries.size()) + ")");
        const hvg::ScenarioQuery &q = queries[index];

        ompl::RNG::setSeed(1);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        auto ss = og::makeGridSimpleSetup(map);
        ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
        map->setCellPoint(ss->getStateSpace().get(), start.get(), {q.startX + 0.5, q.startY + 0.5});
        map->setCellPoint(ss->getStateSpace().get(), goal.get(), {q.goalX + 0.5, q.goalY + 0.5});
        ss->setStartAndGoalStates(start, goal);
        ss->setup();

        ompl::tools::Benchmark benchmark(*ss, "hvg on " + std::filesystem::path(mapFile).filename().string());
        benchmark.addExperimentParameter("query_line", "INTEGER", std::to_string(q.line));
        auto gridAstar = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
        auto gridJps = std::make_shared<og::GridHVG>(ss->getSpaceInformation());
        gridJps->setSearch("jps");
        gridJps->setName("GridHVG_jps");
        benchmark.addPlanner(gridAstar);
        benchmark.addPlanner(gridJps);
        benchmark.addPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
        benchmark.addPlanner(std::make_shared<og::RRTstar>(ss->getSpaceInformation()));

        og::HVGPathSimplifier hvgSimplifier(ss->getSpaceInformation());
        benchmark.setPostRunEvent(
            [&](const ob::PlannerPtr &, ompl::tools::Benchmark::RunProperties &run)
            {
                const ob::ProblemDefinitionPtr &pdef = ss->getProblemDefinition();
                if (!pdef->hasExactSolution())
                    return;
                og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
                const auto t0 = std::chrono::steady_clock::now();
                hvgSimplifier.hvg(path);
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                run["hvg solution length REAL"] = std::to_string(map->planarLength(path));
                run["hvg time REAL"] = std::to_string(seconds);
            });

        ompl::tools::Benchmark::Request request(timeLimit, 4096.0, runs);
        request.displayProgress = false;
        request.saveConsoleOutput = false;
        benchmark.benchmark(request);
        if (!benchmark.saveResultsToFile(logFile.c_str()))
            throw hvg::Error("cannot write " + logFile);

        // A summary on stdout.
        const auto &experiment = benchmark.getRecordedExperimentData();
        std::printf("%s, query line %d, %u runs of %.1f s; log: %s\n", mapFile.c_str(), q.line, runs, timeLimit,
                    logFile.c_str());
        std::printf("%-22s %7s %12s %12s %12s %10s\n", "planner", "solved", "length", "simplified", "hvg", "time s");
        for (const auto &planner : experiment.planners)
        {
            int solved = 0;
            double length = 0.0, simplified = 0.0, hvgLength = 0.0, time = 0.0;
            for (const auto &run : planner.runs)
            {
                time += std::stod(run.at("time REAL"));
                if (run.count("solved BOOLEAN") == 0 || run.at("solved BOOLEAN") != "1" ||
                    run.count("hvg solution length REAL") == 0)
                    continue;
                ++solved;
                length += std::stod(run.at("solution length REAL"));
                simplified += std::stod(run.at("simplified solution length REAL"));
                hvgLength += std::stod(run.at("hvg solution length REAL"));
            }
            const double n = solved > 0 ? solved : 1;
            std::printf("%-22s %4d/%-2zu %12.3f %12.3f %12.3f %10.4f\n", planner.name.c_str(), solved,
                        planner.runs.size(), length / n, simplified / n, hvgLength / n,
                        time / static_cast<double>(planner.runs.size()));
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_benchmark: %s\n", e.what());
        return 1;
    }
    return 0;
}
