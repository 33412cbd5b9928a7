// The fuzz targets' properties (fuzz_properties.h) in the normal suite: every seed of
// test/fuzz/corpus/fuzz_<name>/ and every input a fuzzer crashed on, kept in
// test/fuzz/regressions/fuzz_<name>/, must pass its target's check. A new target adds one line
// to kTargets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_properties.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

using Check = std::string (*)(const uint8_t*, size_t);

struct Target {
  const char* name;
  Check check;
};

const Target kTargets[] = {
    {"fuzz_movingai_map", fuzz::checkMovingAiMap},
    {"fuzz_movingai_scen", fuzz::checkMovingAiScen},
    {"fuzz_image", fuzz::checkImage},
    {"fuzz_engine", fuzz::checkEngine},
    {"fuzz_ros_map", fuzz::checkRosMap},
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string runCheck(Check check, const std::string& bytes) {
  return check(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

/// Runs check on every file of test/fuzz/<folder>/<target>/; returns how many there were.
size_t replay(const Target& target, const char* folder) {
  const fs::path dir = fs::path(HVG_SOURCE_DIR) / "test/fuzz" / folder / target.name;
  if (!fs::is_directory(dir)) return 0;
  size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    ++n;
    EXPECT_EQ(runCheck(target.check, slurp(e.path())), "") << e.path();
  }
  return n;
}

TEST(FuzzerRegressions, SeedsAndCrashInputsPassEveryTargetsProperty) {
  for (const Target& t : kTargets) {
    EXPECT_GE(replay(t, "corpus"), 3U) << t.name << " seeds";
    replay(t, "regressions");  // every input a fuzzer failed on (docs/testing.md)
  }
}

TEST(FuzzerRegressions, EngineInputsDecodeAsDocumented) {
  const uint8_t walk[] = {3, 3, 0, 0, 1, 1, 0};  // 4 x 4 free grid, a walk (1, 1) -> (2, 1)
  EXPECT_EQ(fuzz::checkEngine(walk, sizeof walk), "");
  const fuzz::EngineInput in = fuzz::decodeEngineInput(walk, sizeof walk);
  ASSERT_EQ(in.grid.width(), 4);
  ASSERT_EQ(in.grid.height(), 4);
  ASSERT_EQ(in.path.size(), 2U);
  EXPECT_EQ(in.path[0], (Point{1, 1}));
  EXPECT_EQ(in.path[1], (Point{2, 1}));
  EXPECT_TRUE(in.lattice);
  // Points mode, one blocked cell (index 5 = cell (1, 1)) and a segment straight through it.
  const uint8_t through[] = {3, 3, 1, 5, 1, 4, 4, 12, 12};  // (0, 0) -> (2, 2)
  const fuzz::EngineInput bad = fuzz::decodeEngineInput(through, sizeof through);
  ASSERT_TRUE(bad.grid.blocked(1, 1));
  ASSERT_EQ(bad.path.size(), 2U);
  EXPECT_EQ(bad.path[1], (Point{2, 2}));
  EXPECT_FALSE(validatePath(bad.grid, bad.path).valid());
  EXPECT_EQ(fuzz::checkEngine(through, sizeof through), "");  // the engine refuses it
}

}  // namespace
}  // namespace hvg
