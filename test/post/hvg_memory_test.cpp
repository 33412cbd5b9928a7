// The engine's memory follows the path's distinct lattice crossings, not its length, whatever the
// size of the path's bounding box (docs/limits.md, "HVG on long paths"). Each case runs in a
// child process under an address-space limit (a failure is a clean error there, not the OOM
// killer) and checks the child's peak resident set (getrusage). Paths go back and forth between
// opposite corners of an empty map: N segments (N odd, so the path ends at the far corner), each
// meeting every lattice line, so the crossings with repeats are N times the distinct ones.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hvg/engine/hvg.h"
#include "hvg/util/error.h"
#include "support/child_process.h"

namespace hvg {
namespace {

struct Case {
  int width;
  int height;
  int segments;
};

// Runs the engine on the back-and-forth path in a child; returns its outcome.
test::ChildOutcome tautenBackAndForth(const Case& c, size_t addressSpace) {
  test::ChildOutcome outcome = test::runInChild(
      [&](std::string& report) {
        if (!test::limitAddressSpace(addressSpace)) return 3;
        const Grid grid(c.width, c.height);
        Path path;
        for (int i = 0; i <= c.segments; ++i)
          path.push_back(i % 2 == 0 ? Point{0.0, 0.0} : Point{1.0 * c.width, 1.0 * c.height});
        HvgOptions options;
        options.threads = 1;
        options.validateInput = false;  // the walk of every segment is not what is measured
        const HvgResult r = HvgEngine(options).run(grid, path);
        const double straight = std::hypot(c.width, c.height);
        report = "length " + std::to_string(r.length) + " scan origins " +
                 std::to_string(r.stats.scanOrigins);
        return std::abs(r.length - straight) < 1e-6 ? 0 : 4;
      },
      600.0);
  ::testing::Test::RecordProperty("peak_rss_kib", std::to_string(outcome.maxRssKiB));
  return outcome;
}

constexpr long kMiB = 1024;  // maxRssKiB units per MiB

// 24000^2: the path's box is 24001 x 48002 positions a family, over a bitmap's 2^28 bits. 2,001
// segments meet the lines about 96 million times (24000 + 24000 distinct a family).
TEST(HvgMemory, LongPathOnA24000MapStaysSmall) {
  const test::ChildOutcome r = tautenBackAndForth({24000, 24000, 2001}, size_t{2} << 30);
  ASSERT_FALSE(r.timedOut);
  ASSERT_EQ(r.exitCode, 0) << "signal " << r.signal << ": " << r.report;
  // The grid's two bit copies take 138 MiB; the crossings a few MiB more.
  EXPECT_LT(r.maxRssKiB, 265 * kMiB) << r.report;
}

// Ten times as many segments: 9.6 * 10^8 crossings with repeats, just under the engine's limit
// of 10^9; the same distinct crossings and the same memory.
TEST(HvgMemory, TenTimesLongerPathTakesNoMoreMemory) {
  const test::ChildOutcome r = tautenBackAndForth({24000, 24000, 20001}, size_t{2} << 30);
  ASSERT_FALSE(r.timedOut);
  ASSERT_EQ(r.exitCode, 0) << "signal " << r.signal << ": " << r.report;
  EXPECT_LT(r.maxRssKiB, 265 * kMiB) << r.report;
}

// The largest grid (2^31 cells, 512 MiB of bits) with 10,001 segments: 9.8 * 10^8 crossings.
TEST(HvgMemory, LongPathOnTheLargestGrid) {
  const test::ChildOutcome r = tautenBackAndForth({65536, 32768, 10001}, size_t{3} << 30);
  ASSERT_FALSE(r.timedOut);
  ASSERT_EQ(r.exitCode, 0) << "signal " << r.signal << ": " << r.report;
  EXPECT_LT(r.maxRssKiB, 700 * kMiB) << r.report;
}

}  // namespace
}  // namespace hvg
