// The baselines on the shared MovingAI maps: every output is valid and ANYA is never longer than
// A*, Theta*, Lazy Theta*, A* + greedy, A* + string pulling or A* + HVG (to 1e-9); the three
// post-processors are never longer than their input and HVG never falls back to it. By default a
// fixed subset of queries per map (kDefaultPerMap, spread evenly over the scenario, the last query
// included); HVG_FULL=1 runs every query of every map. HVG_MAPS_FILTER=<substring> restricts the
// maps. Query points are the scenario cells' top-left corners, the lattice vertex (x, y).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/post/greedy.h"
#include "hvg/post/string_pull.h"
#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "hvg/search/theta_star.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;
constexpr size_t kDefaultPerMap = 8;

std::vector<fs::path> sharedMaps() {
  std::vector<fs::path> maps;
  const char* filter = std::getenv("HVG_MAPS_FILTER");
  for (const auto& e : fs::recursive_directory_iterator(test::sharedMapsDir())) {
    if (!e.is_regular_file() || e.path().extension() != ".map") continue;
    if (!fs::exists(e.path().string() + ".scen")) continue;
    if (filter && e.path().string().find(filter) == std::string::npos) continue;
    maps.push_back(e.path());
  }
  std::sort(maps.begin(), maps.end());
  return maps;
}

std::vector<size_t> chosen(size_t count, bool full) {
  std::vector<size_t> idx;
  if (full || count <= kDefaultPerMap) {
    for (size_t i = 0; i < count; ++i) idx.push_back(i);
    return idx;
  }
  for (size_t k = 0; k < kDefaultPerMap; ++k) idx.push_back((count - 1) * k / (kDefaultPerMap - 1));
  return idx;
}

