// Where HVG's graph phase spends its work, per map (docs/algorithm.md, "Where the time goes"):
// |V_HVG|, states expanded, candidate vertices looked at, line-of-sight tests and their blocked
// share, for HVG on a search's paths; and the same graph search re-run with the bound set to the
// length it found (an oracle no real run has), to show how much of the work a perfect upper bound
// would save. One thread, engine created once per map.
// Usage: hvg_structure_bench [--planner jps|astar] [--every N] [--csv FILE] [MAP.map ...]
//   default maps: every street/512 map and random512-10-0, random512-40-0 of HVG_SHARED_MAPS_DIR.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "hvg_internal.h"
#include "support/bench_support.h"

namespace {

namespace d = hvg::detail;

struct Totals {
  size_t queries = 0;
  double origins = 0, vertices = 0, expanded = 0, candidates = 0, hidden = 0, tests = 0, kept = 0,
         oracleTests = 0;
  double hvgMicros = 0, scanMicros = 0, graphMicros = 0, searchMicros = 0, oracleMicros = 0;
};

// The engine's graph search alone (no validation, no fallback) with the given bound.
d::GraphSearch graphSearch(const hvg::Grid& grid, const hvg::Path& path, double bound,
                           size_t shadowThreshold) {
  const d::PathCrossings crossings = d::pathCrossings(path);
  const std::vector<hvg::Vertex> corners = d::pathCorners(grid, crossings);
  const std::vector<d::ScanOrigin> origins = d::scanOrigins(crossings);
  const std::vector<hvg::ScanStop> stops = d::runScans(grid, origins, nullptr, SIZE_MAX);
  const d::CornerFamilies families = d::cornerFamilies(grid, origins, stops, corners);
  const std::vector<d::GraphVertex> vertices =
      d::graphVertices(grid, path.front(), path.back(), corners, families);
  return d::searchGraph(grid, vertices, bound, nullptr, SIZE_MAX, shadowThreshold);
}

std::vector<std::string> defaultMaps() {
  const std::string root = HVG_SHARED_MAPS_DIR;
  std::vector<std::string> maps = hvg::bench::listMaps(root + "/street/512");
  for (const char* m : {"random512-10-0.map", "random512-40-0.map"})
    for (const std::string& f : hvg::bench::listMaps(root + "/random", m)) maps.push_back(f);
  return maps;
}

}  // namespace

