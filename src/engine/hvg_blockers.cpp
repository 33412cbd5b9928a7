// Blocked boxes and their shadows: a blocked cell that a line-of-sight test found is grown into a
// box of blocked cells, and the box hides, exactly, every later candidate behind it from the same
// expanded vertex (docs/algorithm.md, "Blocked boxes").
#include <algorithm>
#include <cstdint>

#include "hvg_internal.h"

namespace hvg::detail {

namespace {

constexpr int64_t kMaxGrow = 64;  // cells each way: bounds the work of one growth

// Cells of one kind of line (rows or columns) as bit strips: line k is bits(k), cell c of it
// bit c + 1; lines 0 .. lines - 1 and cells 0 .. cells - 1 are the map's.
struct Lines {
  const Grid& grid;
  bool rows;
  const uint64_t* bits(int64_t k) const {
    return rows ? grid.rowBits(static_cast<int>(k)) : grid.columnBits(static_cast<int>(k));
  }
  int64_t lines() const { return rows ? grid.height() : grid.width(); }
  int64_t cells() const { return rows ? grid.width() : grid.height(); }
};

bool bitSet(const uint64_t* p, int64_t i) {
  return ((p[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1U) != 0;
}

// Every bit lo .. hi (lo <= hi) of the strip is set.
bool allSet(const uint64_t* p, int64_t lo, int64_t hi) {
  auto w = static_cast<size_t>(lo) >> 6;
  const auto last = static_cast<size_t>(hi) >> 6;
  uint64_t clear = ~p[w] & (~uint64_t{0} << (lo & 63));
  for (; w != last; clear = ~p[++w])
    if (clear) return false;
  return (clear & (~uint64_t{0} >> (63 - (hi & 63)))) == 0;
}

// The run of set bits through bit `at` (set), within bits lo .. hi, as [first, last].
void runThrough(const uint64_t* p, int64_t at, int64_t lo, int64_t hi, int64_t& first,
                int64_t& last) {
  last = at;
  while (last < hi && bitSet(p, last + 1)) {
    const int64_t w = (last + 1) >> 6;
    const uint64_t clear = ~p[w] & (~uint64_t{0} << ((last + 1) & 63));
    last =
        clear ? std::min(hi, (w << 6) + __builtin_ctzll(clear) - 1) : std::min(hi, (w << 6) + 63);
  }
  first = at;
  while (first > lo && bitSet(p, first - 1)) {
    const int64_t w = (first - 1) >> 6;
    const uint64_t clear = ~p[w] & (~uint64_t{0} >> (63 - ((first - 1) & 63)));
    first = clear ? std::max(lo, (w << 6) + 64 - __builtin_clzll(clear)) : std::max(lo, w << 6);
  }
}

}  // namespace

BlockedBox growBlockedBox(const Grid& grid, const Vertex& cell, bool alongRows) {
  const Lines l{grid, alongRows};
  const int64_t k = alongRows ? cell.y : cell.x;  // the cell's line
  const int64_t c = alongRows ? cell.x : cell.y;  // its place on the line
  int64_t first = 0;
  int64_t last = 0;
  runThrough(l.bits(k), c + 1, std::max<int64_t>(1, c + 1 - kMaxGrow),
             std::min(l.cells(), c + 1 + kMaxGrow), first, last);
  int64_t k0 = k;
  int64_t k1 = k;
  while (k0 > 0 && k - k0 < kMaxGrow && allSet(l.bits(k0 - 1), first, last)) --k0;
  while (k1 + 1 < l.lines() && k1 - k < kMaxGrow && allSet(l.bits(k1 + 1), first, last)) ++k1;
  const auto c0 = static_cast<int32_t>(first - 1);  // cells first - 1 .. last - 1
  const auto c1 = static_cast<int32_t>(last);
  const auto lo = static_cast<int32_t>(k0);
  const auto hi = static_cast<int32_t>(k1 + 1);
  return alongRows ? BlockedBox{c0, lo, c1, hi} : BlockedBox{lo, c0, hi, c1};
}

bool BoxShadow::make(const BlockedBox& b, const Vertex& u) {
  if (u.x >= b.x0 && u.x <= b.x1 && u.y >= b.y0 && u.y <= b.y1) return false;
  const int64_t xs[2] = {int64_t{b.x0} - u.x, int64_t{b.x1} - u.x};
  const int64_t ys[2] = {int64_t{b.y0} - u.y, int64_t{b.y1} - u.y};
  // The extreme corners: u is outside the closed box, so its corners span less than a half-turn
  // from u. Of two corners on one ray from u the nearer one is the extreme (the chord through it
  // then runs along the box's edge facing u).
  auto norm = [](int64_t x, int64_t y) { return x * x + y * y; };
  int first = 0;
  int last = 0;
  for (int i = 1; i < 4; ++i) {
    const int64_t x = xs[i & 1];
    const int64_t y = ys[i >> 1];
    const int64_t cf = cross(xs[first & 1], ys[first >> 1], x, y);
    if (cf < 0 || (cf == 0 && norm(x, y) < norm(xs[first & 1], ys[first >> 1]))) first = i;
    const int64_t cl = cross(xs[last & 1], ys[last >> 1], x, y);
    if (cl > 0 || (cl == 0 && norm(x, y) < norm(xs[last & 1], ys[last >> 1]))) last = i;
  }
  e1x_ = xs[first & 1];
  e1y_ = ys[first >> 1];
  e2x_ = xs[last & 1];
  e2y_ = ys[last >> 1];
  // The chord's line through e1 and e2; u (the origin) is on its positive side.
  a_ = e1y_ - e2y_;
  b_ = e2x_ - e1x_;
  c_ = -(a_ * e1x_ + b_ * e1y_);
  return c_ > 0;
}

}  // namespace hvg::detail
