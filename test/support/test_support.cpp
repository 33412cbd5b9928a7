#include "support/test_support.h"

#include <cstdlib>
#include <filesystem>

#include "hvg/util/error.h"

namespace hvg::test {

std::string sharedMapsDir() {
  if (const char* env = std::getenv("HVG_SHARED_MAPS")) return env;
  return HVG_SHARED_MAPS_DIR;
}

bool haveSharedMaps() { return std::filesystem::is_directory(sharedMapsDir()); }

std::string sourceDir() { return HVG_SOURCE_DIR; }

Grid randomGrid(int w, int h, double density, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Grid g(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (static_cast<double>(rng() >> 11) * 0x1.0p-53 < density) g.setBlocked(x, y, true);
  return g;
}

Vertex randomVertexTouchingFree(const Grid& g, std::mt19937_64& rng) {
  if (g.freeCount() == 0) throw Error("randomVertexTouchingFree: the grid has no free cell");
  const auto w = static_cast<uint64_t>(g.width() + 1);
  const auto h = static_cast<uint64_t>(g.height() + 1);
  while (true) {
    const int x = static_cast<int>(rng() % w);
    const int y = static_cast<int>(rng() % h);
    if (g.vertexMask(x, y) != (kCellSW | kCellSE | kCellNW | kCellNE)) return {x, y};
  }
}

}  // namespace hvg::test
