// Inflation takes time linear in the cells whatever the radius (docs/limits.md, "Inflation"): an
// 8192 x 8192 map inflated at radii up to 10^6 cells within a CPU-time limit (RLIMIT_CPU, in a
// child process: CPU seconds, not wall time, so a loaded machine does not change the verdict).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>

#include "hvg/domain/inflate.h"
#include "hvg/domain/random_map.h"
#include "support/child_process.h"

namespace hvg {
namespace {

TEST(InflateLimits, LargeRadiiOnALargeMapInLinearTime) {
  const test::ChildOutcome c = test::runInChild(
      [](std::string& report) {
        // Ten CPU seconds for all four inflations of 2^26 cells (each takes well under one).
        const rlimit cpu{10, 15};
        if (setrlimit(RLIMIT_CPU, &cpu) != 0) return 3;
        const Grid grid = randomMap(8192, 8192, 0.001, 0);
        for (const double r : {3.0, 1000.0, 3000.5, 1e6}) {
          const size_t left = inflateGrid(grid, r, InflateBorder::kOutsideIgnored).freeCount();
          report += "radius " + std::to_string(r) + ": " + std::to_string(left) + " free\n";
          if (r == 1e6 && left != 0) return 4;  // every cell is within 10^6 of an obstacle
        }
        return 0;
      },
      600.0);
  ASSERT_FALSE(c.timedOut);
  EXPECT_EQ(c.signal, 0) << "killed by signal " << c.signal << " (SIGXCPU: over the CPU limit)\n"
                         << c.report;
  EXPECT_EQ(c.exitCode, 0) << c.report;
}

}  // namespace
}  // namespace hvg
