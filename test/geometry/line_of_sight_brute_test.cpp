// An independent brute-force reference of segment validity, written from the definition in
// docs/geometry.md and compared with checkSegment and lineOfSight (and the blocked cell
// lineOfSight names). It shares no method with the segment tests of src/domain/line_of_sight.cpp:
// it cuts the segment at every crossing with a lattice line
// (exact rational parameters), so that each open piece lies in one open cell or one open cell
// edge, and evaluates the rules at the crossings and at the midpoints of the pieces:
//   (a) a midpoint in the open interior of a blocked cell;
//   (b) a witness point lying in two blocked cells, one in the closed left half-plane of line AB
//       and the other in the closed right half-plane (a shared blocked edge, the border beside a
//       blocked cell, or a pinch passed straight through).
// Rule (a) is also decided a second way, cell by cell: the open segment meets the open square iff
// the three open parameter intervals (0, 1), {t: x(t) in (cx, cx + 1)}, {t: y(t) in (cy, cy + 1)}
// intersect.
//
// Coverage (counted and printed by the tests): every ordered pair of lattice vertices of 200
// random maps (sizes 1..24 x 1..24 including 24 x 24, 1 x N and N x 1; densities 0, 5, ..., 50 %)
// and of 40 pinch-rich maps (perturbed checkerboards); then random points with dyadic coordinates
// (k / 8) and random doubles (near and off the lattice, some outside the map) on smaller maps,
// decided with exact GMP rationals; and lattice segments reaching outside the map.
#include <gtest/gtest.h>

#include <boost/multiprecision/gmp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

#include "hvg/domain/line_of_sight.h"
#include "support/test_support.h"

