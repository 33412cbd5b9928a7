// Mean time per query of A*, weighted A* (w = 3), JPS, Theta*, Lazy Theta* and ANYA on the street
// 512 maps and the random512-40-* maps of the shared benchmark folder (and the street maps scaled
// to 1024 in the folder HVG_BENCH_STREET1024, if set). Each benchmark is one pass
// over a fixed deterministic subset: every HVG_BENCH_STRIDE-th query (default 20) of every
// scenario, start and goal at the lattice vertex (x, y) of the scenario cell. Each search object
// first answers its map's first query untimed, which builds its per-map tables (the lattice
// tables, JPS's jump rays): their build time is reported per map beside the query times, which
// then exclude it. After the runs a CSV summary with the JPS / A* time ratio of this run goes to
// stdout.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "support/bench_support.h"

namespace {

namespace fs = std::filesystem;

struct MapQueries {
  hvg::Grid grid;
  std::vector<std::pair<hvg::Vertex, hvg::Vertex>> queries;
};

struct MapSet {
  std::string name;
  std::vector<MapQueries> maps;
  size_t queryCount() const {
    size_t n = 0;
    for (const MapQueries& m : maps) n += m.queries.size();
    return n;
  }
};

struct Totals {
  std::string set;
  std::string search;
  double seconds = 0.0;      // thread CPU time
  double wallSeconds = 0.0;  // wall-clock time
  size_t queries = 0;
  size_t expanded = 0;
  double length = 0.0;
  double tableMs = 0.0;  // building the per-map tables, all maps (wall-clock)
  size_t maps = 0;
};

MapSet loadSet(const std::string& name, const fs::path& folder, const std::string& prefix,
               size_t stride) {
  MapSet set{name, {}};
  for (const std::string& f : hvg::bench::listMaps(folder.string(), prefix)) {
    MapQueries m{hvg::readMovingAiMap(f), {}};
    for (const hvg::bench::Query& q : hvg::bench::strideScenario(f + ".scen", m.grid, stride))
      m.queries.push_back({q.s, q.g});
    set.maps.push_back(std::move(m));
  }
  return set;
}

void runPass(benchmark::State& state, const MapSet& set, const std::string& search, Totals& t) {
  // Search objects are built once per map outside the timed region (their memory is reused).
  std::vector<std::unique_ptr<hvg::GridSearch>> searches;
  double tableMs = 0.0;
  for (const MapQueries& m : set.maps) {
    searches.push_back(hvg::makeSearch(search, m.grid, 3.0));
    if (m.queries.empty()) continue;
    const auto& [s, g] = m.queries.front();
    tableMs += searches.back()->search(s, g).tableMicros / 1000.0;
  }
  for (auto _ : state) {
    t = Totals{set.name, search, 0.0, 0.0, 0, 0, 0.0, tableMs, set.maps.size()};
    for (size_t k = 0; k < set.maps.size(); ++k)
      for (const auto& [s, g] : set.maps[k].queries) {
        hvg::SearchResult r;
        const hvg::bench::Timing tm = hvg::bench::timed([&] { r = searches[k]->search(s, g); });
        benchmark::DoNotOptimize(r.length);
        t.seconds += tm.cpuMs / 1000.0;
        t.wallSeconds += tm.wallMs / 1000.0;
        ++t.queries;
        t.expanded += r.expanded;
        t.length += r.length;
      }
  }
  state.counters["queries"] = static_cast<double>(t.queries);
  state.counters["cpu_us_per_query"] = 1e6 * t.seconds / static_cast<double>(t.queries);
  state.counters["wall_us_per_query"] = 1e6 * t.wallSeconds / static_cast<double>(t.queries);
  state.counters["expanded_per_query"] =
      static_cast<double>(t.expanded) / static_cast<double>(t.queries);
  state.counters["table_ms_per_map"] = t.tableMs / static_cast<double>(t.maps);
}

}  // namespace

int main(int argc, char** argv) {
  size_t stride = 20;
  if (const char* env = std::getenv("HVG_BENCH_STRIDE")) stride = std::max(1, std::atoi(env));
  const fs::path maps = HVG_SHARED_MAPS_DIR;
  std::vector<MapSet> sets;
  sets.push_back(loadSet("street512", maps / "street" / "512", "", stride));
  sets.push_back(loadSet("random512-40", maps / "random", "random512-40-", stride));
  // The street maps scaled to 1024 (scripts/scale_maps.py ../shared/maps/street/512 DIR).
  if (const char* dir = std::getenv("HVG_BENCH_STREET1024"))
    sets.push_back(loadSet("street1024", dir, "", stride));
  sets.erase(
      std::remove_if(sets.begin(), sets.end(), [](const MapSet& s) { return s.maps.empty(); }),
      sets.end());
  if (sets.empty()) {
    std::fprintf(stderr, "search_bench: no maps under %s\n", maps.string().c_str());
    return 1;
  }
  const std::vector<std::string> searches = {"astar", "wastar",    "jps",
                                             "theta", "lazytheta", "anya"};
  std::vector<Totals> totals(sets.size() * searches.size());
  for (size_t i = 0; i < sets.size(); ++i)
    for (size_t j = 0; j < searches.size(); ++j) {
      Totals& t = totals[i * searches.size() + j];
      const MapSet& set = sets[i];
      const std::string search = searches[j];
      benchmark::RegisterBenchmark(
          (set.name + "/" + search).c_str(),
          [&set, search, &t](benchmark::State& state) { runPass(state, set, search, t); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  for (const auto& [key, value] : hvg::bench::machineDescription())
    std::printf("# %s: %s\n", key.c_str(), value.c_str());
  std::printf(
      "set,search,queries,stride,cpu_us_per_query,wall_us_per_query,expanded_per_query,"
      "mean_length,table_ms_per_map,cpu_time_ratio_vs_astar,speedup_over_astar\n");
  for (size_t i = 0; i < sets.size(); ++i) {
    const Totals& astar = totals[i * searches.size()];
    for (size_t j = 0; j < searches.size(); ++j) {
      const Totals& t = totals[i * searches.size() + j];
      if (t.queries == 0) continue;
      const double q = static_cast<double>(t.queries);
      std::printf("%s,%s,%zu,%zu,%.2f,%.2f,%.1f,%.4f,%.3f,%.4f,%.2f\n", t.set.c_str(),
                  t.search.c_str(), t.queries, stride, 1e6 * t.seconds / q, 1e6 * t.wallSeconds / q,
                  static_cast<double>(t.expanded) / q, t.length / q,
                  t.tableMs / static_cast<double>(t.maps),
                  astar.queries ? t.seconds / astar.seconds : 0.0,
                  astar.queries && t.seconds > 0 ? astar.seconds / t.seconds : 0.0);
    }
  }
  return 0;
}
