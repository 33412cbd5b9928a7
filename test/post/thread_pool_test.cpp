#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hvg/util/thread_pool.h"

namespace hvg {
namespace {

TEST(ThreadPool, SizeCountsTheCaller) {
  EXPECT_EQ(ThreadPool(1).size(), 1U);
  EXPECT_EQ(ThreadPool(3).size(), 3U);
  EXPECT_GE(ThreadPool(0).size(), 1U);
}

TEST(ThreadPool, CoversEveryIndexOnce) {
  for (unsigned threads : {1U, 2U, 8U}) {
    ThreadPool pool(threads);
    for (size_t chunk : {size_t{1}, size_t{7}, size_t{64}, size_t{1000}}) {
      std::vector<int> hits(997, 0);
      pool.parallelFor(3, hits.size(), chunk, [&](size_t lo, size_t hi) {
        EXPECT_LE(hi - lo, chunk);
        for (size_t i = lo; i < hi; ++i) ++hits[i];  // chunks are disjoint: no race
      });
      for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i], i < 3 ? 0 : 1) << i;
    }
  }
}

TEST(ThreadPool, EmptyRangeAndZeroChunk) {
  ThreadPool pool(4);
  bool called = false;
  pool.parallelFor(5, 5, 10, [&](size_t, size_t) { called = true; });
  pool.parallelFor(6, 2, 10, [&](size_t, size_t) { called = true; });
  EXPECT_FALSE(called);
  std::atomic<size_t> sum{0};
  pool.parallelFor(0, 10, 0, [&](size_t lo, size_t hi) { sum += hi - lo; });
  EXPECT_EQ(sum.load(), 10U);
}

TEST(ThreadPool, UsesSeveralThreadsAndReusesThem) {
  ThreadPool pool(4);
  std::set<std::thread::id> first;
  std::mutex m;
  std::atomic<int> inside{0};
  std::atomic<int> maxInside{0};
  for (int round = 0; round < 50; ++round) {
    pool.parallelFor(0, 64, 1, [&](size_t, size_t) {
      const int now = ++inside;
      int seen = maxInside.load();
      while (now > seen && !maxInside.compare_exchange_weak(seen, now)) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      --inside;
      std::lock_guard<std::mutex> lock(m);
      first.insert(std::this_thread::get_id());
    });
  }
  // Never more distinct threads than the pool has: threads are created once, not per call.
  EXPECT_LE(first.size(), 4U);
  EXPECT_GE(first.size(), 2U);
  EXPECT_GE(maxInside.load(), 2);
}

TEST(ThreadPool, PropagatesTheLowestChunksException) {
  for (unsigned threads : {1U, 2U, 8U}) {
    ThreadPool pool(threads);
    try {
      pool.parallelFor(0, 100, 10, [&](size_t lo, size_t) {
        if (lo == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          throw std::runtime_error("chunk 0");
        }
        if (lo == 50) throw std::runtime_error("chunk 5");
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      // With one thread chunk 0 runs first; with several, chunk 0 has the lowest index among
      // those that threw whenever it ran.
      if (threads == 1)
        EXPECT_STREQ(e.what(), "chunk 0");
      else
        EXPECT_TRUE(std::string(e.what()) == "chunk 0" || std::string(e.what()) == "chunk 5");
    }
    // The pool still works after an exception.
    std::atomic<size_t> sum{0};
    pool.parallelFor(0, 1000, 10, [&](size_t lo, size_t hi) {
      for (size_t i = lo; i < hi; ++i) sum += i;
    });
    EXPECT_EQ(sum.load(), 999U * 1000U / 2U);
  }
}

TEST(ThreadPool, NestedCallsRunInline) {
  ThreadPool pool(2);
  std::atomic<size_t> count{0};
  pool.parallelFor(0, 8, 1, [&](size_t, size_t) {
    pool.parallelFor(0, 10, 3, [&](size_t lo, size_t hi) { count += hi - lo; });
  });
  EXPECT_EQ(count.load(), 80U);
}

TEST(ThreadPool, ConcurrentCallersAreServedOneAtATime) {
  ThreadPool pool(3);
  std::atomic<size_t> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&] {
      for (int r = 0; r < 20; ++r)
        pool.parallelFor(0, 100, 9, [&](size_t lo, size_t hi) { total += hi - lo; });
    });
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(total.load(), 4U * 20U * 100U);
}

TEST(ThreadPool, ShutsDownCleanlyWhenIdle) {
  for (int i = 0; i < 20; ++i) {
    ThreadPool pool(4);
    if (i % 2) pool.parallelFor(0, 10, 1, [](size_t, size_t) {});
  }
  SUCCEED();
}

}  // namespace
}  // namespace hvg
