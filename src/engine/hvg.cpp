// The HVG engine: crossings of the path with the lattice, scans, V_HVG, graph search, fallback.
#include "hvg/engine/hvg.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/util/error.h"
#include "hvg/util/thread_pool.h"
#include "hvg_internal.h"

namespace hvg {

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

std::string fmtPoint(const Point& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

// Points the engine cannot index the grid with.
void checkInRange(const Grid& grid, const Path& path) {
  for (size_t i = 0; i < path.size(); ++i) {
    const Point& p = path[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < 0 || p.y < 0 || p.x > grid.width() ||
        p.y > grid.height())
      throw Error("HVG input: point " + std::to_string(i) + " " + fmtPoint(p) +
                  " is not a finite point of the " + std::to_string(grid.width()) + " x " +
                  std::to_string(grid.height()) + " map");
  }
}

// Step 7: the graph's path if it is valid and no longer than the input, else the input.
void chooseOutput(const Grid& grid, const Path& path,
                  const std::vector<detail::GraphVertex>& vertices,
                  const detail::GraphSearch& found, HvgResult& r) {
  r.stats.graphLength = std::numeric_limits<double>::infinity();
  if (found.found) {
    Path out;
    out.reserve(found.vertexPath.size());
    for (size_t vi : found.vertexPath) out.push_back(vertices[vi].pos);
    out.front() = path.front();
    out.back() = path.back();
    const double len = pathLength(out);
    r.stats.graphLength = len;
    if (isNotLonger(out, path)) {
      if (validatePath(grid, out).valid()) {
        r.path = std::move(out);
        r.length = len;
        return;
      }
      r.stats.outputRejected = true;
    }
  }
  r.path = path;
  r.length = r.inputLength;
  r.stats.returnedInput = true;
}

// The options' ranges (hvg.h), checked before any thread is made.
const HvgOptions& checked(const HvgOptions& o) {
  if (o.threads > HvgOptions::kMaxThreads)
    throw Error("HvgOptions::threads " + std::to_string(o.threads) + " must be in 0.." +
                std::to_string(HvgOptions::kMaxThreads));
  if (o.parallelThreshold > HvgOptions::kMaxParallelThreshold)
    throw Error("HvgOptions::parallelThreshold " + std::to_string(o.parallelThreshold) +
                " must be at most 2^60 (which already means never in parallel)");
  return o;
}

}  // namespace

namespace detail {

// The scan tables of the last grid the engine ran on, shared by concurrent calls. They are built
// once the scans made on one content of a grid without them would have paid for them (about one
// scan per kCellsPerScan cells: a 512 x 512 map builds them at its second query, a 6000 x 6000
// one after a dozen), and a call takes them if they match its grid's content. Results never
// depend on them (the same stops either way), only speed.
struct EngineCache {
  static constexpr uint64_t kCellsPerScan = 400;
  std::mutex mutex;
  std::shared_ptr<const ScanTables> tables;
  uint64_t gridId = 0;  // the content the scan count is for
  uint64_t revision = 0;
  uint64_t scans = 0;  // scans made on it without tables

  std::shared_ptr<const ScanTables> tablesFor(const Grid& grid, size_t newScans,
                                              double& builtMicros) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (tables && tables->matches(grid)) return tables;
      if (gridId != grid.id() || revision != grid.revision()) {
        gridId = grid.id();
        revision = grid.revision();
        scans = 0;
      }
      const uint64_t cells = static_cast<uint64_t>(grid.width()) * grid.height();
      scans += newScans;
      if (scans * kCellsPerScan < cells) return nullptr;
    }
    auto built = std::make_shared<const ScanTables>(buildScanTables(grid));
    builtMicros = built->buildMicros;
    const std::lock_guard<std::mutex> lock(mutex);
    tables = built;
    return built;
  }
};

}  // namespace detail

namespace {

// The scans, read from the cache's tables when it has (or now builds) them for this grid.
std::vector<ScanStop> scanStep(const Grid& grid, const std::vector<detail::ScanOrigin>& origins,
                               detail::EngineCache* cache, ThreadPool* pool, size_t threshold,
                               const StopCondition& stop, HvgStats& stats) {
  const std::shared_ptr<const detail::ScanTables> tables =
      cache ? cache->tablesFor(grid, origins.size(), stats.tableMicros) : nullptr;
  stats.scansFromTables = tables != nullptr;
  return tables ? detail::runScans(grid, *tables, origins, pool, threshold, stop)
                : detail::runScans(grid, origins, pool, threshold, stop);
}

void recordSearch(const detail::GraphSearch& found, HvgStats& stats) {
  stats.stopped = found.stopped;
  stats.edgesTested = found.edgesTested;
  stats.edgesKept = found.edgesKept;
  stats.edgesShadowed = found.shadowed;
  stats.edgesHidden = found.hidden;
  stats.expanded = found.expanded;
  stats.candidates = found.candidates;
  stats.graphMicros = found.graphMicros;
  stats.searchMicros = found.searchMicros;
}

}  // namespace