int main(int argc, char** argv) {
  std::string planner = "jps";
  std::string csvFile;
  size_t every = 10;
  std::vector<std::string> maps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "hvg_structure_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--planner") {
      planner = value();
    } else if (a == "--every") {
      every = static_cast<size_t>(std::max(1, std::stoi(value())));
    } else if (a == "--csv") {
      csvFile = value();
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "hvg_structure_bench: unknown option %s (--planner, --every, --csv)\n",
                   a.c_str());
      return 2;
    } else {
      maps.push_back(a);
    }
  }
  if (maps.empty()) maps = defaultMaps();
  if (maps.empty()) {
    std::fprintf(stderr, "hvg_structure_bench: no maps given and none under %s\n",
                 HVG_SHARED_MAPS_DIR);
    return 2;
  }
  std::unique_ptr<hvg::bench::CsvWriter> csv;
  if (!csvFile.empty())
    csv = std::make_unique<hvg::bench::CsvWriter>(
        csvFile, std::vector<std::string>{"map", "queries", "scan_origins", "vertices", "expanded",
                                          "candidates", "tests", "kept", "oracle_tests", "hvg_us",
                                          "scan_us", "graph_us", "search_us", "oracle_us"});
  std::printf("%-22s %7s %8s %7s %8s %10s %8s %8s %7s %8s %8s %8s %8s %8s %9s %9s\n", "map",
              "queries", "origins", "|V|", "expanded", "candidates", "hidden", "tests", "tests/V",
              "blocked", "oracle", "hvg us", "scan us", "graph us", "search us", "oracle us");
  try {
    for (const std::string& file : maps) {
      const hvg::Grid grid = hvg::readMovingAiMap(file);
      const std::vector<hvg::ScenarioQuery> queries = hvg::readScenario(file + ".scen");
      std::unique_ptr<hvg::GridSearch> search = hvg::makeSearch(planner, grid);
      hvg::HvgOptions options;
      options.threads = 1;
      hvg::HvgEngine engine(options);
      Totals t;
      for (size_t qi = 0; qi < queries.size(); qi += every) {
        const hvg::ScenarioQuery& q = queries[qi];
        const hvg::SearchResult found = search->search({q.startX, q.startY}, {q.goalX, q.goalY});
        if (!found.found || found.path.size() < 2) continue;
        const hvg::Path path = hvg::toPath(found.path);
        const hvg::HvgResult r = engine.run(grid, path);
        const double inputBound = r.inputLength * (1.0 + 1e-9) + 1e-9;
        const double oracleBound = r.length * (1.0 + 1e-9) + 1e-9;
        d::GraphSearch plain, oracle;
        const double plainMs = hvg::bench::timed([&] {
                                 plain =
                                     graphSearch(grid, path, inputBound, options.shadowThreshold);
                               }).cpuMs;
        const double oracleMs = hvg::bench::timed([&] {
                                  oracle =
                                      graphSearch(grid, path, oracleBound, options.shadowThreshold);
                                }).cpuMs;
        if (plain.edgesTested != r.stats.edgesTested || !oracle.found)
          throw hvg::Error(file + " query line " + std::to_string(q.line) +
                           ": the re-run graph search disagrees with the engine");
        ++t.queries;
        t.origins += static_cast<double>(r.stats.scanOrigins);
        t.vertices += static_cast<double>(r.stats.graphVertices);
        t.expanded += static_cast<double>(r.stats.expanded);
        t.candidates += static_cast<double>(r.stats.candidates);
        t.hidden += static_cast<double>(r.stats.edgesHidden);
        t.tests += static_cast<double>(r.stats.edgesTested);
        t.kept += static_cast<double>(r.stats.edgesKept);
        t.oracleTests += static_cast<double>(oracle.edgesTested);
        t.hvgMicros += r.stats.totalMicros;
        t.scanMicros += r.stats.scanMicros;
        t.graphMicros += r.stats.graphMicros + r.stats.searchMicros;
        t.searchMicros += 1000.0 * plainMs;
        t.oracleMicros += 1000.0 * oracleMs;
      }
      if (t.queries == 0) continue;
      const double n = static_cast<double>(t.queries);
      const std::string name = std::filesystem::path(file).stem().string();
      std::printf(
          "%-22s %7zu %8.1f %7.1f %8.1f %10.0f %8.0f %8.0f %7.1f %7.1f%% %8.0f %8.1f %8.1f %8.1f "
          "%9.1f %9.1f\n",
          name.c_str(), t.queries, t.origins / n, t.vertices / n, t.expanded / n, t.candidates / n,
          t.hidden / n, t.tests / n, t.tests / t.vertices, 100.0 * (1.0 - t.kept / t.tests),
          t.oracleTests / n, t.hvgMicros / n, t.scanMicros / n, t.graphMicros / n,
          t.searchMicros / n, t.oracleMicros / n);
      std::fflush(stdout);
      if (csv)
        csv->row(
            {name, std::to_string(t.queries), hvg::bench::CsvWriter::num(t.origins / n),
             hvg::bench::CsvWriter::num(t.vertices / n), hvg::bench::CsvWriter::num(t.expanded / n),
             hvg::bench::CsvWriter::num(t.candidates / n), hvg::bench::CsvWriter::num(t.tests / n),
             hvg::bench::CsvWriter::num(t.kept / n), hvg::bench::CsvWriter::num(t.oracleTests / n),
             hvg::bench::CsvWriter::num(t.hvgMicros / n),
             hvg::bench::CsvWriter::num(t.scanMicros / n),
             hvg::bench::CsvWriter::num(t.graphMicros / n),
             hvg::bench::CsvWriter::num(t.searchMicros / n),
             hvg::bench::CsvWriter::num(t.oracleMicros / n)});
    }
  } catch (const hvg::Error& e) {
    std::fprintf(stderr, "hvg_structure_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