namespace hvg {
namespace {

/// A small exact rational on int64 (reduced; comparisons by 128-bit cross multiplication).
/// Enough for lattice and k/8 coordinates on maps of a few dozen cells.
struct SmallQ {
  int64_t n = 0;
  int64_t d = 1;
  SmallQ() = default;
  SmallQ(int64_t num) : n(num) {}  // NOLINT: implicit from integers, like a number type
  // Not reduced (speed): on these maps no chain of operations grows a denominator past ~2^25.
  SmallQ(int64_t num, int64_t den) : n(den < 0 ? -num : num), d(den < 0 ? -den : den) {}
};
SmallQ operator+(SmallQ a, SmallQ b) { return {a.n * b.d + b.n * a.d, a.d * b.d}; }
SmallQ operator-(SmallQ a, SmallQ b) { return {a.n * b.d - b.n * a.d, a.d * b.d}; }
SmallQ operator*(SmallQ a, SmallQ b) { return {a.n * b.n, a.d * b.d}; }
SmallQ operator/(SmallQ a, SmallQ b) { return {a.n * b.d, a.d * b.n}; }
__extension__ typedef __int128 Int128;
int cmp(SmallQ a, SmallQ b) {
  const Int128 l = static_cast<Int128>(a.n) * b.d;
  const Int128 r = static_cast<Int128>(b.n) * a.d;
  return (l > r) - (l < r);
}
bool operator<(SmallQ a, SmallQ b) { return cmp(a, b) < 0; }
bool operator>(SmallQ a, SmallQ b) { return cmp(a, b) > 0; }
bool operator<=(SmallQ a, SmallQ b) { return cmp(a, b) <= 0; }
bool operator>=(SmallQ a, SmallQ b) { return cmp(a, b) >= 0; }
bool operator==(SmallQ a, SmallQ b) { return cmp(a, b) == 0; }
int64_t floorQ(SmallQ a) { return a.n >= 0 ? a.n / a.d : -((-a.n + a.d - 1) / a.d); }
int sign(SmallQ a) { return (a.n > 0) - (a.n < 0); }

using BigQ = boost::multiprecision::mpq_rational;
int64_t floorQ(const BigQ& a) {
  using boost::multiprecision::mpz_int;
  const mpz_int n = boost::multiprecision::numerator(a);
  const mpz_int d = boost::multiprecision::denominator(a);  // > 0
  mpz_int q = n / d;                                        // truncates toward zero
  if (q * d != n && n < 0) q -= 1;
  return q.convert_to<int64_t>();
}

template <class Q>
struct QPoint {
  Q x;
  Q y;
};

template <class Q>
int orient(const QPoint<Q>& a, const QPoint<Q>& b, const Q& px, const Q& py) {
  return sign((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x));
}

struct Verdict {
  bool crossesBlocked = false;  // rule (a)
  bool betweenBlocked = false;  // rule (b)
  bool valid() const { return !crossesBlocked && !betweenBlocked; }
};

template <class Q>
bool isIntegerQ(const Q& v) {
  return Q(floorQ(v)) == v;
}

/// -1: the cell lies in the closed right half-plane of a->b, +1: closed left, 0: the line meets
/// its interior.
template <class Q>
int cellSide(const QPoint<Q>& a, const QPoint<Q>& b, int64_t cx, int64_t cy) {
  bool left = true;
  bool right = true;
  for (int k = 0; k < 4; ++k) {
    const int o = orient(a, b, Q(cx + (k & 1)), Q(cy + (k >> 1)));
    if (o < 0) left = false;
    if (o > 0) right = false;
  }
  return left ? 1 : (right ? -1 : 0);
}

/// The reference verdict, and the witness points where rule (b) holds (for checking reports).
template <class Q>
Verdict brute(const Grid& g, const QPoint<Q>& a, const QPoint<Q>& b,
              std::vector<QPoint<Q>>* betweenWitnesses = nullptr) {
  Verdict v;
  if (a.x == b.x && a.y == b.y) return v;  // empty relative interior
  const Q dx = b.x - a.x;
  const Q dy = b.y - a.y;
  static thread_local std::vector<Q> ts;
  static thread_local std::vector<Q> witnesses;
  ts.assign({Q(0), Q(1)});
  witnesses.clear();
  const auto crossings = [&](const Q& from, const Q& to, const Q& d) {
    if (d == Q(0)) return;
    const Q lo = from < to ? from : to;
    const Q hi = from < to ? to : from;
    for (int64_t k = floorQ(lo) + 1; Q(k) < hi; ++k) ts.push_back((Q(k) - from) / d);
  };
  crossings(a.x, b.x, dx);
  crossings(a.y, b.y, dy);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    if (i > 0) witnesses.push_back(ts[i]);
    witnesses.push_back((ts[i] + ts[i + 1]) / Q(2));
  }
  for (const Q& t : witnesses) {
    const Q px = a.x + t * dx;
    const Q py = a.y + t * dy;
    const int64_t fx = floorQ(px);
    const int64_t fy = floorQ(py);
    const bool onX = Q(fx) == px;
    const bool onY = Q(fy) == py;
    if (!onX && !onY && g.blocked(static_cast<int>(fx), static_cast<int>(fy)))
      v.crossesBlocked = true;
    bool left = false;
    bool right = false;
    for (int64_t cx = onX ? fx - 1 : fx; cx <= fx; ++cx)
      for (int64_t cy = onY ? fy - 1 : fy; cy <= fy; ++cy) {
        if (!g.blocked(static_cast<int>(cx), static_cast<int>(cy))) continue;
        const int side = cellSide(a, b, cx, cy);
        left = left || side > 0;
        right = right || side < 0;
      }
    if (left && right) {
      v.betweenBlocked = true;
      if (betweenWitnesses) betweenWitnesses->push_back({px, py});
    }
  }
  return v;
}

/// The open segment meets the open square of cell (cx, cy): the second, per-cell method.
template <class Q>
bool meetsCellInterior(const QPoint<Q>& a, const QPoint<Q>& b, int64_t cx, int64_t cy) {
  Q lo(0);
  Q hi(1);
  const auto clip = [&](const Q& from, const Q& d, int64_t c) {
    if (d == Q(0)) {
      if (!(Q(c) < from && from < Q(c + 1))) hi = lo;  // empty
      return;
    }
    Q t0 = (Q(c) - from) / d;
    Q t1 = (Q(c + 1) - from) / d;
    if (t1 < t0) std::swap(t0, t1);
    if (t0 > lo) lo = t0;
    if (t1 < hi) hi = t1;
  };
  clip(a.x, b.x - a.x, cx);
  clip(a.y, b.y - a.y, cy);
  return lo < hi;
}

template <class Q>
bool crossesByCells(const Grid& g, const QPoint<Q>& a, const QPoint<Q>& b) {
  if (a.x == b.x && a.y == b.y) return false;  // empty relative interior
  const int64_t x0 = floorQ(a.x < b.x ? a.x : b.x);
  const int64_t x1 = floorQ(a.x < b.x ? b.x : a.x);
  const int64_t y0 = floorQ(a.y < b.y ? a.y : b.y);
  const int64_t y1 = floorQ(a.y < b.y ? b.y : a.y);
  for (int64_t cx = x0; cx <= x1; ++cx)
    for (int64_t cy = y0; cy <= y1; ++cy)
      if (g.blocked(static_cast<int>(cx), static_cast<int>(cy)) && meetsCellInterior(a, b, cx, cy))
        return true;
  return false;
}

struct Tally {
  long long pairs = 0;
  long long invalidA = 0;
  long long invalidB = 0;
  long long outside = 0;  // segments with an endpoint outside the map
  int failures = 0;
};

template <class Q>
std::string show(const QPoint<Q>& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}
std::ostream& operator<<(std::ostream& os, const SmallQ& q) {
  const int64_t g = std::gcd(q.n < 0 ? -q.n : q.n, q.d);
  os << q.n / g;
  if (q.d != g) os << "/" << q.d / g;
  return os;
}

/// Compares checkSegment (both directions) with the reference on one segment.
template <class Q, class P>
void compare(const Grid& g, const P& pa, const P& pb, const QPoint<Q>& a, const QPoint<Q>& b,
             bool checkCells, Tally& tally) {
  ++tally.pairs;
  std::vector<QPoint<Q>> witnesses;
  const Verdict ref = brute(g, a, b, &witnesses);
  tally.invalidA += ref.crossesBlocked;
  tally.invalidB += ref.betweenBlocked;
  if (tally.failures > 20) return;  // enough to diagnose
  // With an endpoint outside the map only validity is compared: checkSegment then reports rule
  // (a) at the outside endpoint, even when the segment runs along a lattice line out there.
  const auto inMapQ = [&](const QPoint<Q>& p) {
    return p.x >= Q(0) && p.y >= Q(0) && p.x <= Q(g.width()) && p.y <= Q(g.height());
  };
  const bool inMap = inMapQ(a) && inMapQ(b);
  if (!inMap) ++tally.outside;
  const auto fail = [&](const std::string& what) {
    ++tally.failures;
    ADD_FAILURE() << what << "\nsegment " << show(a) << " -> " << show(b) << " on the " << g.width()
                  << " x " << g.height() << " map:\n"
                  << g.toString() << "reference: (a) " << ref.crossesBlocked << " (b) "
                  << ref.betweenBlocked;
  };
  if (checkCells && crossesByCells(g, a, b) != ref.crossesBlocked)
    fail("the two reference methods for rule (a) disagree");
  for (int dir = 0; dir < 2; ++dir) {
    if ((dir == 0 ? lineOfSight(g, pa, pb) : lineOfSight(g, pb, pa)) != ref.valid())
      fail(std::string("lineOfSight ") + (dir ? "(reversed) " : "") + "disagrees");
    const SegmentCheck c = dir == 0 ? checkSegment(g, pa, pb) : checkSegment(g, pb, pa);
    if (c.valid() != ref.valid()) {
      fail(std::string("checkSegment ") + (dir ? "(reversed) " : "") + "says " + describe(c.rule) +
           " at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")");
      continue;
    }
    if (!inMap) continue;
    if (c.rule == SegmentRule::kCrossesBlockedCell) {
      if (!ref.crossesBlocked) fail("checkSegment reports rule (a) but only rule (b) holds");
      // The reported cell is blocked and met.
      if (!g.blocked(c.x, c.y) || !meetsCellInterior(a, b, c.x, c.y))
        fail("the reported cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
             ") is not a blocked cell the segment meets");
    }
    if (c.rule == SegmentRule::kBetweenBlockedCells) {
      if (!ref.betweenBlocked) fail("checkSegment reports rule (b) but only rule (a) holds");
      bool near = false;
      for (const QPoint<Q>& w : witnesses)
        near = near || (w.x >= Q(c.x) && w.x <= Q(c.x + 1) && w.y >= Q(c.y) && w.y <= Q(c.y + 1));
      if (!near)
        fail("the reported place (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
             ") is not where the segment passes between blocked cells");
    }
  }
}

/// Every ordered pair of lattice vertices (each unordered pair once, checked both ways).
void allLatticePairs(const Grid& g, Tally& tally) {
  std::vector<Vertex> vs;
  for (int y = 0; y <= g.height(); ++y)
    for (int x = 0; x <= g.width(); ++x) vs.push_back({x, y});
  for (size_t i = 0; i < vs.size(); ++i)
    for (size_t j = i + 1; j < vs.size(); ++j) {
      const QPoint<SmallQ> a{vs[i].x, vs[i].y};
      const QPoint<SmallQ> b{vs[j].x, vs[j].y};
      compare(g, vs[i], vs[j], a, b, true, tally);
      // The blocked cell lineOfSight names is one whose interior the segment meets.
      Vertex cell{-1000, -1000};
      if (!lineOfSight(g, vs[i], vs[j], &cell) && cell.x != -1000 &&
          (!g.blocked(cell.x, cell.y) || !meetsCellInterior(a, b, cell.x, cell.y)))
        ADD_FAILURE() << "lineOfSight names cell (" << cell.x << ", " << cell.y
                      << "), not a blocked cell the segment meets: " << show(a) << " -> " << show(b)
                      << "\n"
                      << g.toString();
    }
}

Grid pinchMap(int w, int h, uint64_t seed) {
  // A checkerboard (a pinch at every interior vertex) with 20 % of the cells flipped.
  std::mt19937_64 rng(seed);
  Grid g(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool b = (x + y) % 2 == 0;
      if (rng() % 5 == 0) b = !b;
      if (b) g.setBlocked(x, y, true);
    }
  return g;
}

TEST(LineOfSightBrute, EveryLatticePairOfRandomMaps) {
  std::mt19937_64 rng(20210202);
  Tally tally;
  int maps = 0;
  for (int i = 0; i < 200; ++i) {
    int w = 1 + static_cast<int>(rng() % 24);
    int h = 1 + static_cast<int>(rng() % 24);
    if (i % 40 == 0) w = h = 24;
    if (i % 40 == 1) w = 1;
    if (i % 40 == 2) h = 1;
    const double density = 0.05 * (i % 11);  // 0 %, 5 %, ..., 50 %
    const Grid g = test::randomGrid(w, h, density, 1000 + static_cast<uint64_t>(i));
    allLatticePairs(g, tally);
    ++maps;
  }
  std::printf(
      "[ info ] %d random maps, %lld lattice segments (each checked both ways), "
      "%lld break rule (a), %lld rule (b)\n",
      maps, tally.pairs, tally.invalidA, tally.invalidB);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.invalidA, 0);
  EXPECT_GT(tally.invalidB, 0);
  EXPECT_GT(tally.pairs - tally.invalidA - tally.invalidB, 0);
}

