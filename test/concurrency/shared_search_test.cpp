// One search object used by two threads at once (docs/concurrency.md: not allowed): the second
// call gets an hvg::Error naming the search, and the call already running finishes with the
// answer it would have given alone. Runs under TSan and ASan in CI (scripts/tsan.sh).
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "hvg/util/stop.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// A gate the running search waits at (inside its stop condition) until the test opens it.
class Gate {
 public:
  void arriveAndWait() {
    std::unique_lock<std::mutex> lock(m_);
    arrived_ = true;
    cv_.notify_all();
    cv_.wait(lock, [&] { return open_; });
  }
  void waitForArrival() {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return arrived_; });
  }
  void open() {
    std::lock_guard<std::mutex> lock(m_);
    open_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool arrived_ = false;
  bool open_ = false;
};

TEST(SharedSearch, ASecondConcurrentCallThrowsAndTheFirstIsUndisturbed) {
  const Grid grid = test::randomGrid(96, 80, 0.25, 5);
  const Vertex s{1, 1}, g{94, 78};
  for (const std::string& name : searchNames()) {
    SCOPED_TRACE(name);
    const SearchResult alone = makeSearch(name, grid)->search(s, g);
    ASSERT_TRUE(alone.found);
    auto search = makeSearch(name, grid);
    Gate gate;
    std::atomic<bool> waited{false};
    SearchResult first;
    std::thread runner([&] {
      // The first check of the condition blocks the search inside its loop until the gate opens.
      first = search->search(s, g, StopCondition([&] {
                               if (!waited.exchange(true)) gate.arriveAndWait();
                               return false;
                             }));
    });
    gate.waitForArrival();
    std::string message;
    try {
      search->search(s, g);
    } catch (const Error& e) {
      message = e.what();
    }
    gate.open();
    runner.join();
    EXPECT_NE(message.find(name + ": search() called while another call"), std::string::npos)
        << message;
    EXPECT_EQ(first.path, alone.path);
    EXPECT_EQ(first.length, alone.length);
    EXPECT_EQ(first.expanded, alone.expanded);
    // The flag is released after a normal call and after a call that threw.
    EXPECT_EQ(search->search(s, g).path, alone.path);
    EXPECT_THROW(search->search({-1, 0}, g), Error);
    EXPECT_EQ(search->search(s, g).path, alone.path);
  }
}

TEST(SharedSearch, ThreadsCallingOneObjectGetTheAnswerOrAnError) {
  const Grid grid = test::randomGrid(64, 64, 0.3, 9);
  std::mt19937_64 rng(3);
  std::vector<std::pair<Vertex, Vertex>> queries;
  queries.reserve(40);
  for (int q = 0; q < 40; ++q)
    queries.push_back(
        {test::randomVertexTouchingFree(grid, rng), test::randomVertexTouchingFree(grid, rng)});
  for (const std::string& name : searchNames()) {
    SCOPED_TRACE(name);
    std::vector<SearchResult> expected;
    expected.reserve(queries.size());
    auto reference = makeSearch(name, grid);
    for (const auto& [a, b] : queries) expected.push_back(reference->search(a, b));
    auto shared = makeSearch(name, grid);
    std::atomic<int> answered{0}, refused{0}, wrong{0};
    std::vector<std::thread> threads;
    threads.reserve(4);
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (int round = 0; round < 5; ++round)
          for (size_t q = 0; q < queries.size(); ++q) {
            const size_t k = (q + static_cast<size_t>(t) * 7) % queries.size();
            try {
              const SearchResult r = shared->search(queries[k].first, queries[k].second);
              ++answered;
              if (r.path != expected[k].path || r.length != expected[k].length) ++wrong;
            } catch (const Error&) {
              ++refused;
            }
          }
      });
    for (std::thread& th : threads) th.join();
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_EQ(answered.load() + refused.load(), 4 * 5 * static_cast<int>(queries.size()));
    EXPECT_GT(answered.load(), 0);
  }
}

}  // namespace
}  // namespace hvg
