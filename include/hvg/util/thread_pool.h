// A fixed pool of worker threads with a blocking parallel-for. The threads are created once, in
// the constructor, and reused by every call; the calling thread takes part in the work. Idle
// workers sleep on a condition variable (they never spin: a spinning worker takes a core from the
// caller or from other processes), so callers fan out only jobs large enough to pay for a wake-up
// (docs/concurrency.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "hvg/util/cxx_standard.h"

namespace hvg {

/// A fixed set of worker threads, created once, that run parallelFor loops.
class ThreadPool {
 public:
  /// A pool that runs parallelFor on `threads` threads in all: the caller and threads - 1
  /// workers. 0 means std::thread::hardware_concurrency() (at least 1). Throws hvg::Error naming
  /// how many threads could be started if the system refuses one (its limit on threads or
  /// memory for their stacks); the workers that had started are stopped and joined first.
  explicit ThreadPool(unsigned threads = 0);
  /// Stops and joins the workers (after the running parallelFor, if any, has finished).
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads taking part in a parallelFor (workers + the caller).
  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  /// Calls body(lo, hi) on consecutive chunks [lo, hi) of at most `chunk` indices covering
  /// [begin, end), spread over the pool's threads, and returns when all are done. The first
  /// exception thrown by a chunk (the one with the lowest index among those that threw) is
  /// rethrown here; once a chunk has thrown, chunks not yet started are skipped. A call made from
  /// inside a body, or with a single thread or chunk, runs on the calling thread in order.
  /// Concurrent calls from several threads are served one at a time.
  void parallelFor(size_t begin, size_t end, size_t chunk,
                   const std::function<void(size_t, size_t)>& body);

 private:
  struct Job {
    const std::function<void(size_t, size_t)>* body = nullptr;
    size_t begin = 0;
    size_t end = 0;
    size_t chunk = 1;
    size_t chunks = 0;
  };

  void workerLoop();
  /// Wakes every worker to stop and joins them.
  void stopWorkers();
  /// Takes chunks of the current job until none is left; returns when this thread is out of work.
  void work(const Job& job);

  std::vector<std::thread> workers_;
  std::mutex callMutex_;  // one parallelFor at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  Job job_;
  std::atomic<unsigned long long> generation_{0};  // bumped (under mutex_) for every job
  size_t nextChunk_ = 0;                           // guarded by mutex_
  std::atomic<unsigned> busyWorkers_{0};           // workers inside work(); changed under mutex_
  size_t failedChunk_ = 0;
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace hvg
