// The paper's competitors under the same rules, in one run: mean time per query and mean excess
// length over ANYA (the optimum) of A*, A* + greedy, A* + string pulling, Theta*, Lazy Theta*,
// ANYA, A* + HVG and JPS + HVG, on the street 512 maps and random512-{10,20,30,40}-*.
//
// Usage: baselines_bench [queries per map (default 24)] [maps folder]
//        baselines_bench --random SIZE DENSITY_PERCENT QUERIES   (one generated map, as in the
//        paper's 6000 x 6000 runs: randomMap(SIZE, SIZE, DENSITY/100, seed 0); each query joins a
//        free lattice point in the leftmost eighth to one in the rightmost eighth, drawn with a
//        fixed seed, unreachable pairs skipped)
// Queries: per map, that many spread evenly over its scenario (index (n - 1) * k / (q - 1), so the
// longest, last query is included); start and goal are the cells' top-left lattice vertices.
// Post-processing times include the A* search that feeds them. HVG runs with one thread. Times are
// thread CPU times (bench/support).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hvg/domain/random_map.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/post/greedy.h"
#include "hvg/post/string_pull.h"
#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "hvg/search/jps.h"
#include "hvg/search/theta_star.h"
#include "support/bench_support.h"

namespace fs = std::filesystem;
using namespace hvg;

