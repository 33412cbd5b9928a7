// Every search and the HVG engine stop soon after their StopCondition fires, with a result that
// says so; a condition that never fires changes nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "hvg/domain/path_validator.h"
#include "hvg/domain/random_map.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/length.h"
#include "hvg/io/movingai.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/planners.h"
#include "hvg/util/stop.h"
#include "support/clocks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// A stop condition that fires on its n-th check (n = 0: at once).
StopCondition afterChecks(int n) {
  auto count = std::make_shared<int>(0);
  return StopCondition([count, n] { return (*count)++ >= n; });
}

HvgOptions oneThread() {
  HvgOptions o;
  o.threads = 1;
  return o;
}

Grid bundledMap() { return readMovingAiMap(test::sourceDir() + "/data/Berlin_0_256.map"); }

TEST(StopSearch, EverySearchStopsAndSaysSo) {
  const Grid grid = bundledMap();
  for (const std::string& name : searchNames()) {
    SCOPED_TRACE(name);
    auto search = makeSearch(name, grid);
    const SearchResult full = search->search({41, 156}, {252, 233});
    ASSERT_TRUE(full.found);
    EXPECT_FALSE(full.stopped);
    const SearchResult never = search->search({41, 156}, {252, 233}, StopCondition{});
    EXPECT_EQ(never.path, full.path);
    EXPECT_EQ(never.expanded, full.expanded);
    const SearchResult stopped = search->search({41, 156}, {252, 233}, afterChecks(0));
    EXPECT_TRUE(stopped.stopped);
    EXPECT_FALSE(stopped.found);
    EXPECT_TRUE(stopped.path.empty());
    EXPECT_LT(stopped.expanded, full.expanded);
    // The same object answers the next query in full.
    const SearchResult again = search->search({41, 156}, {252, 233});
    EXPECT_EQ(again.path, full.path);
  }
}

TEST(StopSearch, DeadlineStopsALongSearchSoon) {
  const Grid grid = randomMap(2000, 2000, 0.3, 1);
  for (const char* name : {"astar", "jps", "theta", "anya"}) {
    SCOPED_TRACE(name);
    auto search = makeSearch(name, grid);
    const auto t0 = std::chrono::steady_clock::now();
    const SearchResult r = search->search({2, 2}, {1998, 1998}, StopCondition::after(0.002));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // The bound is about the checks' spacing, not CPU speed: a full search takes far longer.
    EXPECT_TRUE(r.stopped || r.found);
    if (r.stopped) {
      EXPECT_LT(ms, 500.0);
    }
  }
}

class StopEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    grid = bundledMap();
    auto astar = makeSearch("astar", grid);
    const SearchResult r = astar->search({41, 156}, {252, 233});
    ASSERT_TRUE(r.found);
    input = toPath(r.path);
  }
  Grid grid;
  Path input;
};

TEST_F(StopEngine, FiredAtOnceReturnsTheInput) {
  HvgEngine engine(oneThread());
  const HvgResult r = engine.run(grid, input, afterChecks(0));
  EXPECT_TRUE(r.stats.stopped);
  EXPECT_TRUE(r.stats.returnedInput);
  EXPECT_EQ(r.path, input);
}

TEST_F(StopEngine, NeverFiringGivesTheSameResult) {
  HvgEngine engine(oneThread());
  const HvgResult full = engine.run(grid, input);
  const HvgResult never = engine.run(grid, input, StopCondition{});
  EXPECT_FALSE(full.stats.stopped);
  EXPECT_EQ(never.path, full.path);
}

// Stopped anywhere in the graph search, the result is valid and never longer than the input.
TEST_F(StopEngine, StoppedAnywhereIsValidAndNeverLonger) {
  HvgEngine engine(oneThread());
  const HvgResult full = engine.run(grid, input);
  ASSERT_FALSE(full.stats.returnedInput);
  int stoppedRuns = 0;
  for (int n = 0; n < 400; n += 3) {
    const HvgResult r = engine.run(grid, input, afterChecks(n));
    ASSERT_TRUE(validatePath(grid, r.path).valid()) << n;
    ASSERT_TRUE(isNotLonger(r.path, input)) << n;
    EXPECT_EQ(r.path.front(), input.front());
    EXPECT_EQ(r.path.back(), input.back());
    if (!r.stats.stopped) {
      EXPECT_EQ(r.path, full.path) << n;
      continue;
    }
    ++stoppedRuns;
  }
  EXPECT_GT(stoppedRuns, 10);
}

TEST_F(StopEngine, HvgPlusStopsToo) {
  HvgPlus plus(oneThread());
  const HvgResult r = plus.run(grid, input, afterChecks(0));
  EXPECT_TRUE(r.stats.stopped);
  EXPECT_EQ(r.path, input);
  const HvgResult full = plus.run(grid, input, StopCondition{});
  EXPECT_FALSE(full.stats.stopped);
  EXPECT_TRUE(validatePath(grid, full.path).valid());
}

// A 6000 x 6000 map of 10 x 10 blocks every 20 cells, and a unit-step staircase from corner to
// corner along the free lattice lines between them (12,001 vertices; the full run scans 24,000
// long corridors). Stopped 5 ms in, the engine answers within 20 ms of CPU time, valid and never
// longer than its input.
TEST(StopEngineLarge, SixThousandSquaredStoppedAfterFiveMsAnswersWithinTwentyMs) {
  constexpr int kSide = 6000, kPitch = 20;
  Grid grid(kSide, kSide);
  for (int y = 5; y < kSide; y += kPitch)
    for (int x = 5; x < kSide; x += kPitch) grid.setBlockedRect(x, y, x + 9, y + 9, true);
  Path input{{0, 0}};
  for (int step = 0; step < kSide / kPitch; ++step)
    for (const Point dir : {Point{1, 0}, Point{0, 1}})
      for (int k = 0; k < kPitch; ++k)
        input.push_back({input.back().x + dir.x, input.back().y + dir.y});
  ASSERT_EQ(input.size(), 12001U);
  ASSERT_TRUE(validatePath(grid, input).valid());
  HvgEngine engine(oneThread());
  const test::Clocks clocks;
  const HvgResult r = engine.run(grid, input, StopCondition::after(0.005));
  const double cpuMs = clocks.cpuMs(), wallMs = clocks.wallMs();
  EXPECT_TRUE(r.stats.stopped);
  EXPECT_LT(cpuMs, 20.0 * test::kSanitizerSlowdown);
  EXPECT_LT(wallMs, test::kHangMs);
  EXPECT_TRUE(validatePath(grid, r.path).valid());
  EXPECT_TRUE(isNotLonger(r.path, input));
  EXPECT_EQ(r.path.front(), input.front());
  EXPECT_EQ(r.path.back(), input.back());
}

}  // namespace
}  // namespace hvg
