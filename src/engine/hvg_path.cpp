// Where the input path meets the lattice lines, decided exactly: integer arithmetic for segments
// between lattice points, CGAL's filtered exact orientation predicate otherwise.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "hvg/util/error.h"
#include "hvg_internal.h"

namespace hvg::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// A point in the frame (u along the lines, v across them).
struct FramePoint {
  double u;
  double v;
};

bool isInt(double x) { return std::floor(x) == x; }

constexpr uint64_t kMaxSeenBits = uint64_t{1} << 30;  // 128 MB at most; 2000 x 2000: 1 MB

int64_t pos2Of(double u) {
  const double f = std::floor(u);
  return 2 * static_cast<int64_t>(f) + (f == u ? 0 : 1);
}

Point toPlane(double u, double v, bool horizontal) {
  return horizontal ? Point{u, v} : Point{v, u};
}

// Where the segment a-b crosses the line v = k, for k strictly between a.v and b.v.
int64_t crossingPos2(FramePoint a, FramePoint b, int64_t k) {
  if (b.v < a.v) std::swap(a, b);
  if (isInt(a.u) && isInt(a.v) && isInt(b.u) && isInt(b.v)) {
    const int64_t au = static_cast<int64_t>(a.u);
    const int64_t av = static_cast<int64_t>(a.v);
    const int64_t bu = static_cast<int64_t>(b.u);
    const int64_t bv = static_cast<int64_t>(b.v);
    const int64_t num = (k - av) * (bu - au);
    const int64_t den = bv - av;  // > 0
    int64_t q = num / den;
    int64_t r = num % den;
    if (r < 0) {
      --q;
      r += den;
    }
    return 2 * (au + q) + (r == 0 ? 0 : 1);
  }
  // Upward line a -> b: (X, k) is left of it (orientation > 0) iff X is before the crossing, on
  // it iff X is the crossing.
  const Kernel::Point_2 pa(a.u, a.v);
  const Kernel::Point_2 pb(b.u, b.v);
  auto side = [&](int64_t x) {
    return static_cast<int>(
        CGAL::orientation(pa, pb, Kernel::Point_2(static_cast<double>(x), static_cast<double>(k))));
  };
  int64_t c = static_cast<int64_t>(
      std::floor(a.u + (static_cast<double>(k) - a.v) * (b.u - a.u) / (b.v - a.v)));
  while (side(c) < 0) --c;       // c is after the crossing
  while (side(c + 1) >= 0) ++c;  // c + 1 is not after it
  return 2 * c + (side(c) == 0 ? 0 : 1);
}

double crossingAt(FramePoint a, FramePoint b, int64_t k, int64_t pos2) {
  const int64_t half = pos2 / 2;  // exact: even pos2 is the lattice point, odd the cell after it
  if (pos2 % 2 == 0) return static_cast<double>(half);
  const int64_t cellLo = (pos2 - 1) / 2;
  const double lo = static_cast<double>(cellLo);
  const double u = a.u + (static_cast<double>(k) - a.v) * (b.u - a.u) / (b.v - a.v);
  return std::min(std::max(u, lo + 1e-9), lo + 1 - 1e-9);  // keep the decided interval
}

