#include "hvg/util/thread_pool.h"

#include <string>

#include "hvg/util/error.h"

namespace hvg {

namespace {
// True on a pool's worker threads and on a caller while it runs chunks: nested calls run inline.
thread_local bool tInsidePool = false;
}  // namespace

ThreadPool::ThreadPool(unsigned threads) {
  if (threads == 0) threads = std::thread::hardware_concurrency();
  if (threads == 0) threads = 1;
  workers_.reserve(threads - 1);
  try {
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
  } catch (const std::exception& e) {
    // The workers that started wait on wake_: they must be stopped and joined before the
    // members they use are destroyed.
    const size_t started = workers_.size() + 1;
    stopWorkers();
    throw Error("thread pool: only " + std::to_string(started) + " of the " +
                std::to_string(threads) + " threads asked for could be started (the caller and " +
                std::to_string(started - 1) + " workers; the next failed: " + e.what() +
                "); ask for fewer threads");
  }
}

ThreadPool::~ThreadPool() {
  std::lock_guard<std::mutex> call(callMutex_);
  stopWorkers();
}

void ThreadPool::stopWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
  workers_.clear();
}

void ThreadPool::workerLoop() {
  tInsidePool = true;
  unsigned long long seen = 0;
  while (true) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const Job job = job_;
    ++busyWorkers_;
    lock.unlock();
    work(job);
    lock.lock();
    if (--busyWorkers_ == 0) done_.notify_all();
  }
}

void ThreadPool::work(const Job& job) {
  while (true) {
    size_t index = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (nextChunk_ >= job.chunks) return;
      index = nextChunk_++;
    }
    const size_t lo = job.begin + index * job.chunk;
    const size_t hi = job.end - lo > job.chunk ? lo + job.chunk : job.end;
    try {
      (*job.body)(lo, hi);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_ || index < failedChunk_) {
        error_ = std::current_exception();
        failedChunk_ = index;
      }
      nextChunk_ = job.chunks;  // skip the chunks not started yet
    }
  }
}

void ThreadPool::parallelFor(size_t begin, size_t end, size_t chunk,
                             const std::function<void(size_t, size_t)>& body) {
  if (end <= begin) return;
  if (chunk == 0) chunk = 1;
  const size_t chunks = (end - begin + chunk - 1) / chunk;
  if (workers_.empty() || chunks == 1 || tInsidePool) {
    for (size_t lo = begin; lo < end; lo += chunk) body(lo, end - lo > chunk ? lo + chunk : end);
    return;
  }
  std::lock_guard<std::mutex> call(callMutex_);
  Job job;
  job.body = &body;
  job.begin = begin;
  job.end = end;
  job.chunk = chunk;
  job.chunks = chunks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    nextChunk_ = 0;
    error_ = nullptr;
    failedChunk_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  tInsidePool = true;
  work(job);
  tInsidePool = false;
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busyWorkers_ == 0; });
    error = error_;
    error_ = nullptr;
    job_ = Job{};
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace hvg
