// Shared by the concurrency tests: one map, queries with their A* paths, and a single-threaded
// reference answer for each, so that a multi-threaded run can be compared path for path.
#pragma once

#include <cstddef>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/search/planners.h"
#include "support/test_support.h"

namespace hvg::test {

struct Query {
  Vertex start;
  Vertex goal;
  LatticePath gridPath;  ///< A*'s path (the engine's input)
  Path reference;        ///< the engine's answer on one thread
};

/// `count` random queries on grid that A* solves, with their single-threaded HVG answers.
inline std::vector<Query> makeQueries(const Grid& grid, size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::unique_ptr<GridSearch> astar = makeSearch("astar", grid);
  HvgOptions one;
  one.threads = 1;
  HvgEngine engine(one);
  std::vector<Query> out;
  while (out.size() < count) {
    Query q;
    q.start = randomVertexTouchingFree(grid, rng);
    q.goal = randomVertexTouchingFree(grid, rng);
    const SearchResult r = astar->search(q.start, q.goal);
    if (!r.found || r.path.size() < 2) continue;
    q.gridPath = r.path;
    q.reference = engine.run(grid, q.gridPath).path;
    out.push_back(std::move(q));
  }
  return out;
}

/// Options that make even small inputs use the engine's worker threads.
inline HvgOptions parallelOptions(unsigned threads) {
  HvgOptions o;
  o.threads = threads;
  o.parallelThreshold = 1;
  return o;
}

}  // namespace hvg::test