// Crossings with the lines of one family (horizontal = lines y = k). Repeats are dropped as they
// are generated (a bit per (line, pos2) of the path's box) when that bitmap is at most
// kMaxSeenBits, so memory grows with the distinct crossings, not with the path's length.
std::vector<LineCrossing> crossings(const Path& path, bool horizontal) {
  std::vector<LineCrossing> out;
  if (path.empty()) return out;
  auto frame = [&](const Point& p) {
    return horizontal ? FramePoint{p.x, p.y} : FramePoint{p.y, p.x};
  };
  // The bitmap covers the path's bounding box only (a short path far from the origin zeroes a
  // few words, not the map's).
  double uMin = frame(path.front()).u, uMax = uMin;
  double vMin = frame(path.front()).v, vMax = vMin;
  for (const Point& p : path) {
    uMin = std::min(uMin, frame(p).u);
    uMax = std::max(uMax, frame(p).u);
    vMin = std::min(vMin, frame(p).v);
    vMax = std::max(vMax, frame(p).v);
  }
  const auto uLo = static_cast<int64_t>(std::floor(uMin));
  const auto vLo = static_cast<int64_t>(std::floor(vMin));
  // pos2 - 2 uLo in [0, width2), line - vLo in [0, lines)
  const auto width2 = static_cast<uint64_t>(2 * (static_cast<int64_t>(std::floor(uMax)) - uLo) + 2);
  const auto lines = static_cast<uint64_t>(static_cast<int64_t>(std::floor(vMax)) - vLo + 1);
  const bool dedupe = lines * width2 <= kMaxSeenBits;
  std::vector<uint64_t> seen(dedupe ? (lines * width2 + 63) / 64 : 0, 0);
  auto add = [&](int64_t line, int64_t pos2, double u) {
    if (dedupe) {
      const uint64_t bit =
          static_cast<uint64_t>(line - vLo) * width2 + static_cast<uint64_t>(pos2 - 2 * uLo);
      if ((seen[bit >> 6] >> (bit & 63)) & 1U) return;
      seen[bit >> 6] |= uint64_t{1} << (bit & 63);
    }
    out.push_back(
        {static_cast<int32_t>(line), pos2, toPlane(u, static_cast<double>(line), horizontal)});
  };
  for (size_t i = 0; i < path.size(); ++i) {
    const FramePoint a = frame(path[i]);
    if (isInt(a.v)) add(static_cast<int64_t>(a.v), pos2Of(a.u), a.u);
    if (i + 1 == path.size()) continue;
    const FramePoint b = frame(path[i + 1]);
    if (a.v == b.v) {
      if (!isInt(a.v)) continue;
      // Along the line: every lattice point strictly inside the segment.
      const double lo = std::min(a.u, b.u);
      const double hi = std::max(a.u, b.u);
      for (int64_t x = static_cast<int64_t>(std::floor(lo)) + 1; static_cast<double>(x) < hi; ++x)
        add(static_cast<int64_t>(a.v), 2 * x, static_cast<double>(x));
      continue;
    }
    const double lo = std::min(a.v, b.v);
    const double hi = std::max(a.v, b.v);
    for (int64_t k = static_cast<int64_t>(std::floor(lo)) + 1; static_cast<double>(k) < hi; ++k) {
      const int64_t pos2 = crossingPos2(a, b, k);
      add(k, pos2, crossingAt(a, b, k, pos2));
    }
  }
  // In (line, pos2) order. Without repeats (dedupe) and with few lines per crossing: a bucket per
  // line, each sorted by position; otherwise a stable sort keeps the first of equal crossings.
  if (dedupe && lines <= 4 * out.size() + 64) {
    std::vector<LineCrossing> sorted;
    const std::vector<uint32_t> start =
        countingPass(out, sorted, vLo, lines, [](const LineCrossing& c) { return c.line; });
    auto byPos = [](const LineCrossing& a, const LineCrossing& b) { return a.pos2 < b.pos2; };
    for (uint64_t k = 0; k < lines; ++k)
      if (start[k + 1] - start[k] > 1)
        std::sort(sorted.begin() + start[k], sorted.begin() + start[k + 1], byPos);
    return sorted;
  }
  std::stable_sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

double rawCrossings(const Path& path) {
  double n = static_cast<double>(path.size());
  for (size_t i = 1; i < path.size(); ++i) {
    const Point& a = path[i - 1];
    const Point& b = path[i];
    n += std::abs(std::floor(b.x) - std::floor(a.x)) + std::abs(std::floor(b.y) - std::floor(a.y)) +
         2;
  }
  return n;
}

PathCrossings pathCrossings(const Path& path) {
  const double raw = rawCrossings(path);
  if (raw > static_cast<double>(kMaxRawCrossings))
    throw Error("HVG input: the path meets the lattice lines about " +
                std::to_string(static_cast<uint64_t>(raw)) + " times (more than " +
                std::to_string(kMaxRawCrossings) +
                ", the engine's limit; shorten or simplify the path first)");
  PathCrossings pc;
  pc.horizontal = crossings(path, true);
  pc.vertical = crossings(path, false);
  for (const LineCrossing& c : pc.horizontal)
    if (c.pos2 % 2 == 0)
      pc.latticePoints.push_back(Vertex{static_cast<int32_t>(c.pos2 / 2), c.line});
  return pc;  // horizontal is sorted by (y, x): so are the lattice points
}

std::vector<Vertex> pathCorners(const Grid& grid, const PathCrossings& crossings) {
  std::vector<Vertex> corners;
  for (const Vertex& v : crossings.latticePoints)
    if (grid.isConvexCorner(v.x, v.y) || grid.isPinch(v.x, v.y)) corners.push_back(v);
  return corners;
}

}  // namespace hvg::detail
