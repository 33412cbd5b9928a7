// The baselines on the shared MovingAI maps: every output is valid and ANYA is never longer than
// A*, Theta*, Lazy Theta*, A* + greedy or A* + string pulling (to 1e-9). By default a fixed subset
// of queries per map (kDefaultPerMap, spread evenly over the scenario, the last query included);
// HVG_FULL=1 runs every query of every map. HVG_MAPS_FILTER=<substring> restricts the maps.
// Query points are the scenario cells' top-left corners, the lattice vertex (x, y).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hvg/geometry/path_validator.h"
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
  const char* names[] = {"astar", "theta", "lazytheta", "astar+greedy", "astar+stringpull", "anya"};
  constexpr int kMethods = 6;
  double seconds[kMethods] = {};
  double excess[kMethods] = {};  // summed relative excess over ANYA
  size_t queries = 0, found = 0, equalToAnya[kMethods] = {};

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
      double len[kMethods];
      bool ok[kMethods];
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
      timed(1, [&] { r = theta.search(s, g); });
      ok[1] = r.found;
      paths[1] = toPath(r.path);
      timed(2, [&] { r = lazy.search(s, g); });
      ok[2] = r.found;
      paths[2] = toPath(r.path);
      ok[3] = ok[4] = gridPath.found;
      if (gridPath.found) {
        timed(3, [&] { paths[3] = greedySmooth(grid, paths[0]); });
        timed(4, [&] { paths[4] = stringPull(grid, paths[0]); });
      }
      timed(5, [&] { r = anya.search(s, g); });
      ok[5] = r.found;
      paths[5] = toPath(r.path);
      const std::string where = file.filename().string() + " line " + std::to_string(q.line);
      for (int m = 0; m < kMethods; ++m) {
        ASSERT_EQ(ok[m], ok[5]) << names[m] << " vs anya on " << where;
        if (!ok[m]) continue;
        const PathCheck c = validatePath(grid, paths[m]);
        ASSERT_TRUE(c.valid()) << names[m] << " on " << where << ": " << c.message;
        ASSERT_EQ(toVertex(paths[m].front()), s) << names[m] << " on " << where;
        ASSERT_EQ(toVertex(paths[m].back()), g) << names[m] << " on " << where;
        len[m] = pathLength(paths[m]);
      }
      if (!ok[5]) continue;
      ++found;
      for (int m = 0; m < kMethods; ++m) {
        ASSERT_GE(len[m], len[5] - 1e-9) << names[m] << " shorter than ANYA on " << where;
        if (len[5] > 0) excess[m] += len[m] / len[5] - 1.0;
        if (len[m] <= len[5] + 1e-9) ++equalToAnya[m];
      }
      EXPECT_LE(len[3], len[0] + 1e-9) << "greedy longer than its input on " << where;
      EXPECT_LE(len[4], len[0] + 1e-9) << "string pulling longer than its input on " << where;
    }
    if (full)
      std::fprintf(stderr, "%s: %zu queries checked so far\n", file.string().c_str(), queries);
  }
  std::printf("%zu maps, %zu queries (%zu with a path)%s\n", maps.size(), queries, found,
              full ? ", all queries" : ", subset");
  std::printf("%-18s %12s %14s %12s\n", "method", "ms/query", "excess/anya %", "optimal %");
  for (int m = 0; m < kMethods; ++m) {
    double ms = seconds[m] * 1e3 / static_cast<double>(std::max<size_t>(queries, 1));
    if (m == 3 || m == 4)
      ms += seconds[0] * 1e3 / static_cast<double>(std::max<size_t>(queries, 1));
    std::printf("%-18s %12.3f %14.4f %12.2f\n", names[m], ms,
                100.0 * excess[m] / static_cast<double>(std::max<size_t>(found, 1)),
                100.0 * static_cast<double>(equalToAnya[m]) /
                    static_cast<double>(std::max<size_t>(found, 1)));
  }
  EXPECT_GT(queries, 0u);
}

}  // namespace
}  // namespace hvg
