// A pool whose threads cannot all start (here: an address-space limit too small for their
// stacks, in a child process) throws hvg::Error naming how many could start, after stopping and
// joining those that did; it neither hangs nor terminates (docs/concurrency.md).
#include <gtest/gtest.h>

#include <string>

#include "hvg/engine/hvg.h"
#include "hvg/util/error.h"
#include "hvg/util/thread_pool.h"
#include "support/child_process.h"

namespace hvg {
namespace {

constexpr size_t kRoom = size_t{160} << 20;  // room for about 20 thread stacks of 8 MiB

TEST(ThreadPoolLimits, ThreadsThatCannotStartAreAnErrorNotAHang) {
  const test::ChildOutcome c = test::runInChild(
      [](std::string& report) {
        if (!test::limitAddressSpace(kRoom)) return 3;
        try {
          ThreadPool pool(1024);
          report = "all 1024 threads started";
          return 2;
        } catch (const Error& e) {
          report = e.what();
        }
        // The workers that had started are joined: only this thread is left.
        report += "\nthreads left: " + std::to_string(test::threadCount());
        return 0;
      },
      60.0);
  ASSERT_FALSE(c.timedOut) << "ThreadPool(1024) hung when a thread could not start";
  ASSERT_EQ(c.exitCode, 0) << "signal " << c.signal << ": " << c.report;
  EXPECT_NE(c.report.find("of the 1024 threads asked for could be started"), std::string::npos)
      << c.report;
  EXPECT_NE(c.report.find("threads left: 1"), std::string::npos) << c.report;
}

TEST(ThreadPoolLimits, TheEngineReportsThePoolsError) {
  const test::ChildOutcome c = test::runInChild(
      [](std::string& report) {
        if (!test::limitAddressSpace(kRoom)) return 3;
        HvgOptions options;
        options.threads = 1024;
        try {
          HvgEngine engine(options);
          return 2;
        } catch (const Error& e) {
          report = e.what();
        }
        // Still usable with a count the machine can start.
        options.threads = 2;
        HvgEngine engine(options);
        const HvgResult r = engine.run(Grid(4, 4), Path{{0, 0}, {4, 0}, {4, 4}});
        report += "\nlength " + std::to_string(r.length);
        return 0;
      },
      60.0);
  ASSERT_FALSE(c.timedOut) << "HvgEngine({.threads = 1024}) hung";
  ASSERT_EQ(c.exitCode, 0) << "signal " << c.signal << ": " << c.report;
  EXPECT_NE(c.report.find("could be started"), std::string::npos) << c.report;
  EXPECT_NE(c.report.find("length 5.65"), std::string::npos) << c.report;
}

}  // namespace
}  // namespace hvg
