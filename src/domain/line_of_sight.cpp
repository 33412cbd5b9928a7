// The segment walk. The segment is put in a frame where it is x-major and runs left to right
// (transposing the grid for steep segments); each column it crosses is then one word-level range
// test on the grid's bits, and every comparison of the line's height with an integer is an exact
// orientation test (int64 for lattice endpoints, CGAL's filtered predicate for doubles).
#include "hvg/domain/line_of_sight.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace hvg {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Sign of the orientation of (a, b, p): +1 when p is left of a->b.
int orient(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
  const int64_t c = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  return (c > 0) - (c < 0);
}
int orient(double ax, double ay, double bx, double by, int64_t px, int64_t py) {
  return static_cast<int>(
      CGAL::orientation(Kernel::Point_2(ax, ay), Kernel::Point_2(bx, by),
                        Kernel::Point_2(static_cast<double>(px), static_cast<double>(py))));
}

int64_t floorOf(int64_t v) { return v; }
int64_t floorOf(double v) { return static_cast<int64_t>(std::floor(v)); }
int64_t ceilOf(int64_t v) { return v; }
int64_t ceilOf(double v) { return static_cast<int64_t>(std::ceil(v)); }
bool isInteger(int64_t) { return true; }
bool isInteger(double v) { return std::floor(v) == v; }

// The grid seen in the walk's frame: transposed when the segment is steep.
struct View {
  const Grid& g;
  bool transposed;
  bool blocked(int64_t x, int64_t y) const {
    return transposed ? g.blocked(static_cast<int>(y), static_cast<int>(x))
                      : g.blocked(static_cast<int>(x), static_cast<int>(y));
  }
  // First blocked cell (c, r) with r in [r0, r1] (frame coordinates), or r1 + 1.
  int64_t firstBlockedAcross(int64_t c, int64_t r0, int64_t r1) const {
    return transposed ? g.firstBlockedInRow(static_cast<int>(c), static_cast<int>(r0),
                                            static_cast<int>(r1))
                      : g.firstBlockedInColumn(static_cast<int>(c), static_cast<int>(r0),
                                               static_cast<int>(r1));
  }
  // First blocked cell (c, r) with c in [c0, c1] (frame coordinates), or c1 + 1.
  int64_t firstBlockedAlong(int64_t r, int64_t c0, int64_t c1) const {
    return transposed ? g.firstBlockedInColumn(static_cast<int>(r), static_cast<int>(c0),
                                               static_cast<int>(c1))
                      : g.firstBlockedInRow(static_cast<int>(r), static_cast<int>(c0),
                                            static_cast<int>(c1));
  }
  SegmentCheck report(SegmentRule rule, int64_t x, int64_t y) const {
    SegmentCheck c;
    c.rule = rule;
    c.x = static_cast<int>(transposed ? y : x);
    c.y = static_cast<int>(transposed ? x : y);
    return c;
  }
};

// The height of the line at an integer abscissa, as floor and exactness.
struct Height {
  int64_t floor;
  bool exact;
};

