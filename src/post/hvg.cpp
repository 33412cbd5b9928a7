// The HVG engine: crossings of the path with the lattice, scans, V_HVG, graph search, fallback.
#include "hvg/post/hvg.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/geometry/length.h"
#include "hvg/geometry/path_validator.h"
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

// Without validation the engine still refuses points it cannot index the grid with.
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

detail::GraphVertex endpointVertex(const Point& p) {
  detail::GraphVertex v;
  v.pos = p;
  v.isLattice = isLattice(p);
  if (v.isLattice) v.lattice = toVertex(p);
  return v;
}

detail::GraphVertex latticeVertex(const Grid& grid, const Vertex& at) {
  detail::GraphVertex v;
  v.pos = toPoint(at);
  v.lattice = at;
  v.isLattice = true;
  const uint8_t m = grid.vertexMask(at.x, at.y);
  // Blocked cell NE or SW: the useful edge lines leave it on one side when dx * dy <= 0.
  if (m == kCellNE || m == kCellSW || m == (kCellNE | kCellSW)) v.tangent = -1;
  if (m == kCellNW || m == kCellSE || m == (kCellNW | kCellSE)) v.tangent = +1;
  if (grid.isPinch(at.x, at.y)) v.pinchMask = m;
  return v;
}

// The first lattice vertex reached going backward (left, down) and forward from a crossing.
int32_t backwardStart(int64_t pos2) { return static_cast<int32_t>((pos2 - (pos2 & 1)) / 2); }
int32_t forwardStart(int64_t pos2) { return static_cast<int32_t>((pos2 + (pos2 & 1)) / 2); }

}  // namespace

HvgEngine::HvgEngine(HvgOptions options)
    : options_(options), pool_(std::make_unique<ThreadPool>(options.threads)) {}

HvgEngine::~HvgEngine() = default;

HvgResult HvgEngine::run(const Grid& grid, const LatticePath& path) {
  return run(grid, toPath(path));
}

