// Algorithm 1's named steps (src/engine/hvg_internal.h), each timed alone on fixed inputs so a
// regression in one step shows up in one number: an A* path across randomMap(N, N, 40 %, seed 0)
// between the first solvable bench::EdgePairs pair, N = 512 and 2000, one thread.
// Usage: phase_bench [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/random_map.h"
#include "hvg/engine/hvg.h"
#include "hvg/search/astar.h"
#include "hvg_internal.h"
#include "support/bench_support.h"

namespace {

namespace d = hvg::detail;

// One fixed input and each step's output, computed once per size (the steps' inputs).
struct Fixture {
  hvg::Grid grid;
  hvg::Path path;
  d::PathCrossings crossings;
  std::vector<hvg::Vertex> corners;
  std::vector<d::ScanOrigin> origins;
  std::vector<hvg::ScanStop> stops;
  d::CornerFamilies families;
  std::vector<d::GraphVertex> vertices;
  std::vector<std::pair<hvg::Vertex, hvg::Vertex>> segments;  // graph vertex pairs, for LOS

  explicit Fixture(int size) : grid(hvg::randomMap(size, size, 0.40, 0)) {
    hvg::AStar astar(grid);
    hvg::bench::EdgePairs pairs(grid);
    hvg::bench::Query q;
    while (pairs.next(&q)) {
      const hvg::SearchResult r = astar.search(q.s, q.g);
      if (!r.found) continue;
      path = hvg::toPath(r.path);
      break;
    }
    crossings = d::pathCrossings(path);
    corners = d::pathCorners(grid, crossings);
    origins = d::scanOrigins(crossings);
    stops = d::runScans(grid, origins, nullptr, SIZE_MAX);
    families = d::cornerFamilies(grid, origins, stops, corners);
    vertices = d::graphVertices(grid, path.front(), path.back(), corners, families);
    // Consecutive lattice vertices of V_HVG in (y, x) order, 4096 pairs at most: near and far.
    for (size_t i = 2; i + 1 < vertices.size() && segments.size() < 4096; ++i)
      segments.push_back(
          {vertices[i].lattice,
           vertices[(i * 7919) % vertices.size() < 2 ? i + 1 : (i * 7919) % vertices.size()]
               .lattice});
  }
};

const Fixture& fixture(int size) {
  static std::map<int, std::unique_ptr<Fixture>> cache;
  auto& f = cache[size];
  if (!f) f = std::make_unique<Fixture>(size);
  return *f;
}

void setCounters(benchmark::State& state, const Fixture& f) {
  state.counters["path_points"] = static_cast<double>(f.path.size());
  state.counters["vhvg"] = static_cast<double>(f.vertices.size());
}

void BM_PathCrossings(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(d::pathCrossings(f.path));
  setCounters(state, f);
}

void BM_Scans(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto origins = d::scanOrigins(f.crossings);
    benchmark::DoNotOptimize(d::runScans(f.grid, origins, nullptr, SIZE_MAX));
  }
  state.counters["scans"] = static_cast<double>(f.origins.size());
}

void BM_CornerFamilies(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(d::cornerFamilies(f.grid, f.origins, f.stops, f.corners));
  state.counters["vh"] = static_cast<double>(f.families.horizontal.size());
  state.counters["vv"] = static_cast<double>(f.families.vertical.size());
}

void BM_GraphVertices(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        d::graphVertices(f.grid, f.path.front(), f.path.back(), f.corners, f.families));
  setCounters(state, f);
}

void BM_VisibilityTests(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    size_t seen = 0;
    for (const auto& [a, b] : f.segments) seen += hvg::lineOfSight(f.grid, a, b) ? 1 : 0;
    benchmark::DoNotOptimize(seen);
  }
  state.counters["tests"] = static_cast<double>(f.segments.size());
}

void BM_GraphSearch(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  const double bound = hvg::pathLength(f.path);
  d::GraphSearch last;
  for (auto _ : state) {
    last = d::searchGraph(f.grid, f.vertices, bound, nullptr, SIZE_MAX, 512);
    benchmark::DoNotOptimize(last.found);
  }
  state.counters["los_tests"] = static_cast<double>(last.edgesTested);
  setCounters(state, f);
}

void BM_HvgRun(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  hvg::HvgOptions o;
  o.threads = 1;
  hvg::HvgEngine engine(o);
  for (auto _ : state) benchmark::DoNotOptimize(engine.run(f.grid, f.path).length);
  setCounters(state, f);
}

#define HVG_PHASE(fn) BENCHMARK(fn)->Arg(512)->Arg(2000)->Unit(benchmark::kMicrosecond)
HVG_PHASE(BM_PathCrossings);
HVG_PHASE(BM_Scans);
HVG_PHASE(BM_CornerFamilies);
HVG_PHASE(BM_GraphVertices);
HVG_PHASE(BM_VisibilityTests);
HVG_PHASE(BM_GraphSearch);
HVG_PHASE(BM_HvgRun);

}  // namespace

BENCHMARK_MAIN();