template <class T>
SegmentCheck walk(const View& view, T ax, T ay, T bx, T by) {
  if (bx < ax) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  const int64_t c0 = floorOf(ax);
  const int64_t c1 = ceilOf(bx) - 1;

  if (ay == by) {  // along a row
    if (!isInteger(ay)) {
      const int64_t r = floorOf(ay);
      const int64_t c = view.firstBlockedAlong(r, c0, c1);
      if (c <= c1) return view.report(SegmentRule::kCrossesBlockedCell, c, r);
      return {};
    }
    const int64_t y = floorOf(ay);
    bool upPrev = false;
    bool downPrev = false;
    for (int64_t c = c0; c <= c1; ++c) {
      const bool up = view.blocked(c, y);
      const bool down = view.blocked(c, y - 1);
      if (up && down) return view.report(SegmentRule::kBetweenBlockedCells, c, y);
      if (c > c0 && (up || upPrev) && (down || downPrev))
        return view.report(SegmentRule::kBetweenBlockedCells, c, y);
      upPrev = up;
      downPrev = down;
    }
    return {};
  }

  const int sgn = by > ay ? 1 : -1;
  const double fax = static_cast<double>(ax);
  const double fay = static_cast<double>(ay);
  const double slope = (static_cast<double>(by) - fay) / (static_cast<double>(bx) - fax);
  // sign(y(X) - R) == -orient(A, B, (X, R)) because bx > ax.
  auto heightAt = [&](int64_t xi) {
    int64_t r = static_cast<int64_t>(std::floor(fay + slope * (static_cast<double>(xi) - fax)));
    while (orient(ax, ay, bx, by, xi, r) > 0) --r;       // y(X) < r
    while (orient(ax, ay, bx, by, xi, r + 1) <= 0) ++r;  // y(X) >= r + 1
    return Height{r, orient(ax, ay, bx, by, xi, r) == 0};
  };

  Height left{floorOf(ay), isInteger(ay)};
  for (int64_t c = c0; c <= c1; ++c) {
    const Height right = c == c1 ? Height{floorOf(by), isInteger(by)} : heightAt(c + 1);
    const Height& lo = sgn > 0 ? left : right;
    const Height& hi = sgn > 0 ? right : left;
    const int64_t r0 = lo.floor;
    const int64_t r1 = hi.exact ? hi.floor - 1 : hi.floor;
    if (r0 <= r1) {
      const int64_t r = view.firstBlockedAcross(c, r0, r1);
      if (r <= r1) {
        // Report the first blocked cell along the direction of travel.
        int64_t rr = r;
        if (sgn < 0)
          for (int64_t k = r1; k >= r0; --k)
            if (view.blocked(c, k)) {
              rr = k;
              break;
            }
        return view.report(SegmentRule::kCrossesBlockedCell, c, rr);
      }
    }
    if (c < c1 && right.exact) {  // through lattice vertex (c + 1, right.floor)
      const int64_t x = c + 1;
      const int64_t y = right.floor;
      const bool pinched = sgn > 0 ? view.blocked(x - 1, y) && view.blocked(x, y - 1)
                                   : view.blocked(x - 1, y - 1) && view.blocked(x, y);
      if (pinched) return view.report(SegmentRule::kBetweenBlockedCells, x, y);
    }
    left = right;
  }
  return {};
}

template <class T>
SegmentCheck check(const Grid& grid, T ax, T ay, T bx, T by) {
  if (ax == bx && ay == by) return {};
  // An endpoint outside the map's closure lies in the interior of outside (blocked) cells.
  auto outside = [&](T x, T y) { return x < 0 || y < 0 || x > grid.width() || y > grid.height(); };
  if (outside(ax, ay) || outside(bx, by)) {
    const bool first = outside(ax, ay);
    SegmentCheck c;
    c.rule = SegmentRule::kCrossesBlockedCell;
    // Clamped so that a far-away double (1e300) converts without overflow.
    const auto cell = [](T v) {
      return static_cast<int>(floorOf(std::clamp<T>(v, T(-1000000000), T(1000000000))));
    };
    c.x = cell(first ? ax : bx);
    c.y = cell(first ? ay : by);
    return c;
  }
  const T dx = bx > ax ? bx - ax : ax - bx;
  const T dy = by > ay ? by - ay : ay - by;
  if (dy > dx) return walk<T>(View{grid, true}, ay, ax, by, bx);
  return walk<T>(View{grid, false}, ax, ay, bx, by);
}

}  // namespace

const char* describe(SegmentRule rule) {
  switch (rule) {
    case SegmentRule::kValid:
      return "valid";
    case SegmentRule::kNotFinite:
      return "has a coordinate that is not a finite number";
    case SegmentRule::kCrossesBlockedCell:
      return "meets the interior of a blocked cell";
    case SegmentRule::kBetweenBlockedCells:
      return "passes between two blocked cells (a shared edge, the map border, or a pinch)";
  }
  return "unknown";
}

SegmentCheck checkSegment(const Grid& grid, const Vertex& a, const Vertex& b) {
  return check<int64_t>(grid, a.x, a.y, b.x, b.y);
}

SegmentCheck checkSegment(const Grid& grid, const Point& a, const Point& b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
    SegmentCheck c;
    c.rule = SegmentRule::kNotFinite;
    return c;
  }
  if (isLattice(a) && isLattice(b) && std::abs(a.x) < 1e9 && std::abs(a.y) < 1e9 &&
      std::abs(b.x) < 1e9 && std::abs(b.y) < 1e9)
    return check<int64_t>(grid, static_cast<int64_t>(a.x), static_cast<int64_t>(a.y),
                          static_cast<int64_t>(b.x), static_cast<int64_t>(b.y));
  return check<double>(grid, a.x, a.y, b.x, b.y);
}

}  // namespace hvg