HvgResult HvgEngine::run(const Grid& grid, const Path& path) {
  const auto tStart = Clock::now();
  HvgResult r;
  r.stats.inputPoints = path.size();
  if (path.empty()) return r;
  if (options_.validateInput) {
    const PathCheck check = validatePath(grid, path);
    if (!check.valid()) throw Error("HVG input is not a valid path: " + check.message);
  } else {
    checkInRange(grid, path);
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

  // 1. Where the path meets the lattice; its corners and pinches.
  const auto tScan = Clock::now();
  const detail::PathCrossings pc = detail::pathCrossings(path);
  std::vector<Vertex> corners;
  for (const Vertex& v : pc.latticePoints)
    if (grid.isConvexCorner(v.x, v.y) || grid.isPinch(v.x, v.y)) corners.push_back(v);
  r.stats.pathCorners = corners.size();
  r.stats.scanOrigins = pc.horizontal.size() + pc.vertical.size() - pc.latticePoints.size();

  // 2. Two scans from every crossing, each into its preassigned slot.
  const size_t nh = pc.horizontal.size();
  const size_t tasks = 2 * (nh + pc.vertical.size());
  std::vector<ScanStop> stops(tasks);
  std::vector<Vertex> from(tasks);
  for (size_t i = 0; i < nh; ++i) {
    const detail::LineCrossing& c = pc.horizontal[i];
    from[2 * i] = Vertex{backwardStart(c.pos2), c.line};
    from[2 * i + 1] = Vertex{forwardStart(c.pos2), c.line};
  }
  for (size_t i = 0; i < pc.vertical.size(); ++i) {
    const detail::LineCrossing& c = pc.vertical[i];
    from[2 * (nh + i)] = Vertex{c.line, backwardStart(c.pos2)};
    from[2 * (nh + i) + 1] = Vertex{c.line, forwardStart(c.pos2)};
  }
  auto scan = [&](size_t lo, size_t hi) {
    for (size_t t = lo; t < hi; ++t) {
      const bool horizontal = t < 2 * nh;
      const bool forward = (t & 1) != 0;
      const int dir = horizontal ? (forward ? kE : kW) : (forward ? kN : kS);
      // From a lattice point of the path the scan walks past a corner there (counted below).
      const detail::LineCrossing& c = horizontal ? pc.horizontal[t / 2] : pc.vertical[t / 2 - nh];
      stops[t] = scanLine(grid, from[t], dir, (c.pos2 & 1) != 0);
    }
  };
  if (pool->size() > 1 && tasks >= 2 * threshold)
    pool->parallelFor(0, tasks, (tasks + 4 * pool->size() - 1) / (4 * pool->size()), scan);
  else
    scan(0, tasks);

  std::vector<Vertex> vh;
  std::vector<Vertex> vv;
  for (size_t t = 0; t < tasks; ++t)
    if (stops[t].corner) (t < 2 * nh ? vh : vv).push_back(stops[t].at);
  for (const Vertex& v : corners)  // a corner at a scan's origin counts for both families
    if (grid.isConvexCorner(v.x, v.y)) {
      vh.push_back(v);
      vv.push_back(v);
    }
  std::sort(vh.begin(), vh.end());
  vh.erase(std::unique(vh.begin(), vh.end()), vh.end());
  std::sort(vv.begin(), vv.end());
  vv.erase(std::unique(vv.begin(), vv.end()), vv.end());
  r.stats.horizontalCorners = vh.size();
  r.stats.verticalCorners = vv.size();

  // 3. V_HVG = {s, g} + corners of the path + (V_h and V_v), sorted by (y, x) after s and g.
  std::vector<Vertex> both;
  std::set_intersection(vh.begin(), vh.end(), vv.begin(), vv.end(), std::back_inserter(both));
  std::vector<Vertex> inner;
  std::set_union(corners.begin(), corners.end(), both.begin(), both.end(),
                 std::back_inserter(inner));
  std::vector<detail::GraphVertex> vertices;
  vertices.reserve(inner.size() + 2);
  vertices.push_back(endpointVertex(s));
  vertices.push_back(endpointVertex(g));
  for (const Vertex& v : inner) {
    const Point p = toPoint(v);
    if (p == s || p == g) continue;
    vertices.push_back(latticeVertex(grid, v));
  }
  r.stats.graphVertices = vertices.size();
  r.stats.scanMicros = micros(tScan, Clock::now());

  // 4. Shortest path in the visibility graph, searched only up to the input's length.
  const double bound = r.inputLength * (1.0 + 1e-9) + 1e-9;
  const detail::GraphSearch found = detail::searchGraph(grid, vertices, bound, pool, threshold);
  r.stats.edgesTested = found.edgesTested;
  r.stats.edgesKept = found.edgesKept;
  r.stats.expanded = found.expanded;
  r.stats.graphMicros = found.graphMicros;
  r.stats.searchMicros = found.searchMicros;

  // 5. The graph's path if it is valid and no longer than the input, else the input.
  bool useGraph = false;
  r.stats.graphLength = std::numeric_limits<double>::infinity();
  if (found.found) {
    Path out;
    out.reserve(found.vertexPath.size());
    for (size_t vi : found.vertexPath) out.push_back(vertices[vi].pos);
    out.front() = s;
    out.back() = g;
    const double len = pathLength(out);
    r.stats.graphLength = len;
    if (isNotLonger(out, path)) {
      if (validatePath(grid, out).valid()) {
        r.path = std::move(out);
        r.length = len;
        useGraph = true;
      } else {
        r.stats.outputRejected = true;
      }
    }
  }
  if (!useGraph) {
    r.path = path;
    r.length = r.inputLength;
    r.stats.returnedInput = true;
  }

  if (options_.recordGraph) {
    for (size_t t = 0; t < tasks; ++t) {
      const bool horizontal = t < 2 * nh;
      const detail::LineCrossing& c =
          horizontal ? pc.horizontal[t / 2] : pc.vertical[(t - 2 * nh) / 2];
      r.graph.scans.emplace_back(c.at, toPoint(stops[t].at));
    }
    r.graph.horizontal = vh;
    r.graph.vertical = vv;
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
