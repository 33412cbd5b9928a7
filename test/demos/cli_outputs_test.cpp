// The command line's outputs: every output file is written whole or not at all (a temporary
// beside it, renamed once complete), so a failed run leaves no file and keeps an existing one;
// a failed write of standard output or of a file exits 1 with the reason (docs/cli.md).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli_run.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

using test_cli::CliRun;
using test_cli::readText;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

class CliOutputsTest : public test_cli::CliFixture {
 protected:
  fs::path file(const std::string& name) const { return dir_ / name; }
  std::string writeFile(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name).string();
  }
  std::string smallMap() const {
    return writeFile("m.map",
                     "type octile\nheight 4\nwidth 6\nmap\n......\n..@@..\n..@...\n......\n");
  }
  std::string smallScen() const {
    return writeFile("m.map.scen",
                     "version 1\n0\tm.map\t6\t4\t0\t0\t5\t3\t6\n0\tm.map\t6\t4\t5\t0\t0\t3\t6\n");
  }
  // The names in the test's folder besides the inputs and the captured streams.
  std::vector<std::string> strayFiles() const {
    std::vector<std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name != "m.map" && name != "m.map.scen" && name != "stdout.txt" && name != "stderr.txt")
        out.push_back(name);
    }
    return out;
  }
};

TEST_F(CliOutputsTest, ScenWithAnOutputThatCannotBeWrittenWritesNoOther) {
  const std::string map = smallMap();
  const std::string scen = smallScen();
  const CliRun r = hvg({"scen", "--map", map, "--scen", scen, "--csv", file("out.csv").string(),
                        "--paths", "/nonexistent/p"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "hvg scen: error: cannot write /nonexistent/p")) << r.err;
  EXPECT_EQ(strayFiles(), std::vector<std::string>{}) << "out.csv or a temporary was left";
  // An existing file is kept as it was.
  writeFile("out.csv", "an earlier run\n");
  EXPECT_EQ(hvg({"scen", "--map", map, "--scen", scen, "--csv", file("out.csv").string(), "--paths",
                 "/nonexistent/p"})
                .code,
            1);
  EXPECT_EQ(readText(file("out.csv")), "an earlier run\n");
  EXPECT_EQ(strayFiles(), std::vector<std::string>{"out.csv"});
}

TEST_F(CliOutputsTest, PlanWithAPictureThatCannotBeWrittenWritesNoOther) {
  const std::string map = smallMap();
  const CliRun r = hvg({"plan", "--map", map, "--start", "0,0", "--goal", "6,4", "--svg",
                        file("a.svg").string(), "--png", "/nonexistent/b.png"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "/nonexistent/b.png")) << r.err;
  EXPECT_EQ(strayFiles(), std::vector<std::string>{}) << "a.svg or a temporary was left";
}

TEST_F(CliOutputsTest, CompleteOutputsAreInPlaceWithTheUsualPermissions) {
  const std::string map = smallMap();
  const std::string scen = smallScen();
  const CliRun s =
      hvgUnder("umask 022", {"scen", "--map", map, "--scen", scen, "--csv",
                             file("out.csv").string(), "--paths", file("out.paths").string()});
  ASSERT_EQ(s.code, 0) << s.err;
  const CliRun p =
      hvgUnder("umask 027", {"plan", "--map", map, "--start", "0,0", "--goal", "6,4", "--svg",
                             file("a.svg").string(), "--png", file("b.png").string()});
  ASSERT_EQ(p.code, 0) << p.err;
  const CliRun g = hvg({"gen", "--size", "8", "--density", "20", "--out", file("g.map").string()});
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(readText(file("out.csv")).rfind("index,sx,sy", 0), 0U);
  EXPECT_EQ(readText(file("out.paths")).find("nopath"), std::string::npos);
  EXPECT_NE(readText(file("a.svg")).find("<svg"), std::string::npos);
  EXPECT_EQ(readText(file("b.png")).substr(1, 3), "PNG");
  EXPECT_EQ(readText(file("g.map")).rfind("type octile", 0), 0U);
  const auto mode = [&](const std::string& name) {
    struct stat st {};
    stat(file(name).c_str(), &st);
    return st.st_mode & 0777;
  };
  EXPECT_EQ(mode("out.csv"), 0644U);
  EXPECT_EQ(mode("a.svg"), 0640U);
  EXPECT_EQ(mode("b.png"), 0640U);
  std::vector<std::string> files = strayFiles();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"a.svg", "b.png", "g.map", "out.csv", "out.paths"}))
      << "a temporary was left";
}

TEST_F(CliOutputsTest, DevicesArePlainWritesAndTheirErrorsExitOne) {
  const std::string map = smallMap();
  const std::string scen = smallScen();
  // Written directly, never replaced by a renamed file.
  const CliRun r =
      hvg({"scen", "--map", map, "--scen", scen, "--csv", "/dev/stdout", "--paths", "/dev/null"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("index,sx,sy", 0), 0U) << r.out;
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const CliRun full =
      hvg({"scen", "--map", map, "--scen", scen, "--csv", "/dev/full", "--paths", "/dev/null"});
  EXPECT_EQ(full.code, 1);
  EXPECT_TRUE(contains(full.err, "cannot write /dev/full: No space left on device")) << full.err;
  ASSERT_EQ(stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A symbolic link to an output keeps pointing at the replaced file.
  writeFile("real.csv", "old\n");
  fs::create_symlink(file("real.csv"), file("link.csv"));
  ASSERT_EQ(hvg({"scen", "--map", map, "--scen", scen, "--csv", file("link.csv").string()}).code,
            0);
  EXPECT_TRUE(fs::is_symlink(file("link.csv")));
  EXPECT_EQ(readText(file("real.csv")).rfind("index,sx,sy", 0), 0U);
}

TEST_F(CliOutputsTest, AFailedWriteOfStandardOutputExitsOne) {
  const std::string map = smallMap();
  const std::string scen = smallScen();
  const std::vector<std::vector<std::string>> commands = {
      {"plan", "--map", map, "--start", "0,0", "--goal", "6,4"},
      {"plan", "--map", map, "--start", "0,0", "--goal", "6,4", "--json"},
      {"scen", "--map", map, "--scen", scen},
      {"gen", "--size", "8", "--density", "20", "--out", file("g.map").string()},
      {"--help"}};
  for (const std::vector<std::string>& args : commands) {
    const CliRun r = hvgUnder("exec >/dev/full", args);
    EXPECT_EQ(r.code, 1) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "cannot write standard output: No space left on device"))
        << args[0] << ": " << r.err;
  }
}

}  // namespace
}  // namespace hvg
