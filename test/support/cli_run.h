// Running the built bin/hvg from a test: a fresh scratch folder per test, the exit code and the
// captured stdout and stderr. Header-only; the test target defines HVG_BIN_DIR.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hvg::test_cli {

/// What one run of bin/hvg gave.
struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// s as one single-quoted shell word.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A test with its own empty folder (kept when the test fails) and bin/hvg to run in it.
class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("hvg_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  /// Runs bin/hvg with args in folder `in` (default: the test's folder), capturing stdout,
  /// stderr and the exit code (-1 if it did not exit normally).
  CliRun hvg(const std::vector<std::string>& args, const std::filesystem::path& in = {}) {
    return run("", args, in);
  }

  /// As hvg(), in a subshell that first runs the commands `limits` (e.g. "ulimit -v 1000000");
  /// killed after 60 s (exit code 137) so that a hang fails the test instead of stalling it.
  CliRun hvgUnder(const std::string& limits, const std::vector<std::string>& args) {
    return run(limits, args, {});
  }

  std::filesystem::path dir_;

 private:
  CliRun run(const std::string& limits, const std::vector<std::string>& args,
             const std::filesystem::path& in) {
    std::string cmd = "cd " + quote((in.empty() ? dir_ : in).string()) + " && (";
    if (!limits.empty()) cmd += limits + " && exec timeout -s KILL 60 ";
    cmd += quote(HVG_BIN_DIR "/hvg");
    for (const std::string& a : args) cmd += " " + quote(a);
    cmd += ") >" + quote((dir_ / "stdout.txt").string()) + " 2>" +
           quote((dir_ / "stderr.txt").string());
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readText(dir_ / "stdout.txt");
    r.err = readText(dir_ / "stderr.txt");
    return r;
  }
};

}  // namespace hvg::test_cli
