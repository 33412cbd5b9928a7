// HVG benchmark: per map class, mean time of A* alone and of HVG alone (1 and 2 threads) on the
// A* path, their ratio, the 2-thread speed-up and HVG length / A* length, all from one run.
// Usage: hvg_bench [--csv FILE] [--per-map N] [--big N] [--classes street,random10,...,big2000]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/path_validator.h"
#include "hvg/domain/random_map.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/astar.h"
#include "hvg/util/error.h"
#include "support/bench_support.h"

namespace {

namespace bench = hvg::bench;
using bench::median;
using bench::Query;

std::vector<Query> scenarioQueries(const std::string& scen, const hvg::Grid& grid, size_t count) {
  return bench::longestScenario(scen, grid, count);
}
std::vector<Query> randomQueries(const hvg::Grid& grid, size_t count, uint64_t seed) {
  return bench::farQueriesInBigComponent(grid, count, seed);
}
std::vector<std::string> listMaps(const std::string& dir, const std::string& prefix) {
  return bench::listMaps(dir, prefix);
}

struct MapCase {
  std::string name;
  std::function<hvg::Grid()> load;
  std::vector<Query> queries;  // empty: random far-apart queries are drawn
};

struct Row {
  std::string cls;
  size_t maps = 0;
  size_t queries = 0;
  size_t returnedInput = 0;
  double astarMs = 0, hvg1Ms = 0, hvg2Ms = 0;
  double astarCpuMs = 0, hvg1CpuMs = 0;  // thread CPU time (single-threaded runs only)
  double scanMs = 0, graphMs = 0, searchMs = 0;
  double lengthRatio = 0;  // sum of HVG / A* length
  double vertices = 0, tested = 0, kept = 0, pathPoints = 0;
  bool identical = true;
  bool valid = true;
  std::vector<double> astarSamples, hvg1Samples, hvg2Samples, gainSamples;  // per query, wall ms
};

void runClass(const std::string& cls, const std::vector<std::string>& mapFiles,
              const std::vector<std::pair<std::string, hvg::Grid>>& generated, size_t perMap,
              hvg::HvgEngine& one, hvg::HvgEngine& two, std::vector<Row>& rows) {
  Row row;
  row.cls = cls;
  auto runMap = [&](const std::string& label, const hvg::Grid& grid,
                    const std::vector<Query>& queries, size_t limit) {
    ++row.maps;
    hvg::AStar astar(grid);
    size_t done = 0;
    for (const Query& q : queries) {
      if (done == limit) break;
      hvg::SearchResult sr;
      const bench::Timing ta = bench::timed([&] { sr = astar.search(q.s, q.g); });
      const double aMs = ta.wallMs;
      const double aCpu = ta.cpuMs;
      if (!sr.found || sr.path.size() < 2) continue;
      const hvg::Path input = hvg::toPath(sr.path);
      hvg::HvgResult r1, r2;
      const bench::Timing t1 = bench::timed([&] { r1 = one.run(grid, input); });
      const double h1 = t1.wallMs;
      const double h1Cpu = t1.cpuMs;
      const double h2 = bench::timed([&] { r2 = two.run(grid, input); }).wallMs;
      if (r1.path.size() != r2.path.size() ||
          !std::equal(r1.path.begin(), r1.path.end(), r2.path.begin()))
        row.identical = false;
      if (!hvg::validatePath(grid, r1.path).valid()) {
        row.valid = false;
        std::cerr << label << ": invalid HVG output\n";
      }
      ++row.queries;
      ++done;
      row.astarMs += aMs;
      row.astarCpuMs += aCpu;
      row.hvg1CpuMs += h1Cpu;
      row.hvg1Ms += h1;
      row.hvg2Ms += h2;
      row.astarSamples.push_back(aMs);
      row.hvg1Samples.push_back(h1);
      row.hvg2Samples.push_back(h2);
      row.gainSamples.push_back(h1 / h2);
      row.scanMs += r1.stats.scanMicros / 1000;
      row.graphMs += r1.stats.graphMicros / 1000;
      row.searchMs += r1.stats.searchMicros / 1000;
      row.lengthRatio += r1.length / sr.length;
      row.vertices += static_cast<double>(r1.stats.graphVertices);
      row.tested += static_cast<double>(r1.stats.edgesTested);
      row.kept += static_cast<double>(r1.stats.edgesKept);
      row.pathPoints += static_cast<double>(input.size());
      row.returnedInput += r1.stats.returnedInput ? 1 : 0;
    }
  };
  for (const std::string& file : mapFiles) {
    const hvg::Grid grid = hvg::readMovingAiMap(file);
    runMap(file, grid, scenarioQueries(file + ".scen", grid, perMap), perMap);
  }
  // Twice as many random queries as needed: a few are cut off by the pinch rule (A* finds none).
  for (const auto& [label, grid] : generated)
    runMap(label, grid, randomQueries(grid, 2 * perMap, 7), perMap);
  if (row.queries) rows.push_back(row);
  std::cerr << "done " << cls << " (" << row.queries << " queries)\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string csv;
  size_t perMap = 4;
  size_t big = 4;
  std::string classes = "street,random10,random20,random30,random40,big2000,big4000";
  std::string mapsDir = HVG_SHARED_MAPS_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--csv")
      csv = next();
    else if (a == "--per-map")
      perMap = std::stoul(next());
    else if (a == "--big")
      big = std::stoul(next());
    else if (a == "--classes")
      classes = next();
    else if (a == "--maps")
      mapsDir = next();
    else {
      std::cerr << "usage: hvg_bench [--csv FILE] [--per-map N] [--big N] [--classes LIST] "
                   "[--maps DIR]\n";
      return a == "--help" ? 0 : 2;
    }
  }
  auto wants = [&](const std::string& c) {
    return ("," + classes + ",").find("," + c + ",") != std::string::npos;
  };

