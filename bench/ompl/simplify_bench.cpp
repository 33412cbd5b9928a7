/* Path simplification on the same sampling-based paths over the street 512 maps: HVG against OMPL's
   reduceVertices, shortcutPath and simplifyMax (mean x-y length and time, side by side), plus the
   GridHVG planner (A* + HVG) on the same queries for reference, and how often each simplifier
   moved the path to another homology class (bench::homologyChanged, docs/benchmarks.md).

   Usage: simplify_bench [queries per map = 5] [planner time limit in s = 1] [maps dir]
                         [CSV file, one row per path and method] [planners = rrtconnect]
   Planners: a comma-separated list of rrtconnect, rrtstar, prm (RRT* and PRM use the whole limit).
   Queries: the k-th of them is line (n - 1 - 37 k) of the map's .scen (long queries), start and
   goal at the centres of the scenario cells. The RNG is seeded once (ompl::RNG::setSeed(1)). */
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/io/movingai.h"
#include "hvg_ompl/GridHVG.h"
#include "hvg_ompl/GridMap.h"
#include "hvg_ompl/GridSetup.h"
#include "hvg_ompl/HVGPathSimplifier.h"
#include "support/bench_support.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Method
    {
        std::string name;
        std::function<void(og::PathGeometric &)> run;
        double length = 0.0;
        double micros = 0.0;
        int invalid = 0;
        int shortest = 0;  // times it gave the shortest path of all methods (within 1e-9)
        int changedClass = 0;
    };

    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        if (name == "rrtconnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "rrtstar")
            return std::make_shared<og::RRTstar>(si);
        if (name == "prm")
            return std::make_shared<og::PRM>(si);
        return nullptr;
    }
}  // namespace

