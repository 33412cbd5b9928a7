// hvgplus: HVG, then ANYA (on the map, or on a copy blocked outside a corridor around HVG's
// path); the shorter of the two. See docs/algorithm.md ("hvgplus").
#include "hvg/post/hvg_plus.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/search/anya.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// A grid of the map's size with every cell blocked (set in place: no byte per cell on the side).
Grid allBlocked(int width, int height) {
  Grid g(width, height);
  if (!g.empty()) g.setBlockedRect(0, 0, width - 1, height - 1, true);
  return g;
}

// The lattice vertex the search starts from for an end p of the path: p itself if it is a
// lattice point, else the nearest corner (first in a fixed order on ties) of a free cell whose
// closure holds p that p sees by a valid segment and that is not a pinch.
std::optional<Vertex> joinVertex(const Grid& grid, const Point& p) {
  if (isLattice(p)) return toVertex(p);
  std::optional<Vertex> best;
  double bestDistance = 0.0;
  const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
  for (int cy = y0 - 1; cy <= y0; ++cy)
    for (int cx = x0 - 1; cx <= x0; ++cx) {
      if (grid.blocked(cx, cy) || p.x < cx || p.x > cx + 1 || p.y < cy || p.y > cy + 1) continue;
      for (int k = 0; k < 4; ++k) {
        const Vertex v{cx + (k & 1), cy + (k >> 1)};
        const double d = distance(p, toPoint(v));
        if ((best && d >= bestDistance) || grid.isPinch(v.x, v.y) ||
            !checkSegment(grid, p, toPoint(v)).valid())
          continue;
        best = v;
        bestDistance = d;
      }
    }
  return best;
}

}  // namespace

HvgPlus::HvgPlus(HvgOptions options, HvgPlusOptions plus) : plus_(plus), engine_(options) {
  const std::string most = std::to_string(HvgPlusOptions::kMaxCells);
  if (plus_.corridor < HvgPlusOptions::kAutoCorridor || plus_.corridor > HvgPlusOptions::kMaxCells)
    throw Error("HvgPlusOptions::corridor " + std::to_string(plus_.corridor) +
                " must be -1 (automatic), 0 (the whole map) or a radius of 1.." + most + " cells");
  if (plus_.tile < 1 || plus_.tile > HvgPlusOptions::kMaxCells)
    throw Error("HvgPlusOptions::tile " + std::to_string(plus_.tile) + " must be in 1.." + most);
  if (plus_.autoRadius < 1 || plus_.autoRadius > HvgPlusOptions::kMaxCells)
    throw Error("HvgPlusOptions::autoRadius " + std::to_string(plus_.autoRadius) +
                " must be in 1.." + most);
  if (!(plus_.denseGraph >= 0.0))
    throw Error("HvgPlusOptions::denseGraph " + std::to_string(plus_.denseGraph) +
                " must be a number >= 0 (infinity: never dense)");
}

HvgPlus::~HvgPlus() = default;

HvgResult HvgPlus::run(const Grid& grid, const LatticePath& path) {
  return run(grid, toPath(path));
}

// Step 1 of the corridor: which cells of scratch_ take the map's values. Every cell of the map
// within Chebyshev distance `corridor` of a sample of HVG's path (samples at most one cell apart
// along each segment), as merged runs of cells per row. The corridor only restricts the search:
// the result's validity and length are decided exactly afterwards, whatever the corridor is.
void HvgPlus::markCorridor(const Grid& grid, const Path& hvgPath, int radius) {
  const int r = radius;
  const int w = grid.width(), h = grid.height();
  std::vector<Row> rows;
  int lastX = std::numeric_limits<int>::min(), lastY = lastX;
  auto addCell = [&](int cx, int cy) {
    cx = std::clamp(cx, 0, w - 1);
    cy = std::clamp(cy, 0, h - 1);
    if (cx == lastX && cy == lastY) return;
    lastX = cx;
    lastY = cy;
    // The square of radius r, widened to whole tiles (straight walls, fewer corners).
    const int t = plus_.tile;
    const int x0 = std::max(0, cx - r) / t * t,
              x1 = std::min(w - 1, (std::min(w - 1, cx + r) / t + 1) * t - 1);
    const int y0 = std::max(0, cy - r) / t * t,
              y1 = std::min(h - 1, (std::min(h - 1, cy + r) / t + 1) * t - 1);
    for (int y = y0; y <= y1; ++y) rows.push_back({y, x0, x1});
  };
  for (size_t k = 0; k + 1 < hvgPath.size(); ++k) {
    const Point a = hvgPath[k], b = hvgPath[k + 1];
    const double span = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    const int steps = std::max(1, static_cast<int>(std::ceil(span)));
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      addCell(static_cast<int>(std::floor(a.x + (b.x - a.x) * t)),
              static_cast<int>(std::floor(a.y + (b.y - a.y) * t)));
    }
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& p, const Row& q) { return p.y != q.y ? p.y < q.y : p.x0 < q.x0; });
  // Block the previous corridor again, then copy the new one from the map.
  for (const Row& row : corridor_) scratch_.setBlockedRect(row.x0, row.y, row.x1, row.y, true);
  corridor_.clear();
  for (const Row& row : rows) {
    if (!corridor_.empty() && corridor_.back().y == row.y && row.x0 <= corridor_.back().x1 + 1)
      corridor_.back().x1 = std::max(corridor_.back().x1, row.x1);
    else
      corridor_.push_back(row);
  }
  for (const Row& row : corridor_) {
    stats_.corridorCells += static_cast<size_t>(row.x1 - row.x0 + 1);
    for (int x = row.x0; x <= row.x1; ++x)
      if (!grid.blocked(x, row.y)) scratch_.setBlocked(x, row.y, false);
  }
}