  hvg::HvgOptions o1;
  o1.threads = 1;
  hvg::HvgOptions o2;
  o2.threads = 2;
  hvg::HvgEngine one(o1);
  hvg::HvgEngine two(o2);
  std::vector<Row> rows;
  try {
    if (wants("street"))
      runClass("street512", listMaps(mapsDir + "/street/512", ""), {}, perMap, one, two, rows);
    for (int d : {10, 20, 30, 40})
      if (wants("random" + std::to_string(d)))
        runClass("random512-" + std::to_string(d),
                 listMaps(mapsDir + "/random", "random512-" + std::to_string(d) + "-"), {}, perMap,
                 one, two, rows);
    for (int size : {2000, 4000}) {
      if (!wants("big" + std::to_string(size))) continue;
      std::vector<std::pair<std::string, hvg::Grid>> gen;
      gen.emplace_back(hvg::randomMapName(size, 40, 0), hvg::randomMap(size, size, 0.40, 0));
      runClass("random" + std::to_string(size) + "-40", {}, gen, big, one, two, rows);
    }
  } catch (const hvg::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }

  std::printf("%-14s %4s %5s %9s %9s %9s %7s %7s %8s %8s %8s %7s %7s %9s %5s %s\n", "class", "maps",
              "query", "A*_ms", "hvg1_ms", "hvg2_ms", "hvg/A*", "2T_gain", "A*_cpu", "hvg1_cpu",
              "cpu_rat", "len/A*", "|V|", "tests", "fallb", "same/valid");
  std::ostringstream medians;  // medians over the queries of each class, printed after the means
  std::ostringstream out;
  out << "class,maps,queries,astar_ms,hvg1_ms,hvg2_ms,hvg1_over_astar,speedup_2t,astar_cpu_ms,"
         "hvg1_cpu_ms,hvg1_over_astar_cpu,length_ratio,scan_ms,graph_ms,search_ms,input_points,"
         "vertices,edges_tested,edges_kept,returned_input,identical,valid,median_astar_ms,"
         "median_hvg1_ms,median_hvg2_ms,median_speedup_2t\n";
  for (const Row& r : rows) {
    const double q = static_cast<double>(r.queries);
    std::printf(
        "%-14s %4zu %5zu %9.3f %9.3f %9.3f %7.3f %7.3f %8.3f %8.3f %8.4f %7.4f %7.1f %9.0f %5zu "
        "%s/%s\n",
        r.cls.c_str(), r.maps, r.queries, r.astarMs / q, r.hvg1Ms / q, r.hvg2Ms / q,
        r.hvg1Ms / r.astarMs, r.hvg1Ms / r.hvg2Ms, r.astarCpuMs / q, r.hvg1CpuMs / q,
        r.hvg1CpuMs / r.astarCpuMs, r.lengthRatio / q, r.vertices / q, r.tested / q,
        r.returnedInput, r.identical ? "yes" : "NO", r.valid ? "yes" : "NO");
    out << r.cls << ',' << r.maps << ',' << r.queries << ',' << r.astarMs / q << ',' << r.hvg1Ms / q
        << ',' << r.hvg2Ms / q << ',' << r.hvg1Ms / r.astarMs << ',' << r.hvg1Ms / r.hvg2Ms << ','
        << r.astarCpuMs / q << ',' << r.hvg1CpuMs / q << ',' << r.hvg1CpuMs / r.astarCpuMs << ','
        << r.lengthRatio / q << ',' << r.scanMs / q << ',' << r.graphMs / q << ',' << r.searchMs / q
        << ',' << r.pathPoints / q << ',' << r.vertices / q << ',' << r.tested / q << ','
        << r.kept / q << ',' << r.returnedInput << ',' << (r.identical ? 1 : 0) << ','
        << (r.valid ? 1 : 0) << ',' << median(r.astarSamples) << ',' << median(r.hvg1Samples) << ','
        << median(r.hvg2Samples) << ',' << median(r.gainSamples) << '\n';
    char line[256];
    std::snprintf(line, sizeof line, "%-14s %9.3f %9.3f %9.3f %9.3f %9.3f\n", r.cls.c_str(),
                  median(r.astarSamples), median(r.hvg1Samples), median(r.hvg2Samples),
                  median(r.hvg1Samples) / median(r.astarSamples), median(r.gainSamples));
    medians << line;
  }
  std::printf("\nmedians per query (wall ms)\n%-14s %9s %9s %9s %9s %9s\n%s", "class", "A*", "hvg1",
              "hvg2", "hvg1/A*", "2T_gain", medians.str().c_str());
  if (!csv.empty()) {
    std::ofstream f(csv);
    if (!f) {
      std::cerr << "cannot write " << csv << "\n";
      return 1;
    }
    for (const auto& [key, value] : bench::machineDescription())
      f << "# " << key << ": " << value << "\n";
    f << out.str();
  }
  bool ok = true;
  for (const Row& r : rows) ok = ok && r.identical && r.valid;
  return ok ? 0 : 1;
}