namespace {

constexpr int kMethods = 8;
const char* kNames[kMethods] = {"A*",         "A*+greedy", "A*+stringpull", "Theta*",
                                "LazyTheta*", "ANYA",      "A*+HVG",        "JPS+HVG"};

struct Tally {
  size_t queries = 0;
  double seconds[kMethods] = {};
  double excess[kMethods] = {};
  size_t optimal[kMethods] = {};
  size_t shorterThanAnya[kMethods] = {};
  void add(const Tally& o) {
    queries += o.queries;
    for (int m = 0; m < kMethods; ++m) {
      seconds[m] += o.seconds[m];
      excess[m] += o.excess[m];
      optimal[m] += o.optimal[m];
      shorterThanAnya[m] += o.shorterThanAnya[m];
    }
  }
};

// Thread CPU time in seconds (HVG runs on this thread): what a query costs whatever else runs.
template <class F>
double timed(F&& f) {
  return bench::timed(std::forward<F>(f)).cpuMs / 1000.0;
}

void printMachine() {
  for (const auto& [key, value] : bench::machineDescription())
    std::printf("# %s: %s\n", key.c_str(), value.c_str());
}

void print(const std::string& group, const Tally& t) {
  std::printf("\n%s: %zu queries with a path\n", group.c_str(), t.queries);
  std::printf("  %-14s %12s %16s %10s\n", "method", "cpu ms/query", "excess over ANYA", "optimal");
  const double n = static_cast<double>(std::max<size_t>(t.queries, 1));
  for (int m = 0; m < kMethods; ++m)
    std::printf("  %-14s %12.3f %15.4f%% %9.1f%%%s\n", kNames[m], t.seconds[m] * 1e3 / n,
                100.0 * t.excess[m] / n, 100.0 * static_cast<double>(t.optimal[m]) / n,
                t.shorterThanAnya[m] ? "  (SHORTER THAN ANYA on some queries!)" : "");
}

// The methods on one grid, with their memory reused across queries.
struct Methods {
  Methods(const Grid& g, HvgEngine& e)
      : grid(g), astar(g), jps(g), theta(g), lazy(g), anya(g), engine(e) {}
  const Grid& grid;
  AStar astar;
  JumpPointSearch jps;
  ThetaStar theta;
  LazyThetaStar lazy;
  Anya anya;
  HvgEngine& engine;
};

// Runs every method on s -> g and adds it to t; false if A* finds no path.
bool runQuery(Methods& m, const Vertex& s, const Vertex& g, Tally& t) {
  double len[kMethods] = {};
  double sec[kMethods] = {};
  SearchResult a;
  sec[0] = timed([&] { a = m.astar.search(s, g); });
  if (!a.found) return false;
  len[0] = a.length;
  const Path in = toPath(a.path);
  sec[1] = sec[0] + timed([&] { len[1] = pathLength(greedySmooth(m.grid, in)); });
  sec[2] = sec[0] + timed([&] { len[2] = pathLength(stringPull(m.grid, in)); });
  sec[3] = timed([&] { len[3] = m.theta.search(s, g).length; });
  sec[4] = timed([&] { len[4] = m.lazy.search(s, g).length; });
  sec[5] = timed([&] { len[5] = m.anya.search(s, g).length; });
  sec[6] = sec[0] + timed([&] { len[6] = m.engine.run(m.grid, a.path).length; });
  sec[7] = timed([&] { len[7] = m.engine.run(m.grid, m.jps.search(s, g).path).length; });
  ++t.queries;
  for (int k = 0; k < kMethods; ++k) {
    t.seconds[k] += sec[k];
    if (len[5] > 0) t.excess[k] += len[k] / len[5] - 1.0;
    if (len[k] <= len[5] + 1e-9) ++t.optimal[k];
    if (len[k] < len[5] - 1e-9) ++t.shorterThanAnya[k];
  }
  return true;
}

// One generated map, far-apart queries (see the usage above).
int runRandom(int size, int density, size_t queries, HvgEngine& engine) {
  const Grid grid = randomMap(size, size, density / 100.0, 0);
  Methods m(grid, engine);
  Tally t;
  bench::EdgePairs pairs(grid);
  Vertex s, g;
  size_t draws = 0;
  while (t.queries < queries && draws++ < 64 * queries && pairs.next(&s, &g))
    if (runQuery(m, s, g, t)) std::fprintf(stderr, "query %zu of %zu done\n", t.queries, queries);
  print(randomMapName(size, density, 0), t);
  return t.queries == queries ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--random") {
    if (argc != 5) {
      std::fprintf(stderr, "usage: baselines_bench --random SIZE DENSITY_PERCENT QUERIES\n");
      return 2;
    }
    HvgOptions options;
    options.threads = 1;
    HvgEngine engine(options);
    printMachine();
    std::printf("baselines_bench: random map, 1 HVG thread\n");
    return runRandom(std::atoi(argv[2]), std::atoi(argv[3]),
                     static_cast<size_t>(std::atoi(argv[4])), engine);
  }
  const size_t perMap = argc > 1 ? static_cast<size_t>(std::max(2, std::atoi(argv[1]))) : 24;
  const fs::path root = argc > 2 ? fs::path(argv[2]) : fs::path(HVG_SHARED_MAPS_DIR);
  std::vector<std::pair<std::string, fs::path>> maps;  // (group, file)
  for (const char* sub : {"street/512", "random"}) {
    const fs::path dir = root / sub;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".map") continue;
      std::string group = "street512";
      const std::string name = e.path().filename().string();
      if (std::string(sub) == "random") {
        if (name.rfind("random512-", 0) != 0) continue;
        group = name.substr(0, name.find('-', 10));  // random512-<density>
      }
      maps.emplace_back(group, e.path());
    }
  }
  std::sort(maps.begin(), maps.end());
  if (maps.empty()) {
    std::fprintf(stderr, "no maps under %s\n", root.string().c_str());
    return 1;
  }
  printMachine();
  std::printf("baselines_bench: %zu maps, %zu queries per map (evenly spread), 1 HVG thread\n",
              maps.size(), perMap);

  HvgOptions options;
  options.threads = 1;
  HvgEngine engine(options);
  std::map<std::string, Tally> groups;
  for (const auto& [group, file] : maps) {
    const Grid grid = readMovingAiMap(file.string());
    const std::vector<ScenarioQuery> scen = readScenario(file.string() + ".scen");
    Methods m(grid, engine);
    Tally& t = groups[group];
    const size_t n = scen.size();
    for (size_t k = 0; k < std::min(perMap, n); ++k) {
      const ScenarioQuery& q = scen[n <= perMap ? k : (n - 1) * k / (perMap - 1)];
      runQuery(m, {q.startX, q.startY}, {q.goalX, q.goalY}, t);
    }
    std::fprintf(stderr, "%s done\n", file.filename().string().c_str());
  }
  Tally all;
  for (const auto& [group, t] : groups) {
    print(group, t);
    all.add(t);
  }
  print("all", all);
  return 0;
}