HvgResult HvgPlus::run(const Grid& grid, const Path& path) {
  return run(grid, path, StopCondition{});
}

HvgResult HvgPlus::run(const Grid& grid, const LatticePath& path, const StopCondition& stop) {
  return run(grid, toPath(path), stop);
}

HvgResult HvgPlus::run(const Grid& grid, const Path& path, const StopCondition& stop) {
  const auto tStart = Clock::now();
  stats_ = HvgPlusStats{};
  stats_.corridorLength = std::numeric_limits<double>::infinity();
  HvgResult r = engine_.run(grid, path, stop);
  stats_.hvgLength = r.length;
  const auto tCorridor = Clock::now();

  // ANYA runs between lattice vertices: the ends themselves, or corners the ends see.
  // A single segment is the straight line: nothing is shorter.
  if (r.path.size() <= 2 || stop()) {
    r.stats.stopped = r.stats.stopped || stop.stopped();
    r.stats.totalMicros = micros(tStart, Clock::now());
    return r;
  }
  const Point s = r.path.front(), g = r.path.back();
  const std::optional<Vertex> from = joinVertex(grid, s);
  const std::optional<Vertex> to = joinVertex(grid, g);
  if (!from || !to) {
    r.stats.totalMicros = micros(tStart, Clock::now());
    return r;
  }

  const uint64_t vertices =
      static_cast<uint64_t>(grid.width() + 1) * static_cast<uint64_t>(grid.height() + 1);
  // ANYA indexes vertices with 31 bits; on a larger map hvgplus is HVG.
  if (vertices >= (uint64_t{1} << 31)) {
    r.stats.totalMicros = micros(tStart, Clock::now());
    return r;
  }
  int radius = plus_.corridor;
  if (radius == HvgPlusOptions::kAutoCorridor)
    radius = static_cast<double>(r.stats.graphVertices) >= plus_.denseGraph * r.length
                 ? plus_.autoRadius
                 : 0;
  stats_.corridor = radius;
  // One ANYA for the map and one for the scratch grid, so that the automatic choice switching
  // between them does not reallocate their memory.
  BoundSearch& bound = radius > 0 ? corridorSearch_ : mapSearch_;
  const Grid* searched = &grid;
  if (radius > 0) {
    if (scratch_.width() != grid.width() || scratch_.height() != grid.height()) {
      corridorSearch_ = BoundSearch{};
      corridor_.clear();
      scratch_ = allBlocked(grid.width(), grid.height());
    }
    markCorridor(grid, r.path, radius);
    searched = &scratch_;
  }
  if (!bound.search || bound.grid != searched || bound.width != grid.width() ||
      bound.height != grid.height()) {
    bound.search = std::make_unique<Anya>(*searched);
    bound.grid = searched;
    bound.width = grid.width();
    bound.height = grid.height();
  }
  if (radius == 0)
    stats_.corridorCells = static_cast<size_t>(grid.width()) * static_cast<size_t>(grid.height());
  const SearchResult found = bound.search->search(*from, *to, stop);
  stats_.corridorExpanded = found.expanded;
  r.stats.stopped = r.stats.stopped || found.stopped;
  if (found.found) {
    // s, then ANYA's path, then g; re-tautened by HVG when an end was joined through a corner
    // (the joins need not be taut; HVG keeps the class and never lengthens the path).
    Path candidate;
    if (!isLattice(s)) candidate.push_back(s);
    for (const Vertex& v : found.path) candidate.push_back(toPoint(v));
    if (!isLattice(g)) candidate.push_back(g);
    candidate.front() = s;  // the input's own doubles at the ends
    candidate.back() = g;
    // Valid on the map itself (a path valid on the corridor, which only has more blocked cells,
    // always is: docs/algorithm.md); checked all the same, and again after a re-tautening.
    if (validatePath(grid, candidate).valid()) {
      const bool joined = !isLattice(s) || !isLattice(g);
      if (joined) candidate = engine_.run(grid, candidate, stop).path;
      stats_.corridorLength = pathLength(candidate);
      // Strictly shorter for certain (exact on lattice paths).
      if (isNotLonger(candidate, r.path) && !isNotLonger(r.path, candidate) &&
          (!joined || validatePath(grid, candidate).valid())) {
        r.path = std::move(candidate);
        r.length = stats_.corridorLength;
        stats_.improved = true;
      }
    }
  }
  const auto tEnd = Clock::now();
  stats_.corridorMicros = micros(tCorridor, tEnd);
  r.stats.totalMicros = micros(tStart, tEnd);
  return r;
}

HvgResult hvgPlus(const Grid& grid, const Path& path, const HvgOptions& options) {
  return hvgPlus(grid, path, options, HvgPlusOptions{});
}

HvgResult hvgPlus(const Grid& grid, const Path& path, const HvgOptions& options,
                  const HvgPlusOptions& plus) {
  HvgPlus post(options, plus);
  return post.run(grid, path);
}

}  // namespace hvg
