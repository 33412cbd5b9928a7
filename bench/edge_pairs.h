// Far-apart query endpoints on a square map, shared by the benchmarks on generated maps: a start
// in the leftmost eighth and a goal in the rightmost eighth, both lattice points touching a free
// cell, from a fixed seed. Whether a path joins them is for the caller's search to find out.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::bench {

class EdgePairs {
 public:
  explicit EdgePairs(const Grid& grid, uint64_t seed = 20211)
      : grid_(grid), rng_(seed), strip_(std::max(1, grid.width() / 8)) {}

  /// Draws until both ends touch a free cell, at most `tries` times; false if they never did.
  bool next(Vertex* s, Vertex* g, int tries = 1 << 16) {
    const int w = grid_.width();
    const int h = grid_.height();
    for (int t = 0; t < tries; ++t) {
      *s = {static_cast<int32_t>(rng_() % strip_), static_cast<int32_t>(rng_() % (h + 1))};
      *g = {static_cast<int32_t>(w - rng_() % strip_), static_cast<int32_t>(rng_() % (h + 1))};
      if (grid_.inFreeClosure(toPoint(*s)) && grid_.inFreeClosure(toPoint(*g))) return true;
    }
    return false;
  }

 private:
  const Grid& grid_;
  std::mt19937_64 rng_;
  int strip_;
};

}  // namespace hvg::bench
