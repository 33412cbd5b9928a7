// GoogleTest checks shared by the post-processor tests: the contract every post-processor keeps.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/geometry/point.h"
#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "support/test_support.h"

namespace hvg::test {

/// out, the output of a post-processor on input, is valid, starts and ends at input's ends and
/// is not longer than input.
inline void expectValidPostPath(const Grid& grid, const Path& input, const Path& out,
                                const std::string& what) {
  ASSERT_FALSE(out.empty()) << what;
  const PathCheck c = validatePath(grid, out);
  ASSERT_TRUE(c.valid()) << what << ": " << c.message << "\n" << grid.toString();
  EXPECT_EQ(out.front(), input.front()) << what;
  EXPECT_EQ(out.back(), input.back()) << what;
  ASSERT_LE(pathLength(out), pathLength(input) + 1e-12) << what;
}

/// One input of forRandomGridPaths: a grid, A*'s path on it and the optimum (ANYA's length).
struct RandomGridPath {
  const Grid& grid;
  Vertex start;
  Vertex goal;
  Path gridPath;   ///< A*'s path
  double optimum;  ///< the shortest any-angle length (ANYA)
};

/// Calls f(RandomGridPath) for A*'s paths between random points (queries per map) on `maps`
/// random grids of 8-48 cells a side, 5-45 % blocked, drawn from seed; returns how many paths.
template <class F>
int forRandomGridPaths(uint64_t seed, int maps, int queries, F f) {
  std::mt19937_64 rng(seed);
  int paths = 0;
  for (int map = 0; map < maps; ++map) {
    const int w = 8 + static_cast<int>(rng() % 41);
    const int h = 8 + static_cast<int>(rng() % 41);
    const double density = 0.05 + 0.40 * static_cast<double>(rng() % 1000) / 999.0;
    const Grid g = randomGrid(w, h, density, rng());
    AStar astar(g);
    Anya anya(g);
    for (int q = 0; q < queries; ++q) {
      const Vertex s = randomVertexTouchingFree(g, rng);
      const Vertex t = randomVertexTouchingFree(g, rng);
      const SearchResult r = astar.search(s, t);
      if (!r.found) continue;
      ++paths;
      f(RandomGridPath{g, s, t, toPath(r.path), anya.search(s, t).length});
    }
  }
  return paths;
}

}  // namespace hvg::test