TEST(LineOfSightBrute, EveryLatticePairOfPinchMaps) {
  Tally tally;
  for (int i = 0; i < 40; ++i) {
    const int w = 4 + (i * 7) % 17;
    const int h = 4 + (i * 11) % 17;
    allLatticePairs(pinchMap(w, h, 77 + static_cast<uint64_t>(i)), tally);
  }
  std::printf("[ info ] 40 pinch maps, %lld lattice segments, %lld break rule (a), %lld rule (b)\n",
              tally.pairs, tally.invalidA, tally.invalidB);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.invalidB, 0);
}

TEST(LineOfSightBrute, LatticeEndpointsAroundTheMap) {
  // Every pair of vertices in [-1, W + 1] x [-1, H + 1]: segments leaving the map (validity only)
  // and segments along the border from outside corners.
  Tally tally;
  for (int m = 0; m < 30; ++m) {
    const int w = 1 + m % 7;
    const int h = 1 + (m * 3) % 8;
    const Grid g = test::randomGrid(w, h, 0.03 * (m % 10), 300 + static_cast<uint64_t>(m));
    std::vector<Vertex> vs;
    for (int y = -1; y <= h + 1; ++y)
      for (int x = -1; x <= w + 1; ++x) vs.push_back({x, y});
    for (size_t i = 0; i < vs.size(); ++i)
      for (size_t j = i + 1; j < vs.size(); ++j)
        compare(g, vs[i], vs[j], QPoint<SmallQ>{vs[i].x, vs[i].y}, QPoint<SmallQ>{vs[j].x, vs[j].y},
                true, tally);
  }
  std::printf("[ info ] 30 maps, %lld lattice segments around the map (%lld leave it)\n",
              tally.pairs, tally.outside);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.outside, 0);
}