HvgEngine::HvgEngine(HvgOptions options)
    : options_(checked(options)),
      pool_(std::make_unique<ThreadPool>(options.threads)),
      cache_(std::make_unique<detail::EngineCache>()) {}

HvgEngine::~HvgEngine() = default;

HvgResult HvgEngine::run(const Grid& grid, const LatticePath& path) {
  return run(grid, toPath(path), StopCondition{});
}

HvgResult HvgEngine::run(const Grid& grid, const Path& path) {
  return run(grid, path, StopCondition{});
}

HvgResult HvgEngine::run(const Grid& grid, const LatticePath& path, const StopCondition& stop) {
  return run(grid, toPath(path), stop);
}

HvgResult HvgEngine::run(const Grid& grid, const Path& path, const StopCondition& stop) {
  const auto tStart = Clock::now();
  HvgResult r;
  r.stats.inputPoints = path.size();
  if (path.empty()) return r;
  // The refusals in O(points) come before the validation, which walks every segment: a point
  // outside the map (validatePath names it too) and a path over the crossing limit.
  const double raw = detail::rawCrossings(path);
  if (!options_.validateInput || !(raw <= static_cast<double>(detail::kMaxRawCrossings)))
    checkInRange(grid, path);
  detail::checkCrossingLimit(raw);
  if (options_.validateInput) {
    const PathCheck check = validatePath(grid, path);
    if (!check.valid()) throw Error("HVG input is not a valid path: " + check.message);
  }
  r.inputLength = pathLength(path);
  const Point s = path.front();
  const Point g = path.back();
  if (path.size() == 1 || s == g) {
    r.path = {s};
    r.stats.totalMicros = micros(tStart, Clock::now());
    return r;
  }
  ThreadPool* pool = pool_.get();
  const size_t threshold = options_.parallelThreshold;

  // Algorithm 1. Scan origins: where the path meets the lattice lines.
  const auto tScan = Clock::now();
  const detail::PathCrossings crossings = detail::pathCrossings(path);
  const std::vector<Vertex> corners = detail::pathCorners(grid, crossings);
  const std::vector<detail::ScanOrigin> origins = detail::scanOrigins(crossings);
  // Scans, two per origin, and the corner families V_h, V_v they stop at.
  const std::vector<ScanStop> stops = scanStep(
      grid, origins, options_.scanTables ? cache_.get() : nullptr, pool, threshold, stop, r.stats);
  if (stop.stopped()) {
    r.path = path;
    r.length = r.inputLength;
    r.stats.returnedInput = true;
    r.stats.stopped = true;
    r.stats.graphLength = std::numeric_limits<double>::infinity();
    r.stats.totalMicros = micros(tStart, Clock::now());
    return r;
  }
  const detail::CornerFamilies families = detail::cornerFamilies(grid, origins, stops, corners);
  // Graph vertices V_HVG = {s, g} + corners of the path + (V_h n V_v).
  const std::vector<detail::GraphVertex> vertices =
      detail::graphVertices(grid, s, g, corners, families);
  r.stats.pathCorners = corners.size();
  r.stats.scanOrigins =
      crossings.horizontal.size() + crossings.vertical.size() - crossings.latticePoints.size();
  r.stats.horizontalCorners = families.horizontal.size();
  r.stats.verticalCorners = families.vertical.size();
  r.stats.graphVertices = vertices.size();
  r.stats.scanMicros = micros(tScan, Clock::now());

  // Graph search: shortest path on the visibility graph, only up to the input's length.
  const double bound = r.inputLength * (1.0 + 1e-9) + 1e-9;
  const detail::GraphSearch found =
      detail::searchGraph(grid, vertices, bound, pool, threshold, options_.shadowThreshold, stop);
  recordSearch(found, r.stats);

  // Fallback: the input unless the graph's path is valid and no longer.
  chooseOutput(grid, path, vertices, found, r);

  if (options_.recordGraph) {
    for (size_t t = 0; t < origins.size(); ++t)
      r.graph.scans.emplace_back(origins[t].crossing, toPoint(stops[t].at));
    r.graph.horizontal = families.horizontal;
    r.graph.vertical = families.vertical;
    for (const detail::GraphVertex& v : vertices) r.graph.vertices.push_back(v.pos);
    r.graph.edges = detail::allEdges(grid, vertices, pool, threshold);
  }
  r.stats.totalMicros = micros(tStart, Clock::now());
  return r;
}

HvgResult tautenPath(const Grid& grid, const Path& path, const HvgOptions& options) {
  HvgEngine engine(options);
  return engine.run(grid, path);
}

}  // namespace hvg
