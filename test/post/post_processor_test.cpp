// The contract of every post-processor of makePostProcessor, run by name: valid output, never
// longer, ends kept, bad input an hvg::Error; and each name gives what its own function gives.
#include "hvg/post/post_processor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hvg/post/greedy.h"
#include "hvg/post/string_pull.h"
#include "hvg/search/astar.h"
#include "hvg/search/planners.h"
#include "hvg/search/theta_star.h"
#include "hvg/util/error.h"
#include "support/post_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// Lattice points joined by horizontal, vertical or 45-degree segments.
bool isGridPath(const Path& path) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double dx = std::fabs(path[i].x - path[i - 1].x);
    const double dy = std::fabs(path[i].y - path[i - 1].y);
    if (!isLattice(path[i]) || !(dx == 0 || dy == 0 || dx == dy)) return false;
  }
  return path.empty() || isLattice(path.front());
}

class EveryPostProcessor : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPostProcessor, ValidNeverLongerEndsKeptOnRandomGrids) {
  const std::string name = GetParam();
  const std::unique_ptr<PostProcessor> post = makePostProcessor(name);
  EXPECT_EQ(post->name(), name);
  int rejected = 0;  // any-angle paths refused by a post-processor of grid paths
  const int paths = test::forRandomGridPaths(2024, 40, 5, [&](const test::RandomGridPath& q) {
    const PostResult r = post->run(q.grid, q.gridPath);
    test::expectValidPostPath(q.grid, q.gridPath, r.path, name + " on A*'s path");
    EXPECT_GE(r.length, q.optimum - 1e-9);
    EXPECT_DOUBLE_EQ(r.length, pathLength(r.path));
    EXPECT_DOUBLE_EQ(r.inputLength, pathLength(q.gridPath));
    EXPECT_GE(r.micros, 0.0);
    const Path anyAngle = toPath(ThetaStar(q.grid).search(q.start, q.goal).path);
    if (!postProcessorNeedsGridPath(name)) {
      test::expectValidPostPath(q.grid, anyAngle, post->run(q.grid, anyAngle).path,
                                name + " on Theta*'s path");
    } else if (!isGridPath(anyAngle) && anyAngle.size() > 2) {
      // (stringPull returns a path of two points as it is, whatever its direction.)
      EXPECT_THROW(post->run(q.grid, anyAngle), Error);
      ++rejected;
    }
  });
  EXPECT_GT(paths, 120);
  if (postProcessorNeedsGridPath(name)) {
    EXPECT_GT(rejected, 20);
  }
}

TEST_P(EveryPostProcessor, AFiredStopGivesAValidPathNeverLonger) {
  const std::string name = GetParam();
  const std::unique_ptr<PostProcessor> post = makePostProcessor(name);
  const StopCondition fired = StopCondition::after(0);
  int stopped = 0;
  const int paths = test::forRandomGridPaths(31, 20, 3, [&](const test::RandomGridPath& q) {
    const PostResult r = post->run(q.grid, q.gridPath, fired);
    test::expectValidPostPath(q.grid, q.gridPath, r.path, name + " stopped");
    stopped += r.stopped;
    // Never stopped: the full answer.
    EXPECT_FALSE(post->run(q.grid, q.gridPath, StopCondition()).stopped);
  });
  EXPECT_GT(paths, 30);
  if (name == "none") {
    EXPECT_EQ(stopped, 0);  // nothing to stop
  } else {
    EXPECT_GT(stopped, 0);
  }
}

TEST_P(EveryPostProcessor, BadInputIsAnHvgError) {
  const std::unique_ptr<PostProcessor> post = makePostProcessor(GetParam());
  const Grid g = gridFromRows({"...", ".@.", "..."});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(post->run(g, Path{}), Error);
  EXPECT_THROW(post->run(g, LatticePath{}), Error);
  EXPECT_THROW(post->run(g, Path{{0, 0}, {3, 3}}), Error);              // through the blocked cell
  EXPECT_THROW(post->run(g, Path{{0, 0}, {4, 0}}), Error);              // leaves the map
  EXPECT_THROW(post->run(g, Path{{-1, 0}, {0, 0}}), Error);             // starts outside
  EXPECT_THROW(post->run(g, Path{{0, 0}, {nan, 1}, {0, 2}}), Error);    // not a number
  EXPECT_THROW(post->run(g, Path{{0, 0}, {1, 0}, {1.5, 1.5}}), Error);  // inside the blocked cell
  // The object is still usable after an error.
  const Path ok{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}};
  test::expectValidPostPath(g, ok, post->run(g, ok).path, GetParam());
}

TEST_P(EveryPostProcessor, OnePointGivesThatPoint) {
  const std::unique_ptr<PostProcessor> post = makePostProcessor(GetParam());
  const Grid g(4, 4);
  const PostResult r = post->run(g, Path{{1, 2}});
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.path.front(), (Point{1, 2}));
  EXPECT_EQ(r.length, 0.0);
}

