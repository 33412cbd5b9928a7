// Several user threads sharing ONE HvgEngine (docs/concurrency.md: allowed; the calls' parallel
// phases take turns on the engine's pool). Run under ThreadSanitizer by scripts/tsan.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "concurrency_fixture.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

TEST(SharedEngine, ConcurrentRunsGiveTheSingleThreadedAnswers) {
  const Grid grid = test::randomGrid(96, 80, 0.2, 21);
  const std::vector<test::Query> queries = test::makeQueries(grid, 20, 8);
  HvgEngine engine(test::parallelOptions(3));
  constexpr int kThreads = 4;
  std::vector<std::vector<Path>> got(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = 0; i < queries.size(); ++i)
        got[t].push_back(engine.run(grid, queries[(i * 3 + t) % queries.size()].gridPath).path);
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (size_t i = 0; i < queries.size(); ++i)
      EXPECT_EQ(got[t][i], queries[(i * 3 + t) % queries.size()].reference)
          << "thread " << t << " query " << i;
}

TEST(SharedEngine, OneThreadsBadInputDoesNotDisturbTheOthers) {
  const Grid grid = test::randomGrid(64, 64, 0.2, 22);
  const std::vector<test::Query> queries = test::makeQueries(grid, 10, 9);
  HvgEngine engine(test::parallelOptions(2));
  std::atomic<int> errors{0};
  std::vector<std::vector<Path>> got(2);
  std::thread bad([&] {
    // A path straight through the whole map: invalid on a 20% blocked map.
    const Path through = {{0.0, 0.0}, {64.0, 64.0}, {0.0, 64.0}};
    for (int i = 0; i < 30; ++i) {
      try {
        engine.run(grid, through);
      } catch (const Error&) {
        ++errors;
      }
    }
  });
  std::thread good([&] {
    for (const test::Query& q : queries) got[0].push_back(engine.run(grid, q.gridPath).path);
  });
  bad.join();
  good.join();
  EXPECT_EQ(errors.load(), 30);
  for (size_t i = 0; i < queries.size(); ++i) EXPECT_EQ(got[0][i], queries[i].reference) << i;
}

TEST(SharedEngine, DifferentGridsThroughOneEngine) {
  // The engine keeps nothing of a grid between calls: two threads, two maps, one engine.
  const Grid a = test::randomGrid(60, 50, 0.15, 23);
  const Grid b = test::randomGrid(50, 60, 0.3, 24);
  const std::vector<test::Query> qa = test::makeQueries(a, 10, 10);
  const std::vector<test::Query> qb = test::makeQueries(b, 10, 11);
  HvgEngine engine(test::parallelOptions(2));
  std::vector<Path> ga;
  std::vector<Path> gb;
  std::thread ta([&] {
    for (const test::Query& q : qa) ga.push_back(engine.run(a, q.gridPath).path);
  });
  std::thread tb([&] {
    for (const test::Query& q : qb) gb.push_back(engine.run(b, q.gridPath).path);
  });
  ta.join();
  tb.join();
  for (size_t i = 0; i < qa.size(); ++i) EXPECT_EQ(ga[i], qa[i].reference) << i;
  for (size_t i = 0; i < qb.size(); ++i) EXPECT_EQ(gb[i], qb[i].reference) << i;
}

}  // namespace
}  // namespace hvg