TEST(BaselinesSharedMaps, AnyaIsNeverLongerAndEveryPathIsValid) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const bool full = std::getenv("HVG_FULL") != nullptr;
  const std::vector<fs::path> maps = sharedMaps();
  ASSERT_FALSE(maps.empty());
  const char* names[] = {"astar",     "theta", "lazytheta", "astar+greedy", "astar+stringpull",
                         "astar+hvg", "anya"};
  constexpr int kMethods = 7;
  constexpr int kAnya = kMethods - 1;
  HvgOptions hvgOptions;
  hvgOptions.threads = 1;
  HvgEngine hvgEngine(hvgOptions);
  size_t hvgFallbacks = 0;
  double seconds[kMethods] = {};
  double excess[kMethods] = {};  // summed relative excess over ANYA
  size_t queries = 0, found = 0, equalToAnya[kMethods] = {};
  bool wanted[kMethods];
  const char* only = std::getenv("HVG_METHODS");
  for (int m = 0; m < kMethods; ++m) {
    const std::string list = only ? "," + std::string(only) + "," : "";
    wanted[m] =
        m == 0 || !only || list.find("," + std::string(names[m]) + ",") != std::string::npos;
  }
  const int ref = wanted[kAnya] ? kAnya : 0;  // whose "found" the others must agree with

  for (const fs::path& file : maps) {
    const Grid grid = readMovingAiMap(file.string());
    const std::vector<ScenarioQuery> scen = readScenario(file.string() + ".scen");
    AStar astar(grid);
    ThetaStar theta(grid);
    LazyThetaStar lazy(grid);
    Anya anya(grid);
    for (size_t qi : chosen(scen.size(), full)) {
      const ScenarioQuery& q = scen[qi];
      const Vertex s{q.startX, q.startY}, g{q.goalX, q.goalY};
      ++queries;
      double len[kMethods] = {};
      bool ok[kMethods] = {};
      Path paths[kMethods];
      auto timed = [&](int m, auto&& run) {
        const auto t0 = std::chrono::steady_clock::now();
        run();
        seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      };
      SearchResult gridPath;
      timed(0, [&] { gridPath = astar.search(s, g); });
      ok[0] = gridPath.found;
      paths[0] = toPath(gridPath.path);
      SearchResult r;
      if (wanted[1]) {
        timed(1, [&] { r = theta.search(s, g); });
        ok[1] = r.found;
        paths[1] = toPath(r.path);
      }
      if (wanted[2]) {
        timed(2, [&] { r = lazy.search(s, g); });
        ok[2] = r.found;
        paths[2] = toPath(r.path);
      }
      ok[3] = ok[4] = ok[5] = gridPath.found;
      if (gridPath.found && wanted[3]) timed(3, [&] { paths[3] = greedySmooth(grid, paths[0]); });
      if (gridPath.found && wanted[4]) timed(4, [&] { paths[4] = stringPull(grid, paths[0]); });
      if (gridPath.found && wanted[5]) {
        HvgResult h;
        timed(5, [&] { h = hvgEngine.run(grid, paths[0]); });
        paths[5] = h.path;
        if (h.stats.returnedInput) {
          ++hvgFallbacks;
          ADD_FAILURE() << "HVG fell back to its input on " << file.filename().string() << " line "
                        << q.line << " (graph length " << h.stats.graphLength << ", input "
                        << h.inputLength << ")";
        }
      }
      if (wanted[kAnya]) {
        timed(kAnya, [&] { r = anya.search(s, g); });
        ok[kAnya] = r.found;
        paths[kAnya] = toPath(r.path);
      }
      const std::string where = file.filename().string() + " line " + std::to_string(q.line);
      for (int m = 0; m < kMethods; ++m) {
        if (!wanted[m]) continue;
        ASSERT_EQ(ok[m], ok[ref]) << names[m] << " vs " << names[ref] << " on " << where;
        if (!ok[m]) continue;
        const PathCheck c = validatePath(grid, paths[m]);
        ASSERT_TRUE(c.valid()) << names[m] << " on " << where << ": " << c.message;
        ASSERT_EQ(toVertex(paths[m].front()), s) << names[m] << " on " << where;
        ASSERT_EQ(toVertex(paths[m].back()), g) << names[m] << " on " << where;
        len[m] = pathLength(paths[m]);
      }
      if (!ok[ref]) continue;
      ++found;
      for (int m = 0; m < kMethods && wanted[kAnya]; ++m) {
        if (!wanted[m]) continue;
        ASSERT_GE(len[m], len[kAnya] - 1e-9) << names[m] << " shorter than ANYA on " << where;
        if (len[kAnya] > 0) excess[m] += len[m] / len[kAnya] - 1.0;
        if (len[m] <= len[kAnya] + 1e-9) ++equalToAnya[m];
      }
      for (int m = 3; m <= 5; ++m) {
        if (!wanted[m]) continue;
        EXPECT_LE(len[m], len[0] + 1e-9) << names[m] << " longer than its input on " << where;
      }
    }
    if (full)
      std::fprintf(stderr, "%s: %zu queries checked so far\n", file.string().c_str(), queries);
  }
  std::printf("%zu maps, %zu queries (%zu with a path)%s\n", maps.size(), queries, found,
              full ? ", all queries" : ", subset");
  std::printf("%-18s %12s %14s %12s\n", "method", "ms/query", "excess/anya %", "optimal %");
  for (int m = 0; m < kMethods; ++m) {
    if (!wanted[m]) continue;
    double ms = seconds[m] * 1e3 / static_cast<double>(std::max<size_t>(queries, 1));
    if (m == 3 || m == 4 || m == 5)
      ms += seconds[0] * 1e3 / static_cast<double>(std::max<size_t>(queries, 1));
    if (!wanted[kAnya]) {
      std::printf("%-18s %12.3f %14s %12s\n", names[m], ms, "(no anya)", "");
      continue;
    }
    std::printf("%-18s %12.3f %14.4f %12.2f\n", names[m], ms,
                100.0 * excess[m] / static_cast<double>(std::max<size_t>(found, 1)),
                100.0 * static_cast<double>(equalToAnya[m]) /
                    static_cast<double>(std::max<size_t>(found, 1)));
  }
  std::printf("HVG fell back to its input on %zu of %zu queries\n", hvgFallbacks, found);
  EXPECT_EQ(hvgFallbacks, 0u);
  EXPECT_GT(queries, 0u);
}

}  // namespace
}  // namespace hvg