TEST_P(EveryPostProcessor, ReusedAcrossGridsGivesWhatAFreshOneGives) {
  const std::unique_ptr<PostProcessor> reused = makePostProcessor(GetParam());
  std::mt19937_64 rng(5);
  for (int map = 0; map < 12; ++map) {
    const Grid g = test::randomGrid(20 + map, 30 - map, 0.25, rng());
    AStar astar(g);
    const Vertex s = test::randomVertexTouchingFree(g, rng);
    const Vertex t = test::randomVertexTouchingFree(g, rng);
    const SearchResult r = astar.search(s, t);
    if (!r.found) continue;
    EXPECT_EQ(reused->run(g, r.path).path, makePostProcessor(GetParam())->run(g, r.path).path);
  }
}

INSTANTIATE_TEST_SUITE_P(PostProcessors, EveryPostProcessor,
                         ::testing::ValuesIn(postProcessorNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(PostProcessorNames, TheCommandLineNamesInAFixedOrder) {
  EXPECT_EQ(postProcessorNames(),
            (std::vector<std::string>{"none", "hvg", "hvgplus", "greedy", "stringpull"}));
  EXPECT_TRUE(postProcessorNeedsGridPath("stringpull"));
  EXPECT_FALSE(postProcessorNeedsGridPath("hvg"));
  EXPECT_THROW(postProcessorNeedsGridPath("bogus"), Error);
}

TEST(PostProcessorNames, UnknownNameListsTheValidOnes) {
  try {
    makePostProcessor("taut");
    FAIL() << "no error for an unknown name";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"taut\""), std::string::npos) << what;
    for (const std::string& name : postProcessorNames())
      EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

TEST(PostProcessorNames, HvgPlusOptionsAreChecked) {
  PostOptions o;
  o.plus.tile = 0;
  EXPECT_THROW(makePostProcessor("hvgplus", o), Error);
  EXPECT_NO_THROW(makePostProcessor("hvg", o));  // hvg ignores hvgplus's options
}

// Each name gives exactly what the function or class it wraps gives, with its statistics.
TEST(PostProcessorFamily, EachNameIsItsOwnFunction) {
  const Grid g = test::randomGrid(48, 40, 0.3, 77);
  std::mt19937_64 rng(3);
  AStar astar(g);
  HvgEngine engine;
  HvgPlus plus;
  PostOptions recording;
  recording.hvg.recordGraph = true;
  const auto hvgPost = makePostProcessor("hvg", recording);
  const auto plusPost = makePostProcessor("hvgplus");
  const auto greedy = makePostProcessor("greedy");
  const auto pull = makePostProcessor("stringpull");
  const auto none = makePostProcessor("none");
  int checked = 0;
  for (int q = 0; q < 20; ++q) {
    const SearchResult r = astar.search(test::randomVertexTouchingFree(g, rng),
                                        test::randomVertexTouchingFree(g, rng));
    if (!r.found) continue;
    ++checked;
    const Path in = toPath(r.path);
    const HvgResult h = engine.run(g, in);
    const PostResult ph = hvgPost->run(g, in);
    EXPECT_EQ(ph.path, h.path);
    EXPECT_TRUE(ph.hasHvgStats);
    EXPECT_FALSE(ph.hasPlusStats);
    EXPECT_EQ(ph.hvg.graphVertices, h.stats.graphVertices);
    EXPECT_EQ(ph.graph.vertices.size(), h.stats.graphVertices);
    const PostResult pp = plusPost->run(g, in);
    EXPECT_EQ(pp.path, plus.run(g, in).path);
    EXPECT_TRUE(pp.hasHvgStats && pp.hasPlusStats);
    EXPECT_EQ(pp.plus.improved, plus.lastStats().improved);
    EXPECT_EQ(greedy->run(g, in).path, greedySmooth(g, in));
    EXPECT_EQ(pull->run(g, in).path, stringPull(g, in));
    EXPECT_FALSE(greedy->run(g, in).hasHvgStats);
    EXPECT_EQ(none->run(g, in).path, in);
  }
  EXPECT_GT(checked, 10);
}

TEST(SearchNames, AnyAngleSearchesAreTheOnesWithoutGridPaths) {
  const Grid g = test::randomGrid(30, 30, 0.2, 11);
  std::mt19937_64 rng(8);
  int anyAnglePaths = 0;
  for (int q = 0; q < 10; ++q) {
    const Vertex s = test::randomVertexTouchingFree(g, rng);
    const Vertex t = test::randomVertexTouchingFree(g, rng);
    for (const std::string& name : searchNames()) {
      const SearchResult r = makeSearch(name, g)->search(s, t);
      const bool gridPath = isGridPath(toPath(r.path));
      if (!isAnyAngleSearch(name)) {
        EXPECT_TRUE(gridPath) << name;
      }
      anyAnglePaths += !gridPath;
    }
  }
  EXPECT_GT(anyAnglePaths, 0);
  EXPECT_TRUE(isAnyAngleSearch("anya"));
  EXPECT_FALSE(isAnyAngleSearch("jps"));
  EXPECT_THROW(isAnyAngleSearch("bogus"), Error);
}

}  // namespace
}  // namespace hvg
