// The thread pool's hand-off cost and HVG's parallelThreshold, measured side by side (Google
// Benchmark; wall time, so run it on an otherwise idle machine).
//   BM_ParallelFor/<items>/<threads>: one parallelFor over `items` cheap items (8 chunks).
//   BM_HvgThreshold/<size>/<threshold>/<threads>: HVG on 4 fixed A* paths across a random
//     size x size map with 40 % blocked cells (randomMap seed 0), threshold 0 = never parallel.
// Usage: thread_pool_bench [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "hvg/domain/random_map.h"
#include "hvg/engine/hvg.h"
#include "hvg/search/astar.h"
#include "hvg/util/thread_pool.h"
#include "support/bench_support.h"

namespace {

void BM_ParallelFor(benchmark::State& state) {
  const auto items = static_cast<size_t>(state.range(0));
  hvg::ThreadPool pool(static_cast<unsigned>(state.range(1)));
  std::vector<double> data(items + 1, 1.0);
  std::vector<double> sums(8, 0.0);
  const size_t chunk = (items + 8) / 8;
  for (auto _ : state) {
    pool.parallelFor(0, items + 1, chunk, [&](size_t lo, size_t hi) {
      double s = 0.0;
      for (size_t i = lo; i < hi; ++i) s += data[i] * 1.0000001;
      sums[lo / chunk] += s;
    });
    benchmark::DoNotOptimize(sums.data());
  }
}
BENCHMARK(BM_ParallelFor)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->Unit(benchmark::kMicrosecond);

struct Instance {
  hvg::Grid grid;
  std::vector<hvg::Path> paths;
};

// Four A* paths between bench::EdgePairs.
const Instance& instance(int size) {
  static std::map<int, std::unique_ptr<Instance>> cache;
  std::unique_ptr<Instance>& slot = cache[size];
  if (!slot) {
    slot = std::make_unique<Instance>();
    slot->grid = hvg::randomMap(size, size, 0.40, 0);
    hvg::AStar astar(slot->grid);
    hvg::bench::EdgePairs pairs(slot->grid);
    hvg::Vertex s, g;
    while (slot->paths.size() < 4 && pairs.next(&s, &g)) {
      const hvg::SearchResult r = astar.search(s, g);
      if (r.found) slot->paths.push_back(hvg::toPath(r.path));
    }
  }
  return *slot;
}

void BM_HvgThreshold(benchmark::State& state) {
  const Instance& in = instance(static_cast<int>(state.range(0)));
  hvg::HvgOptions options;
  options.threads = static_cast<unsigned>(state.range(2));
  options.parallelThreshold =
      state.range(1) == 0 ? static_cast<size_t>(-1) / 4 : static_cast<size_t>(state.range(1));
  hvg::HvgEngine engine(options);
  for (auto _ : state)
    for (const hvg::Path& p : in.paths) benchmark::DoNotOptimize(engine.run(in.grid, p).length);
}
BENCHMARK(BM_HvgThreshold)
    ->Args({1000, 0, 1})
    ->ArgsProduct({{1000, 2000}, {2048, 1024, 512, 256}, {2}})
    ->Args({2000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
