// The segment walk (checkSegment) and the one segment predicate (lineOfSight). The walk puts the
// segment in a frame where it is x-major and runs left to right (transposing the grid for steep
// segments); each column it crosses is then one word-level range test on the grid's bits, and
// every comparison of the line's height with an integer is an exact orientation test (int64 for
// lattice endpoints, CGAL's filtered predicate for doubles). lineOfSight decides lattice segments
// strip by strip on the grid's raw bit rows and columns (docs/geometry.md, "The segment
// predicate") and lets the walk decide only segments with an end off the lattice.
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

namespace {

// The first set bit among bits lo .. hi (lo <= hi) of a bit strip, or -1.
inline int64_t firstBit(const uint64_t* p, int64_t lo, int64_t hi) {
  auto w = static_cast<size_t>(lo) >> 6;
  const auto last = static_cast<size_t>(hi) >> 6;
  uint64_t word = p[w] & (~uint64_t{0} << (lo & 63));
  for (; w != last; word = p[++w])
    if (word) return static_cast<int64_t>(w << 6) + __builtin_ctzll(word);
  word &= ~uint64_t{0} >> (63 - (hi & 63));
  return word ? static_cast<int64_t>(w << 6) + __builtin_ctzll(word) : -1;
}

inline bool bitAt(const uint64_t* p, int64_t i) {
  return ((p[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1U) != 0;
}

// Along a lattice line between cells c0 .. c1 of the strips p (before the line) and q (after
// it), cell c at bit c + 1: invalid where both cells beside an edge are blocked (rule (b) along
// a shared edge or the border) or, at an inner vertex, where a blocked cell before the line and
// one after it meet there (the walk's "(up or previous up) and (down or previous down)"). With
// more than one cell, the first rule is contained in the second at the neighbouring vertex.
bool alongLine(const uint64_t* p, const uint64_t* q, int64_t c0, int64_t c1) {
  if (c0 == c1) return !(bitAt(p, c0 + 1) && bitAt(q, c0 + 1));
  const int64_t lo = c0 + 1;  // vertex c0 + 1 .. c1 at bits c0 + 1 .. c1: cells bit, bit + 1
  const int64_t hi = c1;
  const auto first = static_cast<size_t>(lo) >> 6;
  const auto last = static_cast<size_t>(hi) >> 6;
  // The word after the last is read only when its bit 0 is the cell after vertex hi: past the
  // strip's end otherwise (the border row or column is the last in memory).
  const bool needNext = (hi & 63) == 63;
  for (size_t w = first;; ++w) {
    const bool next = w != last || needNext;
    const uint64_t p1 = (p[w] >> 1) | (next ? p[w + 1] << 63 : 0);
    const uint64_t q1 = (q[w] >> 1) | (next ? q[w + 1] << 63 : 0);
    uint64_t bad = (p[w] | p1) & (q[w] | q1);
    if (w == first) bad &= ~uint64_t{0} << (lo & 63);
    if (w == last) return (bad & (~uint64_t{0} >> (63 - (hi & 63)))) == 0;
    if (bad) return false;
  }
}

// Where a strip test found a blocked cell: strip j, bit (cell + 1).
struct StripHit {
  int64_t strip = -1;
  int64_t bit = 0;
};

// A segment from (am, an) to (am + major, an + step * minor) of a frame where it is x-major
// (0 < minor <= major): strip j (0 <= j < minor) lies between the minor lines an + step * j and
// an + step * (j + 1), strip(j) its bits (cell c at bit c + 1). The segment crosses the minor
// lines at m_j = am + j * major / minor and meets cells floor(m_j) .. ceil(m_{j+1}) - 1 of strip
// j; where m_j is an integer (0 < j < minor) it passes through a lattice vertex and is pinched
// there if cell m_j - 1 of strip j and cell m_j of strip j - 1 are blocked. These are all of
// checkSegment's rules for such a segment inside the map. The m_j are stepped exactly (quotient
// and remainder), strips alternately from both ends: blocked segments are mostly blocked near one.
// A blocked cell found by a strip test is written to hit (rule (a); a pinch leaves it alone).
bool acrossStrips(const uint64_t* strip0, ptrdiff_t stride, int64_t am, int64_t major,
                  int64_t minor, StripHit& hit) {
  auto strip = [&](int64_t j) { return strip0 + static_cast<ptrdiff_t>(j) * stride; };
  auto pinched = [&](int64_t j, int64_t x) {  // vertex x between strips j - 1 and j
    return bitAt(strip(j), x) && bitAt(strip(j - 1), x + 1);
  };
  auto blocked = [&](int64_t j, int64_t lo, int64_t hi) {
    const int64_t bit = firstBit(strip(j), lo, hi);
    if (bit < 0) return false;
    hit = {j, bit};
    return true;
  };
  const int64_t stepQ = major / minor;
  const int64_t stepR = major % minor;
  int64_t jf = 0, qf = 0, rf = 0;          // front: m_jf = am + qf + rf / minor
  int64_t jb = minor, qb = major, rb = 0;  // back: m_jb
  while (true) {
    const int64_t lo = am + qf;  // strip jf, from a's end
    qf += stepQ;
    rf += stepR;
    if (rf >= minor) {
      rf -= minor;
      ++qf;
    }
    if (blocked(jf, lo + 1, am + qf + (rf != 0))) return false;
    if (++jf >= jb) return true;
    if (rf == 0 && pinched(jf, am + qf)) return false;
    const int64_t hi = am + qb + (rb != 0);  // strip jb - 1, from b's end (hi: its bit + 1)
    qb -= stepQ;
    rb -= stepR;
    if (rb < 0) {
      rb += minor;
      --qb;
    }
    if (blocked(--jb, am + qb + 1, hi)) return false;
    if (jf >= jb) return true;
    if (rb == 0 && pinched(jb, am + qb)) return false;
  }
}

// An exact negative test for a segment with an end off the lattice (an RRT path's s or g): true
// only if the segment meets the interior of a blocked cell. The points a + i (b - a) / n at every
// half cell along the major axis, alternately from both ends, are computed in doubles (within
// about 3 ulps of the larger coordinate of the true point at that parameter: far below 1e-7
// cells on any map that fits in memory), so one found at least 1e-7 inside a blocked cell proves
// that the segment meets that cell's interior (rule (a)). Both ends lie inside [0, W] x [0, H],
// so truncation is the floor.
bool sampledBlocked(const Grid& grid, const Point& a, const Point& b) {
  constexpr double kInside = 1e-7;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double major = std::max(std::abs(dx), std::abs(dy));
  const auto n = static_cast<int64_t>(2.0 * major) + 1;
  if (n < 2) return false;
  const double sx = dx / static_cast<double>(n);
  const double sy = dy / static_cast<double>(n);
  auto hit = [&](int64_t i) {
    const double x = a.x + static_cast<double>(i) * sx;
    const double y = a.y + static_cast<double>(i) * sy;
    const auto cx = static_cast<int64_t>(x);
    const auto cy = static_cast<int64_t>(y);
    const double fx = x - static_cast<double>(cx);
    const double fy = y - static_cast<double>(cy);
    if (fx < kInside || fx > 1.0 - kInside || fy < kInside || fy > 1.0 - kInside) return false;
    return grid.blocked(static_cast<int>(cx), static_cast<int>(cy));
  };
  for (int64_t lo = 1, hi = n - 1; lo <= hi; ++lo, --hi)
    if (hit(lo) || (hi != lo && hit(hi))) return true;
  return false;
}

}  // namespace

bool lineOfSight(const Grid& grid, const Vertex& a, const Vertex& b, Vertex* blockedCell) {
  if (a == b) return true;
  if (!grid.contains(a) || !grid.contains(b)) return false;
  if (a.y == b.y)
    return alongLine(grid.rowBits(a.y - 1), grid.rowBits(a.y), std::min(a.x, b.x),
                     std::max(a.x, b.x) - 1);
  if (a.x == b.x)
    return alongLine(grid.columnBits(a.x - 1), grid.columnBits(a.x), std::min(a.y, b.y),
                     std::max(a.y, b.y) - 1);
  const int64_t dx = int64_t{b.x} - a.x;
  const int64_t dy = int64_t{b.y} - a.y;
  const bool steep = std::abs(dy) > std::abs(dx);
  // Frame: the major axis left to right from s; the minor coordinate an steps up or down.
  const bool flip = steep ? dy < 0 : dx < 0;
  const Vertex& s = flip ? b : a;
  const int64_t major = std::abs(steep ? dy : dx);
  const int64_t minor = std::abs(steep ? dx : dy);
  const bool up = steep ? (flip ? -dx : dx) > 0 : (flip ? -dy : dy) > 0;
  const int an = steep ? s.x : s.y;
  const int k0 = up ? an : an - 1;  // strip 0
  const uint64_t* strip0 = steep ? grid.columnBits(k0) : grid.rowBits(k0);
  const auto words = static_cast<ptrdiff_t>(steep ? grid.columnWords() : grid.rowWords());
  StripHit hit;
  if (acrossStrips(strip0, up ? words : -words, steep ? s.y : s.x, major, minor, hit)) return true;
  if (blockedCell && hit.strip >= 0) {
    const auto k = static_cast<int32_t>(up ? an + hit.strip : an - 1 - hit.strip);
    const auto c = static_cast<int32_t>(hit.bit - 1);
    *blockedCell = steep ? Vertex{k, c} : Vertex{c, k};
  }
  return false;
}

bool lineOfSight(const Grid& grid, const Vertex& a, const Vertex& b) {
  return lineOfSight(grid, a, b, nullptr);
}

bool lineOfSight(const Grid& grid, const Point& a, const Point& b) {
  constexpr double kLatticeRange = 1e9;  // checkSegment's integer range
  if (isLattice(a) && isLattice(b) && std::abs(a.x) < kLatticeRange &&
      std::abs(a.y) < kLatticeRange && std::abs(b.x) < kLatticeRange &&
      std::abs(b.y) < kLatticeRange)
    return lineOfSight(grid, toVertex(a), toVertex(b));
  const auto inside = [&](const Point& p) {
    return p.x >= 0 && p.y >= 0 && p.x <= grid.width() && p.y <= grid.height();
  };
  if (inside(a) && inside(b) && sampledBlocked(grid, a, b)) return false;
  return checkSegment(grid, a, b).valid();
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
