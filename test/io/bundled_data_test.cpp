// The maps bundled in data/ for the README's demo load, and the floor plan is one connected
// free space (every door is open).
#include <gtest/gtest.h>

#include <queue>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/io/movingai.h"

namespace hvg {
namespace {

const std::string kData = HVG_DATA_DIR;

TEST(BundledData, BerlinMapAndScenario) {
  const Grid g = readMap(kData + "/Berlin_0_256.map");
  EXPECT_EQ(g.width(), 256);
  EXPECT_EQ(g.height(), 256);
  const auto qs = readScenario(kData + "/Berlin_0_256.map.scen");
  EXPECT_EQ(qs.size(), 930U);
  checkScenario(qs, g, "Berlin_0_256.map.scen");
}

TEST(BundledData, FloorPlanIsOneConnectedSpace) {
  const Grid g = readMap(kData + "/floorplan.png");
  ASSERT_EQ(g.width(), 200);
  ASSERT_EQ(g.height(), 150);
  EXPECT_TRUE(g.blocked(0, 0));  // the outer wall (image top left)
  EXPECT_TRUE(g.free(100, 75));  // the corridor
  const size_t free = g.freeCount();
  EXPECT_GT(free, 200U * 150U * 3 / 4);
  // Breadth-first search over 4-connected free cells from the corridor.
  std::vector<uint8_t> seen(200 * 150, 0);
  std::queue<std::pair<int, int>> open;
  open.push({100, 75});
  seen[75 * 200 + 100] = 1;
  size_t reached = 0;
  while (!open.empty()) {
    const auto [x, y] = open.front();
    open.pop();
    ++reached;
    const int dx[4] = {1, -1, 0, 0};
    const int dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k];
      const int ny = y + dy[k];
      if (g.blocked(nx, ny) || seen[static_cast<size_t>(ny * 200 + nx)]) continue;
      seen[static_cast<size_t>(ny * 200 + nx)] = 1;
      open.push({nx, ny});
    }
  }
  EXPECT_EQ(reached, free);
}

}  // namespace
}  // namespace hvg
