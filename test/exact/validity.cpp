// Independent segment and path rules (docs/geometry.md), written from the definition: a segment
// is tested against the open square of every blocked cell near it (separating axes, exact
// orientation), against edges shared by two blocked cells, and against diagonal pinches.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "exact.h"
#include "exact_internal.h"

namespace hvg::exact {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orient(const Point& a, const Point& b, double px, double py) {
  return static_cast<int>(
      CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(px, py)));
}

bool isInt(double v) { return std::floor(v) == v; }

// The closed segment meets the open square of cell (c, r).
bool meetsOpenCell(const Point& a, const Point& b, int c, int r) {
  const double minx = std::min(a.x, b.x), maxx = std::max(a.x, b.x);
  const double miny = std::min(a.y, b.y), maxy = std::max(a.y, b.y);
  if (maxx <= c || minx >= c + 1.0 || maxy <= r || miny >= r + 1.0) return false;
  if (a == b) return true;
  int pos = 0, neg = 0;
  for (int dx = 0; dx <= 1; ++dx)
    for (int dy = 0; dy <= 1; ++dy) {
      const int o = orient(a, b, c + dx, r + dy);
      pos += o > 0;
      neg += o < 0;
    }
  return pos > 0 && neg > 0;
}

std::string fmt(const Point& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

}  // namespace

bool inFreeClosureExact(const Grid& grid, const Point& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  const int fx = static_cast<int>(std::floor(p.x)), fy = static_cast<int>(std::floor(p.y));
  for (int cx = isInt(p.x) ? fx - 1 : fx; cx <= fx; ++cx)
    for (int cy = isInt(p.y) ? fy - 1 : fy; cy <= fy; ++cy)
      if (!grid.blocked(cx, cy)) return true;
  return false;
}

int freeQuadrantOf(uint8_t mask, double dx, double dy) {
  // Quadrants: 0 = SW, 1 = SE, 2 = NW, 3 = NE (the VertexCell bit order).
  auto isFree = [&](int q) { return (mask & (1 << q)) == 0; };
  if (dx == 0 && dy == 0) return -1;
  int a = -1, b = -1;  // candidate quadrants (two on an axis)
  if (dx < 0 && dy < 0)
    a = 0;
  else if (dx > 0 && dy < 0)
    a = 1;
  else if (dx < 0 && dy > 0)
    a = 2;
  else if (dx > 0 && dy > 0)
    a = 3;
  else if (dx == 0) {
    a = dy > 0 ? 2 : 0;
    b = dy > 0 ? 3 : 1;
  } else {
    a = dx > 0 ? 1 : 0;
    b = dx > 0 ? 3 : 2;
  }
  if (isFree(a)) return a;
  if (b >= 0 && isFree(b)) return b;
  return -1;
}

uint8_t cellMask(const Grid& grid, int x, int y) {
  return static_cast<uint8_t>((grid.blocked(x - 1, y - 1) ? 1 : 0) |
                              (grid.blocked(x, y - 1) ? 2 : 0) | (grid.blocked(x - 1, y) ? 4 : 0) |
                              (grid.blocked(x, y) ? 8 : 0));
}

bool isPinchMask(uint8_t m) { return m == (1 | 8) || m == (2 | 4); }

bool segmentValid(const Grid& grid, const Point& a, const Point& b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return false;
  if (a == b) return inFreeClosureExact(grid, a);
  const double minx = std::min(a.x, b.x), maxx = std::max(a.x, b.x);
  const double miny = std::min(a.y, b.y), maxy = std::max(a.y, b.y);
  // (a) the open square of a blocked cell. Candidate rows per column come from a double estimate
  // widened by one row; the exact test decides.
  const int c0 = static_cast<int>(std::floor(minx));
  const int c1 = static_cast<int>(std::ceil(maxx)) - 1;
  for (int c = c0; c <= c1; ++c) {
    if (!(c < maxx && c + 1.0 > minx)) continue;
    double ylo = miny, yhi = maxy;
    if (a.x != b.x) {
      const double xl = std::max(minx, static_cast<double>(c));
      const double xr = std::min(maxx, c + 1.0);
      const double t = (b.y - a.y) / (b.x - a.x);
      const double y1 = a.y + t * (xl - a.x), y2 = a.y + t * (xr - a.x);
      ylo = std::max(miny, std::min(y1, y2));
      yhi = std::min(maxy, std::max(y1, y2));
    }
    const int r0 = static_cast<int>(std::floor(ylo)) - 1;
    const int r1 = static_cast<int>(std::floor(yhi)) + 1;
    for (int r = r0; r <= r1; ++r)
      if (grid.blocked(c, r) && meetsOpenCell(a, b, c, r)) return false;
  }
  // (b) along an edge shared by two blocked cells.
  if (a.y == b.y && isInt(a.y)) {
    const int y = static_cast<int>(a.y);
    for (int c = static_cast<int>(std::floor(minx)); c < maxx; ++c)
      if (c + 1.0 > minx && grid.blocked(c, y - 1) && grid.blocked(c, y)) return false;
  }
  if (a.x == b.x && isInt(a.x)) {
    const int x = static_cast<int>(a.x);
    for (int r = static_cast<int>(std::floor(miny)); r < maxy; ++r)
      if (r + 1.0 > miny && grid.blocked(x - 1, r) && grid.blocked(x, r)) return false;
  }
  // (b) through a vertex where two blocked cells touch diagonally (inside the segment).
  for (const Vertex& v : latticePointsInside(a, b)) {
    const uint8_t m = cellMask(grid, v.x, v.y);
    if ((m & (1 | 8)) == (1 | 8) || (m & (2 | 4)) == (2 | 4)) return false;
  }
  return true;
}