int main(int argc, char **argv)
{
    const int queriesPerMap = argc > 1 ? std::stoi(argv[1]) : 5;
    const double timeLimit = argc > 2 ? std::stod(argv[2]) : 1.0;
    const std::string mapsDir = argc > 3 ? argv[3] : std::string(HVG_SHARED_MAPS_DIR);
    const std::string csvFile = argc > 4 ? argv[4] : std::string();
    std::vector<std::string> planners;
    {
        std::stringstream list(argc > 5 ? argv[5] : "rrtconnect");
        for (std::string p; std::getline(list, p, ',');)
            planners.push_back(p);
    }
    std::unique_ptr<hvg::bench::CsvWriter> csv;
    if (!csvFile.empty())
        csv = std::make_unique<hvg::bench::CsvWriter>(
            csvFile,
            std::vector<std::string>{"planner", "map", "query", "method", "length", "ms", "invalid", "changed_class",
                                     "planner_ms"},
            "simplify_bench on street/512, planner time limit " + std::to_string(timeLimit) + " s");
    const std::string streetDir = mapsDir + "/street/512";
    if (!std::filesystem::is_directory(streetDir))
    {
        std::fprintf(stderr, "simplify_bench: no folder %s\n", streetDir.c_str());
        return 1;
    }
    const std::vector<std::string> maps = hvg::bench::listMaps(streetDir);

    ompl::RNG::setSeed(1);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    using Clock = std::chrono::steady_clock;

    int status = 0;
    for (const std::string &plannerName : planners)
    {
        std::vector<Method> methods;
        og::PathSimplifierPtr simplifier;        // set per map
        og::HVGPathSimplifierPtr hvgSimplifier;  // set per map
        methods.push_back({"raw " + plannerName, [](og::PathGeometric &) {}});
        methods.push_back({"reduceVertices", [&](og::PathGeometric &p) { simplifier->reduceVertices(p); }});
        methods.push_back({"shortcutPath", [&](og::PathGeometric &p) { simplifier->shortcutPath(p); }});
        methods.push_back({"simplifyMax", [&](og::PathGeometric &p) { simplifier->simplifyMax(p); }});
        methods.push_back({"hvg", [&](og::PathGeometric &p) { hvgSimplifier->hvg(p); }});
        methods.push_back({"hvgWithShortcuts", [&](og::PathGeometric &p) { hvgSimplifier->hvgWithShortcuts(p); }});

        int solved = 0;
        int attempted = 0;
        double gridHvgLength = 0.0;
        double gridHvgMicros = 0.0;
        double rrtMicros = 0.0;
        int hvgLongerThanMax = 0;
        double statPoints = 0, statOrigins = 0, statVertices = 0, statTests = 0;
        double statScan = 0, statGraph = 0, statSearch = 0;
        for (const std::string &file : maps)
        {
            auto map = std::make_shared<ob::GridMap>(hvg::readMovingAiMap(file));
            const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
            auto ss = og::makeGridSimpleSetup(map);
            ob::PlannerPtr planner = makePlanner(plannerName, ss->getSpaceInformation());
            if (!planner)
            {
                std::fprintf(stderr, "simplify_bench: unknown planner '%s' (rrtconnect, rrtstar, prm)\n",
                             plannerName.c_str());
                return 2;
            }
            ss->setPlanner(planner);
            ss->setup();
            const std::vector<hvg::Point> holes = hvg::bench::holeMarkers(map->getGrid());
            const std::string mapName = std::filesystem::path(file).stem().string();
            simplifier = std::make_shared<og::PathSimplifier>(ss->getSpaceInformation());
            hvgSimplifier = std::make_shared<og::HVGPathSimplifier>(ss->getSpaceInformation());
            auto gridSs = og::makeGridSimpleSetup(map);
            auto gridHvg = std::make_shared<og::GridHVG>(gridSs->getSpaceInformation());
            gridSs->setPlanner(gridHvg);
            for (int k = 0; k < queriesPerMap; ++k)
            {
                const std::size_t index = queries.size() - 1 - static_cast<std::size_t>(37 * k) % queries.size();
                const hvg::ScenarioQuery &q = queries[index];
                ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
                map->setCellPoint(ss->getStateSpace().get(), start.get(), {q.startX + 0.5, q.startY + 0.5});
                map->setCellPoint(ss->getStateSpace().get(), goal.get(), {q.goalX + 0.5, q.goalY + 0.5});
                ss->clear();
                ss->setStartAndGoalStates(start, goal);
                ++attempted;
                const auto t0 = Clock::now();
                const bool ok = ss->solve(timeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
                const double plannerMicros = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
                rrtMicros += plannerMicros;
                if (!ok)
                    continue;
                ++solved;
                const og::PathGeometric raw = ss->getSolutionPath();
                const std::vector<hvg::Point> rawCells = map->cellPath(raw);
                std::vector<double> lengths;
                for (Method &m : methods)
                {
                    og::PathGeometric path = raw;
                    const double ms = hvg::bench::timed([&] { m.run(path); }).wallMs;
                    m.micros += 1000.0 * ms;
                    const double length = map->planarLength(path);
                    m.length += length;
                    lengths.push_back(length);
                    const std::vector<hvg::Point> cells = map->cellPath(path);
                    const bool invalid = !hvg::validatePath(map->getGrid(), cells).valid();
                    const bool changed = hvg::bench::homologyChanged(rawCells, cells, holes);
                    m.invalid += invalid ? 1 : 0;
                    m.changedClass += changed ? 1 : 0;
                    if (csv)
                        csv->row({plannerName, mapName, std::to_string(k), m.name, hvg::bench::CsvWriter::num(length),
                                  hvg::bench::CsvWriter::num(ms), invalid ? "1" : "0", changed ? "1" : "0",
                                  hvg::bench::CsvWriter::num(plannerMicros / 1000.0)});
                }
                {
                    // The engine's figures for hvg() on this path (re-run: lastStats() is per call).
                    og::PathGeometric path = raw;
                    hvgSimplifier->hvg(path);
                    const hvg::HvgStats &st = hvgSimplifier->lastStats();
                    statPoints += static_cast<double>(st.inputPoints);
                    statOrigins += static_cast<double>(st.scanOrigins);
                    statVertices += static_cast<double>(st.graphVertices);
                    statTests += static_cast<double>(st.edgesTested);
                    statScan += st.scanMicros;
                    statGraph += st.graphMicros;
                    statSearch += st.searchMicros;
                }
                const double best = *std::min_element(lengths.begin(), lengths.end());
                for (std::size_t i = 0; i < methods.size(); ++i)
                    methods[i].shortest += lengths[i] <= best + 1e-9 ? 1 : 0;
                if (lengths[4] > lengths[3] + 1e-9)
                    ++hvgLongerThanMax;

                gridSs->clear();
                gridSs->setStartAndGoalStates(start, goal);
                const auto t2 = Clock::now();
                if (gridSs->solve(60.0) == ob::PlannerStatus::EXACT_SOLUTION)
                {
                    gridHvgMicros += std::chrono::duration<double, std::micro>(Clock::now() - t2).count();
                    gridHvgLength += map->planarLength(gridSs->getSolutionPath());
                }
            }
        }
        if (solved == 0)
        {
            std::fprintf(stderr, "simplify_bench: %s solved no query\n", plannerName.c_str());
            status = 1;
            continue;
        }
        std::printf("street 512: %zu maps, %d queries, %d solved by %s (%.1f s limit, mean %.1f ms)\n", maps.size(),
                    attempted, solved, plannerName.c_str(), timeLimit, rrtMicros / attempted / 1000.0);
        std::printf("%-18s %14s %12s %14s %9s %8s %8s\n", "method", "mean length", "vs raw", "mean time ms", "shortest",
                    "invalid", "changed");
        const double rawLength = methods[0].length / solved;
        for (const Method &m : methods)
            std::printf("%-18s %14.3f %11.2f%% %14.3f %9d %8d %8d\n", m.name.c_str(), m.length / solved,
                        100.0 * (m.length / solved / rawLength - 1.0), m.micros / solved / 1000.0, m.shortest,
                        m.invalid, m.changedClass);
        std::printf("%-18s %14.3f %11.2f%% %14.3f   (planning from scratch, same queries)\n", "GridHVG (A*+HVG)",
                    gridHvgLength / solved, 100.0 * (gridHvgLength / solved / rawLength - 1.0),
                    gridHvgMicros / solved / 1000.0);
        std::printf(
            "hvg engine, means a path: %.1f input points, %.1f scan origins, %.1f graph vertices, %.1f "
            "line-of-sight tests; scan %.3f ms, graph %.3f ms, search %.3f ms\n",
            statPoints / solved, statOrigins / solved, statVertices / solved, statTests / solved,
            statScan / solved / 1000.0, statGraph / solved / 1000.0, statSearch / solved / 1000.0);
        std::printf(
            "hvg longer than simplifyMax on %d of %d paths (simplifyMax's shortcuts left the homotopy class)\n\n",
            hvgLongerThanMax, solved);
    }
    return status;
}