TEST(LineOfSightBrute, DyadicEndpoints) {
  // Coordinates k / 8 in [-1/4, W + 1/4]: on lattice lines, on vertices, and off them.
  std::mt19937_64 rng(8);
  Tally tally;
  for (int m = 0; m < 60; ++m) {
    const int w = 1 + static_cast<int>(rng() % 12);
    const int h = 1 + static_cast<int>(rng() % 12);
    const Grid g = m % 3 == 0 ? pinchMap(w, h, static_cast<uint64_t>(m))
                              : test::randomGrid(w, h, 0.05 * (m % 9), static_cast<uint64_t>(m));
    const auto coord = [&](int side) {
      const int64_t k = static_cast<int64_t>(rng() % static_cast<uint64_t>(8 * side + 5)) - 2;
      // Snap to the lattice half of the time so that edges and vertices are hit often.
      return rng() % 2 ? (k / 8) * 8 : k;
    };
    for (int s = 0; s < 3000; ++s) {
      const int64_t k[4] = {coord(w), coord(h), coord(w), coord(h)};
      const QPoint<SmallQ> a{SmallQ(k[0], 8), SmallQ(k[1], 8)};
      const QPoint<SmallQ> b{SmallQ(k[2], 8), SmallQ(k[3], 8)};
      const Point pa{static_cast<double>(k[0]) / 8, static_cast<double>(k[1]) / 8};
      const Point pb{static_cast<double>(k[2]) / 8, static_cast<double>(k[3]) / 8};
      compare(g, pa, pb, a, b, true, tally);
    }
  }
  std::printf(
      "[ info ] 60 maps, %lld segments with k/8 endpoints (%lld with one outside the map), "
      "%lld rule (a), %lld rule (b)\n",
      tally.pairs, tally.outside, tally.invalidA, tally.invalidB);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.invalidB, 0);
}

