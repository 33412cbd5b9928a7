// A* and JPS on the MovingAI benchmark maps of /work/shared/maps: the same optimal length on
// every query and valid lattice paths. By default a deterministic subset of each scenario (every
// kStride-th query and the last kTail ones, the longest); HVG_FULL=1 checks every query.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/io/movingai.h"
#include "hvg/search/astar.h"
#include "hvg/search/jps.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

constexpr size_t kStride = 48;
constexpr size_t kTail = 2;

bool fullRun() {
  const char* env = std::getenv("HVG_FULL");
  return env != nullptr && std::string(env) == "1";
}

// The .map files under folder (recursively) that have a .map.scen beside them, sorted.
std::vector<std::string> mapsUnder(const std::string& folder) {
  std::vector<std::string> maps;
  const fs::path root = fs::path(test::sharedMapsDir()) / folder;
  if (!fs::is_directory(root)) return maps;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".map" &&
        fs::exists(entry.path().string() + ".scen"))
      maps.push_back(entry.path().string());
  std::sort(maps.begin(), maps.end());
  return maps;
}

bool singleMoves(const LatticePath& path) {
  for (size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(path[i].x - path[i - 1].x);
    const int dy = std::abs(path[i].y - path[i - 1].y);
    if (dx > 1 || dy > 1 || dx + dy == 0) return false;
  }
  return true;
}

class SharedMaps : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedMaps, JpsMatchesAStar) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const std::vector<std::string> maps = mapsUnder(GetParam());
  if (maps.empty()) GTEST_SKIP() << "no maps under " << GetParam();
  const bool full = fullRun();
  size_t queries = 0;
  size_t differFromScenario = 0;
  double astarSeconds = 0.0;
  double jpsSeconds = 0.0;
  size_t astarExpanded = 0;
  size_t jpsExpanded = 0;
  for (const std::string& mapFile : maps) {
    const size_t queriesBefore = queries;
    const Grid grid = readMovingAiMap(mapFile);
    const std::vector<ScenarioQuery> scen = readScenario(mapFile + ".scen");
    checkScenario(scen, grid, mapFile + ".scen");
    AStar astar(grid);
    JumpPointSearch jps(grid);
    for (size_t i = 0; i < scen.size(); ++i) {
      if (!full && i % kStride != 0 && i + kTail < scen.size()) continue;
      const ScenarioQuery& q = scen[i];
      const Vertex s{q.startX, q.startY};
      const Vertex t{q.goalX, q.goalY};
      const auto t0 = std::chrono::steady_clock::now();
      const SearchResult a = astar.search(s, t);
      const auto t1 = std::chrono::steady_clock::now();
      const SearchResult j = jps.search(s, t);
      const auto t2 = std::chrono::steady_clock::now();
      astarSeconds += std::chrono::duration<double>(t1 - t0).count();
      jpsSeconds += std::chrono::duration<double>(t2 - t1).count();
      astarExpanded += a.expanded;
      jpsExpanded += j.expanded;
      const std::string where = mapFile + ".scen:" + std::to_string(q.line);
      ASSERT_EQ(a.found, j.found) << where;
      ++queries;
      if (!a.found) continue;
      ASSERT_NEAR(a.length, j.length, 1e-9) << where;
      ASSERT_TRUE(singleMoves(a.path)) << where;
      ASSERT_TRUE(singleMoves(j.path)) << where;
      const PathCheck ca = validatePath(grid, a.path);
      ASSERT_TRUE(ca.valid()) << where << ": A* " << ca.message;
      const PathCheck cj = validatePath(grid, j.path);
      ASSERT_TRUE(cj.valid()) << where << ": JPS " << cj.message;
      ASSERT_NEAR(j.length, pathLength(j.path), 1e-9) << where;
      if (std::abs(a.length - q.optimalLength) > 1e-3) ++differFromScenario;
    }
    if (full)
      std::cout << "[ map      ] " << mapFile << ": " << queries - queriesBefore << " queries agree"
                << std::endl;
  }
  EXPECT_GT(queries, 0U);
  std::cout << "[ figures  ] " << GetParam() << ": " << maps.size() << " maps, " << queries
            << (full ? " queries (all)" : " queries (subset; HVG_FULL=1 for all)")
            << ", lattice optimum != scenario octile optimum on " << differFromScenario << ", A* "
            << astarSeconds << " s (" << astarExpanded << " expansions), JPS " << jpsSeconds
            << " s (" << jpsExpanded << " expansions)\n";
}

INSTANTIATE_TEST_SUITE_P(Folders, SharedMaps,
                         ::testing::Values("street/256", "street/512", "random", "room", "maze",
                                           "bg512"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           std::replace(n.begin(), n.end(), '/', '_');
                           return n;
                         });

}  // namespace
}  // namespace hvg
