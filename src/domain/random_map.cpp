#include "hvg/domain/random_map.h"

#include <cmath>
#include <vector>

#include "hvg/util/error.h"

namespace hvg {

namespace {

__extension__ typedef unsigned __int128 Uint128;

uint64_t splitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

/// xoshiro256** (Blackman and Vigna), seeded through splitmix64.
class Xoshiro256 {
 public:
  explicit Xoshiro256(uint64_t seed) {
    for (uint64_t& w : s_) w = splitMix64(seed);
  }
  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, n), n > 0, without bias (Lemire's multiply-and-reject).
  uint64_t below(uint64_t n) {
    Uint128 m = static_cast<Uint128>(next()) * n;
    uint64_t low = static_cast<uint64_t>(m);
    if (low < n) {
      const uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<Uint128>(next()) * n;
        low = static_cast<uint64_t>(m);
      }
    }
    return static_cast<uint64_t>(m >> 64);
  }

 private:
  uint64_t s_[4];
};

}  // namespace

Grid randomMap(int width, int height, double blockedFraction, uint64_t seed) {
  if (width < 0 || height < 0)
    throw Error("randomMap: size " + std::to_string(width) + " x " + std::to_string(height) +
                " must be non-negative");
  if (!(blockedFraction >= 0.0 && blockedFraction <= 1.0))
    throw Error("randomMap: blocked fraction " + std::to_string(blockedFraction) +
                " must be in [0, 1]");
  Grid grid(width, height);  // checks the side limit
  const uint64_t cells = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  if (cells == 0) return grid;
  const auto blockedCells =
      static_cast<uint64_t>(std::llround(blockedFraction * static_cast<double>(cells)));
  // Draw the smaller of the two sets (blocked or free) by rejection: each draw is uniform over the
  // cells not drawn yet, so the set is a uniform k-subset, and at most half the cells are drawn,
  // so the expected number of draws is below 2k. The size and count are mixed into the seed so that
  // maps of different densities from one seed are independent.
  const bool drawBlocked = blockedCells <= cells / 2;
  const uint64_t draws = drawBlocked ? blockedCells : cells - blockedCells;
  uint64_t mix = seed;
  uint64_t key = splitMix64(mix);
  key ^= (static_cast<uint64_t>(width) << 32) ^ static_cast<uint64_t>(height);
  key = key * 0x9E3779B97F4A7C15ULL ^ blockedCells;
  Xoshiro256 rng(key);
  std::vector<uint64_t> drawn((cells + 63) / 64, 0);
  for (uint64_t i = 0; i < draws;) {
    const uint64_t c = rng.below(cells);
    uint64_t& word = drawn[c >> 6];
    const uint64_t bit = uint64_t{1} << (c & 63);
    if (word & bit) continue;
    word |= bit;
    ++i;
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const uint64_t c =
          static_cast<uint64_t>(y) * static_cast<uint64_t>(width) + static_cast<uint64_t>(x);
      const bool isDrawn = (drawn[c >> 6] >> (c & 63)) & 1U;
      if (isDrawn == drawBlocked) grid.setBlocked(x, y, true);
    }
  return grid;
}

std::string randomMapName(int size, int densityPercent, uint64_t seed) {
  return "random" + std::to_string(size) + "-" + std::to_string(densityPercent) + "-" +
         std::to_string(seed);
}

}  // namespace hvg
