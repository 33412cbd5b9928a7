#include "hvg/batch/plan_many.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include "hvg/search/planners.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

using Clock = std::chrono::steady_clock;

// What one worker owns: its search (bound to the shared grid) and its post-processor.
struct Worker {
  std::unique_ptr<GridSearch> search;
  std::unique_ptr<PostProcessor> post;
};

// The state the workers share: the next query to take, and the progress count.
struct Shared {
  Shared(const Grid& g, const std::vector<PlanQuery>& q, const PlanManyOptions& o,
         std::vector<PlanResult>& r)
      : grid(g), queries(q), options(o), results(r) {}
  const Grid& grid;
  const std::vector<PlanQuery>& queries;
  const PlanManyOptions& options;
  std::vector<PlanResult>& results;
  std::atomic<size_t> next{0};
  std::mutex progressMutex;
  size_t finished = 0;  // guarded by progressMutex
  // The first exception thrown by a caller's callback (progress, stop); the batch then stops.
  std::mutex errorMutex;
  std::exception_ptr callbackError;  // guarded by errorMutex
  std::atomic<bool> failed{false};
};

void checkOptions(const PlanManyOptions& o) {
  if (postProcessorNeedsGridPath(o.post) && isAnyAngleSearch(o.search))
    throw Error("planMany: the post-processor \"" + o.post +
                "\" takes grid paths, and the search \"" + o.search + "\" returns any-angle paths");
}

void planOne(Worker& w, const Shared& s, const PlanQuery& q, const StopCondition& stop,
             PlanResult& r) {
  const auto t0 = Clock::now();
  r.search = w.search->search(q.start, q.goal, stop);
  r.searchMicros = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  if (r.search.found && !r.search.stopped) {
    r.post = w.post->run(s.grid, r.search.path, stop);
    if (s.options.checkPaths) r.check = validatePath(s.grid, r.post.path);
  }
  if (!s.options.keepSearchPath) LatticePath().swap(r.search.path);
  r.ok = !r.search.stopped && !r.post.stopped;
  if (!r.ok) r.error = "stopped while this query was planned";
}

void reportFinished(Shared& s) {
  if (!s.options.progress) return;
  const std::lock_guard<std::mutex> lock(s.progressMutex);
  s.options.progress(++s.finished);
}

// In a catch block: keeps the first exception a callback threw, and stops the batch.
void keepCallbackError(Shared& s) {
  const std::lock_guard<std::mutex> lock(s.errorMutex);
  if (!s.callbackError) s.callbackError = std::current_exception();
  s.failed = true;
}

// Whether the batch must stop before query i: the stop condition fired, or a callback threw.
bool stopped(Shared& s, const StopCondition& stop) {
  try {
    return s.failed || stop();
  } catch (...) {
    keepCallbackError(s);
    return true;
  }
}

void work(Worker& w, Shared& s) {
  const StopCondition stop = s.options.stop;  // this worker's copy
  for (size_t i = s.next++; i < s.queries.size(); i = s.next++) {
    PlanResult& r = s.results[i];
    if (stopped(s, stop)) {
      r.error = "stopped before this query started";
      continue;
    }
    try {
      planOne(w, s, s.queries[i], stop, r);
    } catch (const std::exception& e) {
      r = PlanResult();
      r.error = e.what();
    } catch (...) {
      r = PlanResult();
      r.error = "an exception of unknown type";
    }
    try {
      reportFinished(s);
    } catch (...) {
      keepCallbackError(s);
    }
  }
}

unsigned workerCount(unsigned jobs, size_t queries) {
  unsigned n = jobs != 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<size_t>(n, std::max<size_t>(queries, 1)));
}

}  // namespace

std::vector<PlanResult> planMany(const Grid& grid, const std::vector<PlanQuery>& queries,
                                 const PlanManyOptions& options) {
  checkOptions(options);
  // Every worker's objects are made here, first, so that a bad name or option throws before
  // any thread starts.
  std::vector<Worker> workers(workerCount(options.jobs, queries.size()));
  for (Worker& w : workers) {
    w.search = makeSearch(options.search, grid, options.weight);
    w.post = makePostProcessor(options.post, options.postOptions);
  }
  std::vector<PlanResult> results(queries.size());
  Shared shared(grid, queries, options, results);
  std::vector<std::thread> threads;
  threads.reserve(workers.size() - 1);
  try {
    for (size_t k = 1; k < workers.size(); ++k)
      threads.emplace_back([&workers, &shared, k] { work(workers[k], shared); });
  } catch (const std::system_error&) {
    // No more threads: the ones started and the caller share the queries.
  }
  work(workers[0], shared);
  for (std::thread& t : threads) t.join();
  if (shared.callbackError) std::rethrow_exception(shared.callbackError);
  return results;
}

}  // namespace hvg
