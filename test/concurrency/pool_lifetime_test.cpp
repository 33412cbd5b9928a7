// The thread pool's edges (docs/concurrency.md): an exception of any type inside a task reaches
// the caller and leaves the pool usable; a pool destroyed while idle (workers asleep on the
// condition variable), right after a job (workers still waking for it or going back to sleep)
// and while another thread's parallelFor is running.
// Run under ThreadSanitizer by scripts/tsan.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hvg/util/error.h"
#include "hvg/util/thread_pool.h"

namespace hvg {
namespace {

TEST(PoolLifetime, AnExceptionOfAnyTypeReachesTheCallerAndThePoolGoesOn) {
  ThreadPool pool(3);
  for (int round = 0; round < 20; ++round) {
    // hvg::Error, a type not derived from std::exception, and one thrown on a worker only.
    EXPECT_THROW(pool.parallelFor(0, 64, 1,
                                  [&](size_t lo, size_t) {
                                    if (lo == 40) throw Error("task 40");
                                  }),
                 Error);
    EXPECT_THROW(pool.parallelFor(0, 64, 1,
                                  [&](size_t lo, size_t) {
                                    if (lo % 16 == 3) throw 7;
                                  }),
                 int);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<bool> threwOnWorker{false};
    try {
      pool.parallelFor(0, 256, 1, [&](size_t, size_t) {
        if (std::this_thread::get_id() != caller && !threwOnWorker.exchange(true))
          throw std::runtime_error("worker");
        std::this_thread::sleep_for(std::chrono::microseconds(20));
      });
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "worker");
    }
    // Afterwards every index is still covered once.
    std::vector<std::atomic<int>> hits(300);
    pool.parallelFor(0, hits.size(), 7, [&](size_t lo, size_t hi) {
      for (size_t i = lo; i < hi; ++i) ++hits[i];
    });
    for (size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), 1) << round << " " << i;
  }
}

TEST(PoolLifetime, DestroyedWhileIdle) {
  for (unsigned threads : {2U, 4U}) {
    auto pool = std::make_unique<ThreadPool>(threads);
    std::atomic<int> sum{0};
    pool->parallelFor(0, 100, 1, [&](size_t lo, size_t) { sum += static_cast<int>(lo); });
    // Long enough for every worker to be back asleep on the condition variable.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    pool.reset();
    EXPECT_EQ(sum.load(), 4950);
  }
}

TEST(PoolLifetime, DestroyedRightAfterAJobWhileWorkersReturnToSleep) {
  for (int round = 0; round < 200; ++round) {
    ThreadPool pool(3);
    std::atomic<int> n{0};
    pool.parallelFor(0, 8, 1, [&](size_t, size_t) { ++n; });
    ASSERT_EQ(n.load(), 8);
  }  // destroyed at once: a worker may still be waking for the job or going back to sleep
}

TEST(PoolLifetime, DestroyedByAnotherThreadWhileAJobRuns) {
  // The destructor waits for the running parallelFor (thread_pool.h), then joins the workers.
  for (int round = 0; round < 20; ++round) {
    auto pool = std::make_unique<ThreadPool>(3);
    std::atomic<bool> started{false};
    std::atomic<bool> release{false};
    std::atomic<int> done{0};
    std::thread user([&] {
      pool->parallelFor(0, 12, 1, [&](size_t, size_t) {
        started = true;
        while (!release) std::this_thread::yield();
        ++done;
      });
    });
    while (!started) std::this_thread::yield();
    std::atomic<bool> destroyed{false};
    std::thread killer([&] {
      pool.reset();
      destroyed = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    EXPECT_FALSE(destroyed.load()) << "the destructor did not wait for the running job";
    release = true;
    user.join();
    killer.join();
    EXPECT_TRUE(destroyed.load());
    EXPECT_EQ(done.load(), 12);
  }
}

}  // namespace
}  // namespace hvg
