// Several user threads, each with its own HvgEngine and its own searches, on one shared const
// Grid (docs/concurrency.md). Run under ThreadSanitizer by scripts/tsan.sh; the answers must be
// the single-threaded ones, path for path.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "concurrency_fixture.h"
#include "hvg/domain/path_validator.h"
#include "hvg/search/planners.h"

namespace hvg {
namespace {

TEST(SharedGrid, OwnEnginesOnOneConstGridGiveTheSingleThreadedAnswers) {
  const Grid grid = test::randomGrid(96, 80, 0.2, 11);
  const std::vector<test::Query> queries = test::makeQueries(grid, 24, 5);
  constexpr int kThreads = 4;
  std::vector<std::vector<Path>> got(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Two engine threads each: the engines' pools run at the same time as the user threads.
      HvgEngine engine(test::parallelOptions(2));
      for (size_t i = 0; i < queries.size(); ++i) {
        const test::Query& q = queries[(i + static_cast<size_t>(t) * 5) % queries.size()];
        got[t].push_back(engine.run(grid, q.gridPath).path);
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (size_t i = 0; i < queries.size(); ++i) {
      const test::Query& q = queries[(i + static_cast<size_t>(t) * 5) % queries.size()];
      EXPECT_EQ(got[t][i], q.reference) << "thread " << t << " query " << i;
    }
}

TEST(SharedGrid, OwnSearchesOfEveryKindOnOneConstGrid) {
  const Grid grid = test::randomGrid(96, 80, 0.2, 12);
  const std::vector<test::Query> queries = test::makeQueries(grid, 12, 6);
  const std::vector<std::string> names = searchNames();
  // Reference answers, one search at a time.
  std::vector<std::vector<SearchResult>> expected(names.size());
  for (size_t n = 0; n < names.size(); ++n) {
    const std::unique_ptr<GridSearch> s = makeSearch(names[n], grid);
    for (const test::Query& q : queries) expected[n].push_back(s->search(q.start, q.goal));
  }
  // Every kind of search on its own thread, two threads per kind, all at once.
  std::vector<std::vector<SearchResult>> got(2 * names.size());
  std::vector<std::thread> threads;
  threads.reserve(got.size());
  for (size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] {
      const std::unique_ptr<GridSearch> s = makeSearch(names[t % names.size()], grid);
      for (const test::Query& q : queries) got[t].push_back(s->search(q.start, q.goal));
    });
  for (std::thread& th : threads) th.join();
  for (size_t t = 0; t < got.size(); ++t) {
    const size_t n = t % names.size();
    for (size_t i = 0; i < queries.size(); ++i) {
      EXPECT_EQ(got[t][i].found, expected[n][i].found) << names[n] << " query " << i;
      EXPECT_EQ(got[t][i].path, expected[n][i].path) << names[n] << " query " << i;
      EXPECT_EQ(got[t][i].expanded, expected[n][i].expanded) << names[n] << " query " << i;
    }
  }
}

TEST(SharedGrid, ValidatorAndEngineReadTheGridTogether) {
  // validatePath and the engine are pure readers of the grid: any mix may run at once.
  const Grid grid = test::randomGrid(64, 64, 0.25, 13);
  const std::vector<test::Query> queries = test::makeQueries(grid, 8, 7);
  std::vector<int> validCount(3, 0);
  std::vector<std::thread> threads;
  threads.reserve(3);
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      HvgEngine engine(test::parallelOptions(2));
      for (const test::Query& q : queries) {
        const Path out = t == 0 ? q.reference : engine.run(grid, q.gridPath).path;
        if (validatePath(grid, out).valid() && validatePath(grid, q.gridPath).valid())
          ++validCount[t];
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 3; ++t) EXPECT_EQ(validCount[t], static_cast<int>(queries.size())) << t;
}

}  // namespace
}  // namespace hvg