std::vector<Vertex> latticePointsInside(const Point& a, const Point& b) {
  std::vector<Vertex> out;
  if (a == b) return out;
  if (a.x == b.x) {
    if (!isInt(a.x)) return out;
    const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
    for (double y = std::floor(lo) + 1; y < hi; ++y)
      out.push_back({static_cast<int32_t>(a.x), static_cast<int32_t>(y)});
  } else {
    const double lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
    const double t = (b.y - a.y) / (b.x - a.x);
    for (double x = std::floor(lo) + 1; x < hi; ++x) {
      const double ye = std::round(a.y + t * (x - a.x));
      for (double y = ye - 1; y <= ye + 1; ++y)
        if (orient(a, b, x, y) == 0) {
          out.push_back({static_cast<int32_t>(x), static_cast<int32_t>(y)});
          break;
        }
    }
  }
  // Order from a to b.
  const bool forward = a.x != b.x ? a.x < b.x : a.y < b.y;
  if (!forward) std::reverse(out.begin(), out.end());
  return out;
}

bool pathValid(const Grid& grid, const Path& path, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (path.empty()) return fail("empty path");
  if (!inFreeClosureExact(grid, path.front()))
    return fail("start " + fmt(path.front()) + " not free");
  if (!inFreeClosureExact(grid, path.back())) return fail("goal " + fmt(path.back()) + " not free");
  std::vector<Point> p;  // repeats dropped
  for (const Point& q : path)
    if (p.empty() || q != p.back()) p.push_back(q);
  for (size_t i = 0; i + 1 < p.size(); ++i)
    if (!segmentValid(grid, p[i], p[i + 1]))
      return fail("segment " + fmt(p[i]) + " -> " + fmt(p[i + 1]) + " is invalid");
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    if (!isInt(p[i].x) || !isInt(p[i].y)) continue;
    const uint8_t m = cellMask(grid, static_cast<int>(p[i].x), static_cast<int>(p[i].y));
    if (!isPinchMask(m)) continue;
    const int in = freeQuadrantOf(m, p[i - 1].x - p[i].x, p[i - 1].y - p[i].y);
    const int out = freeQuadrantOf(m, p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
    if (in != out) return fail("the path squeezes through the pinch " + fmt(p[i]));
  }
  return true;
}

bool isTaut(const Grid& grid, const Path& path, std::string* why) {
  std::vector<Point> p;
  for (const Point& q : path)
    if (p.empty() || q != p.back()) p.push_back(q);
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    Point prev = p[i - 1], next = p[i + 1];
    const Point& v = p[i];
    int o = orient(prev, v, next.x, next.y);
    if (o == 0) {
      const bool forward =
          (next.x - v.x) * (v.x - prev.x) >= 0 && (next.y - v.y) * (v.y - prev.y) >= 0;
      if (forward) continue;  // straight on
      if (why) *why = "the path turns back at " + fmt(v);
      return false;
    }
    if (o < 0) std::swap(prev, next);  // mirror a right turn into a left one
    bool blocked = false;
    if (isInt(v.x) && isInt(v.y)) {
      const uint8_t m = cellMask(grid, static_cast<int>(v.x), static_cast<int>(v.y));
      // Quadrant cones, counter-clockwise from a to b: SW, SE, NW, NE (mask bit order).
      static const int kA[4][2] = {{-1, 0}, {0, -1}, {0, 1}, {1, 0}};
      static const int kB[4][2] = {{0, -1}, {1, 0}, {-1, 0}, {0, 1}};
      for (int q = 0; q < 4 && !blocked; ++q) {
        if (!(m & (1 << q))) continue;
        const double ax = v.x + kA[q][0], ay = v.y + kA[q][1];
        const double bx = v.x + kB[q][0], by = v.y + kB[q][1];
        // Inner cone: counter-clockwise from d_out = next - v to -d_in = prev - v.
        const bool aInInner = orient(v, next, ax, ay) > 0 && orient(prev, v, ax, ay) > 0;
        const bool outInQuad =
            orient(v, {ax, ay}, next.x, next.y) > 0 && orient(v, next, bx, by) > 0;
        const bool same = orient(v, next, ax, ay) == 0 &&
                          (next.x - v.x) * kA[q][0] + (next.y - v.y) * kA[q][1] > 0;
        blocked = aInInner || outInQuad || same;
      }
    }
    if (!blocked) {
      if (why) *why = "the path turns at " + fmt(v) + " with no blocked cell inside the turn";
      return false;
    }
  }
  return true;
}

}  // namespace hvg::exact