TEST(LineOfSightBrute, RandomDoubleEndpoints) {
  // Doubles decided with exact GMP rationals: uniform, one ulp away from lattice lines, and
  // exactly on them.
  std::mt19937_64 rng(64);
  Tally tally;
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  for (int m = 0; m < 40; ++m) {
    const int w = 1 + static_cast<int>(rng() % 10);
    const int h = 1 + static_cast<int>(rng() % 10);
    const Grid g = m % 4 == 0 ? pinchMap(w, h, static_cast<uint64_t>(m + 500))
                              : test::randomGrid(w, h, 0.06 * (m % 8), static_cast<uint64_t>(m));
    const auto coord = [&](int side) {
      const double u = uniform(-0.2, side + 0.2);
      switch (rng() % 4) {
        case 0:
          return u;
        case 1:
          return std::round(u);
        case 2:
          return std::nextafter(std::round(u), rng() % 2 ? 1e9 : -1e9);
        default:
          return std::round(u * 2) / 2;
      }
    };
    for (int s = 0; s < 600; ++s) {
      const Point pa{coord(w), coord(h)};
      Point pb{coord(w), coord(h)};
      if (s % 5 == 0) {  // through a lattice vertex: b = a + 2 (v - a) for a vertex v
        const double vx = std::round(uniform(0, w));
        const double vy = std::round(uniform(0, h));
        pb = {pa.x + 2 * (vx - pa.x), pa.y + 2 * (vy - pa.y)};
      }
      const QPoint<BigQ> a{BigQ(pa.x), BigQ(pa.y)};
      const QPoint<BigQ> b{BigQ(pb.x), BigQ(pb.y)};
      compare(g, pa, pb, a, b, true, tally);
    }
  }
  std::printf(
      "[ info ] 40 maps, %lld segments with double endpoints (%lld with one outside the "
      "map), %lld rule (a), %lld (b)\n",
      tally.pairs, tally.outside, tally.invalidA, tally.invalidB);
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.invalidB, 0);
}

}  // namespace
}  // namespace hvg
