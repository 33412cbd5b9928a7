// hvg scen --jobs N: the CSV and paths files are the same bytes for every N, except the time
// columns (search_us, post_us), in scenario order.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_run.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

using test_cli::CliRun;
using test_cli::readText;

// The CSV without its last two columns (search_us, post_us).
std::string withoutTimes(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 2; ++k) line.erase(line.rfind(','));
    out += line + "\n";
  }
  return out;
}

size_t countLines(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  size_t n = 0;
  for (std::string l; std::getline(in, l);) n += l == line;
  return n;
}

class CliJobsTest : public test_cli::CliFixture {
 protected:
  struct Outputs {
    std::string csv;  // without the times
    std::string paths;
  };
  // scen with `jobs` jobs and the extra arguments; the outputs it wrote.
  Outputs scen(const std::string& map, const std::string& scenario, const std::string& jobs,
               std::vector<std::string> extra = {}) {
    const std::string csv = (dir_ / ("jobs" + jobs + ".csv")).string();
    const std::string paths = (dir_ / ("jobs" + jobs + ".paths")).string();
    std::vector<std::string> args{"scen", "--map", map, "--scen",  scenario, "--jobs",
                                  jobs,   "--csv", csv, "--paths", paths};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = hvg(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(" on " + jobs + " job"), std::string::npos) << r.out;
    return {withoutTimes(readText(csv)), readText(paths)};
  }
};

TEST_F(CliJobsTest, EveryMethodWritesTheSameOutputsOnOneTwoAndThreeJobs) {
  const std::string map = test::sourceDir() + "/data/Berlin_0_256.map";
  const std::string scenario = map + ".scen";
  for (const char* planner : {"astar", "jps", "theta"})
    for (const char* post : {"none", "hvg", "hvgplus", "greedy", "stringpull"}) {
      if (std::string(post) == "stringpull" && std::string(planner) == "theta") continue;
      SCOPED_TRACE(std::string(planner) + " + " + post);
      const std::vector<std::string> method{"--planner", planner, "--post", post, "--limit", "60"};
      const Outputs one = scen(map, scenario, "1", method);
      EXPECT_EQ(std::count(one.paths.begin(), one.paths.end(), '\n'), 60);
      for (const char* jobs : {"2", "3"}) {
        const Outputs many = scen(map, scenario, jobs, method);
        EXPECT_EQ(many.csv, one.csv) << jobs << " jobs";
        EXPECT_EQ(many.paths, one.paths) << jobs << " jobs";
      }
    }
}

TEST_F(CliJobsTest, SkippedRobotQueriesKeepTheirPlace) {
  // With --radius, queries whose start or goal the inflation blocks are written as "blocked"
  // between the planned ones.
  const std::string map = test::sourceDir() + "/data/Berlin_0_256.map";
  const std::vector<std::string> robot{"--radius", "1.5", "--limit", "200"};
  const Outputs one = scen(map, map + ".scen", "1", robot);
  const size_t blocked = countLines(one.paths, "blocked");
  EXPECT_GT(blocked, 0u);
  EXPECT_LT(blocked, 200u);
  const Outputs two = scen(map, map + ".scen", "2", robot);
  EXPECT_EQ(two.csv, one.csv);
  EXPECT_EQ(two.paths, one.paths);
}

TEST_F(CliJobsTest, JobsOutOfRangeIsAUsageError) {
  const std::string map = test::sourceDir() + "/data/Berlin_0_256.map";
  for (const char* jobs : {"-1", "2000", "two"}) {
    const CliRun r = hvg({"scen", "--map", map, "--scen", map + ".scen", "--jobs", jobs});
    EXPECT_EQ(r.code, 2) << jobs << ": " << r.err;
    EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  }
}

// JPS + HVG on every street map of 512 x 512, all queries: two jobs write what one job writes.
TEST_F(CliJobsTest, TwoJobsEqualOneOnEveryStreet512MapSharedMaps) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  std::vector<fs::path> maps;
  for (const auto& e : fs::directory_iterator(test::sharedMapsDir() + "/street/512"))
    if (e.path().extension() == ".map") maps.push_back(e.path());
  ASSERT_EQ(maps.size(), 30u);
  std::sort(maps.begin(), maps.end());
  for (const fs::path& map : maps) {
    SCOPED_TRACE(map.filename().string());
    const std::vector<std::string> method{"--planner", "jps", "--post", "hvg"};
    const Outputs one = scen(map.string(), map.string() + ".scen", "1", method);
    const Outputs two = scen(map.string(), map.string() + ".scen", "2", method);
    EXPECT_EQ(two.csv, one.csv);
    EXPECT_EQ(two.paths, one.paths);
    EXPECT_EQ(countLines(one.paths, "nopath"), 0u);
  }
}

}  // namespace
}  // namespace hvg
