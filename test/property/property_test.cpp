// The property suite: random maps 8x8 to 64x64, densities 10-45 %, random start and goal, paths
// from A*, weighted A* (w = 3), JPS, random detours (loops included), their turning points and
// non-lattice variants. For every path: global <= HVG <= homotopic <= length(P), HVG valid and
// the same for 1, 2 and 8 threads. HVG_SOAK=N runs N instances in the Soak test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <string>

#include "exact.h"
#include "hvg/domain/path_validator.h"
#include "hvg/io/movingai.h"
#include "hvg/search/astar.h"
#include "hvg/search/jps.h"
#include "path_gen.h"
#include "property_check.h"
#include "support/test_support.h"

namespace hvg::test {
namespace {

using MapMaker = std::function<Grid(uint64_t seed, std::mt19937_64& rng)>;

// Runs instances [first, first + count) on maps from make; returns the stats.
PropertyStats runInstances(uint64_t first, size_t count, const MapMaker& make) {
  PropertyStats stats;
  Engines engines;
  size_t reported = 0;
  for (uint64_t seed = first; seed < first + count; ++seed) {
    if (count >= 5000 && seed > first && (seed - first) % 1000 == 0)
      std::cout << "[property progress " << seed - first << "/" << count << "] " << stats.summary()
                << std::endl;
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 17);
    const Grid grid = make(seed, rng);
    if (grid.freeCount() == 0) continue;
    const Vertex s = randomFreeVertex(grid, rng);
    const Vertex g = randomFreeVertex(grid, rng);
    const exact::ExactPath global = exact::globalShortestPath(grid, toPoint(s), toPoint(g));
    const auto reference = latticeAStar(grid, s, g);
    EXPECT_EQ(global.found, reference.has_value()) << gridText(grid);
    if (!global.found) {
      ++stats.unreachable;
      continue;
    }
    ++stats.instances;
    exact::HomotopicOracle homotopic(grid);
    const exact::HomotopyWord words(grid);
    {
      // The oracles agree: the shortest path homotopic to the global optimum is the optimum.
      const exact::ExactPath back = homotopic.shortest(global.path);
      EXPECT_NEAR(back.length, global.length, 1e-9)
          << "seed " << seed << " map " << gridText(grid) << "\nglobal " << pathText(global.path)
          << "\nhomotopic " << pathText(back.path);
    }
    std::vector<std::pair<std::string, Path>> paths;
    AStar astar(grid, 1.0);
    AStar wastar(grid, 3.0);
    JumpPointSearch jps(grid);
    for (GridSearch* search : {static_cast<GridSearch*>(&astar), static_cast<GridSearch*>(&wastar),
                               static_cast<GridSearch*>(&jps)}) {
      const SearchResult r = search->search(s, g);
      EXPECT_TRUE(r.found) << search->name() << " found no path\n" << gridText(grid);
      if (!r.found) continue;
      EXPECT_TRUE(validatePath(grid, r.path).valid()) << search->name() << "\n" << gridText(grid);
      paths.emplace_back(search->name(), toPath(r.path));
      paths.emplace_back(std::string(search->name()) + "-turns", turningPoints(toPath(r.path)));
    }
    if (auto d = randomDetour(grid, s, g, 1 + static_cast<int>(rng() % 3), rng)) {
      paths.emplace_back("detour", *d);
      paths.emplace_back("detour-turns", turningPoints(*d));
      paths.emplace_back("detour-cut", cutCorners(grid, *d, rng));
    }
    if (auto d = nonLatticeDetour(grid, s, g, 1 + static_cast<int>(rng() % 2), rng))
      paths.emplace_back("nonlattice", *d);
    if (!paths.empty())
      paths.emplace_back("search-cut", cutCorners(grid, paths.front().second, rng));
    // Non-lattice ends (inside a free cell or on an edge, often a wall) joined to a search path.
    if (!paths.empty()) {
      Path p = cutCorners(grid, paths.front().second, rng);
      p.insert(p.begin(), nearbyPoint(grid, s, rng));
      p.push_back(nearbyPoint(grid, g, rng));
      if (exact::pathValid(grid, p)) {
        const exact::ExactPath ends = exact::globalShortestPath(grid, p.front(), p.back());
        EXPECT_TRUE(ends.found);
        const std::string failure = checkPath(grid, p, ends, homotopic, words, engines, stats,
                                              "nonlattice-ends, seed " + std::to_string(seed));
        if (!failure.empty()) ADD_FAILURE() << failure;
      } else {
        ADD_FAILURE() << "generator: invalid path with non-lattice ends " << pathText(p) << "\n"
                      << gridText(grid);
      }
    }
    for (const auto& [name, path] : paths) {
      const std::string failure = checkPath(grid, path, global, homotopic, words, engines, stats,
                                            name + ", seed " + std::to_string(seed));
      if (!failure.empty() && reported++ < 5)
        ADD_FAILURE() << failure;
      else if (!failure.empty())
        std::cerr << failure;
    }
  }
  return stats;
}

// Random maps, W and H uniform in [minSize, maxSize], density uniform in 10-45 %.
PropertyStats runInstances(uint64_t first, size_t count, int minSize, int maxSize) {
  return runInstances(first, count, [=](uint64_t seed, std::mt19937_64& rng) {
    const int span = maxSize - minSize + 1;
    const int w = minSize + static_cast<int>(rng() % static_cast<uint64_t>(span));
    const int h = minSize + static_cast<int>(rng() % static_cast<uint64_t>(span));
    const double density = 0.10 + 0.35 * static_cast<double>(rng() % 1001) / 1000.0;
    return randomGrid(w, h, density, seed);
  });
}

void report(const char* name, const PropertyStats& stats) {
  std::cout << "[property " << name << "] " << stats.summary() << std::endl;
  EXPECT_EQ(stats.failures, 0u) << stats.summary();
}

TEST(Property, SmallMaps) {
  const PropertyStats s = runInstances(1, 2500, 8, 24);
  report("small", s);
  EXPECT_GT(s.instances, 1800u);
}

TEST(Property, MediumMaps) {
  const PropertyStats s = runInstances(100001, 300, 25, 44);
  report("medium", s);
  EXPECT_GT(s.instances, 150u);
}

TEST(Property, LargeMaps) {
  const PropertyStats s = runInstances(200001, 100, 45, 64);
  report("large", s);
  EXPECT_GT(s.instances, 40u);
}

// Windows (32..64 cells a side) of the benchmark maps: long walls, rooms, corridors, doors.
TEST(Property, BenchmarkMapWindows) {
  if (!haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << sharedMapsDir();
  std::vector<Grid> maps;
  for (const char* name : {"maze/maze512-1-0.map", "room/8room_000.map", "room/32room_000.map",
                           "bg512/AR0011SR.map", "bg512/AR0500SR.map"}) {
    const std::string path = sharedMapsDir() + "/" + name;
    if (std::ifstream(path).good()) maps.push_back(readMovingAiMap(path));
  }
  if (maps.empty()) GTEST_SKIP() << "none of the benchmark maps is there";
  const PropertyStats s = runInstances(300001, 600, [&](uint64_t seed, std::mt19937_64& rng) {
    const Grid& m = maps[seed % maps.size()];
    const int w = std::min(m.width(), 32 + static_cast<int>(rng() % 33));
    const int h = std::min(m.height(), 32 + static_cast<int>(rng() % 33));
    const int x0 = static_cast<int>(rng() % static_cast<uint64_t>(m.width() - w + 1));
    const int y0 = static_cast<int>(rng() % static_cast<uint64_t>(m.height() - h + 1));
    std::vector<uint8_t> cells(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) cells[static_cast<size_t>(y) * w + x] = m.blocked(x0 + x, y0 + y);
    return Grid(w, h, cells);
  });
  report("benchmark windows", s);
  EXPECT_GT(s.instances, 300u);
}

TEST(Property, Soak) {
  const char* env = std::getenv("HVG_SOAK");
  if (!env) GTEST_SKIP() << "set HVG_SOAK=N to run N instances (sizes 8..64)";
  const size_t n = std::strtoull(env, nullptr, 10);
  const char* first = std::getenv("HVG_SOAK_FIRST");
  const PropertyStats s =
      runInstances(first ? std::strtoull(first, nullptr, 10) : 1000001, n, 8, 64);
  report("soak", s);
}

}  // namespace
}  // namespace hvg::test
