// bin/hvg under resource limits set by the shell (ulimit) in the child it runs in: a clear
// error and exit code 1, never a hang (label "resource": not run under the sanitizers, whose
// runtimes need more address space than these limits leave).
#include <gtest/gtest.h>

#include <string>

#include "support/cli_run.h"
#include "support/test_support.h"

namespace hvg {
namespace {

using test_cli::CliRun;

class CliLimitsTest : public test_cli::CliFixture {};

TEST_F(CliLimitsTest, ThreadsThatCannotStartAreAnError) {
  // 1 GB of address space holds about 120 thread stacks of 8 MiB, not 1024.
  const std::string map = test::sourceDir() + "/data/Berlin_0_256.map";
  const CliRun r = hvgUnder("ulimit -v 1000000", {"plan", "--map", map, "--start", "1,1", "--goal",
                                                  "200,200", "--threads", "1024"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("hvg plan: error: thread pool: only "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of the 1024 threads asked for could be started"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(CliLimitsTest, AMapThatNeverEndsIsABadInputNotOutOfMemory) {
  // /dev/zero is not a map: refused from its first bytes, well within 2 GB of address space.
  const CliRun r = hvgUnder("ulimit -v 2000000",
                            {"plan", "--map", "/dev/zero", "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("hvg plan: error: /dev/zero: not an image"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hvg
