// Shadows of the blocked cells near a lattice vertex u: the directions in which every segment
// from u to a vertex at Chebyshev distance >= kRadius is rejected by checkSegment. See
// docs/algorithm.md ("Shadows and buckets") for why each covered direction is exact.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <numeric>

#include "hvg_internal.h"

namespace hvg::detail {

namespace {

constexpr int kR = ShadowTable::kRadius;
constexpr int kSide = 2 * kR;

int half(int64_t x, int64_t y) { return y < 0 || (y == 0 && x < 0) ? 1 : 0; }

int64_t cross(int64_t ax, int64_t ay, int64_t bx, int64_t by) { return ax * by - ay * bx; }

// Direction a comes strictly before direction b counterclockwise from (1, 0).
bool angleLess(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
  const int ha = half(ax, ay);
  const int hb = half(bx, by);
  if (ha != hb) return ha < hb;
  return cross(ax, ay, bx, by) > 0;
}

}  // namespace

struct ShadowTable::Directions {
  std::vector<Vertex> dirs;  // sorted by angle from (1, 0)
  size_t elements = 0;       // 2 per direction: the direction, then the open arc after it
  size_t words = 0;
  // Per cell (cy * kSide + cx, the block's cells (cx - kR, cy - kR) relative to u): the open
  // extent of the cell, of it with its right neighbour, of it with its upper neighbour.
  std::vector<uint64_t> cell, rowPair, colPair;
  // Per lattice offset (oy + kR) * kSide + (ox + kR), |ox|, |oy| < kR: its direction's element.
  std::vector<uint32_t> pointElement;

  Directions() {
    for (int y = -kR; y <= kR; ++y)
      for (int x = -kR; x <= kR; ++x)
        if ((x != 0 || y != 0) && std::gcd(std::abs(x), std::abs(y)) == 1) dirs.push_back({x, y});
    std::sort(dirs.begin(), dirs.end(),
              [](const Vertex& a, const Vertex& b) { return angleLess(a.x, a.y, b.x, b.y); });
    elements = 2 * dirs.size();
    words = (elements + 63) / 64;
    const size_t cells = static_cast<size_t>(kSide) * kSide;
    cell.assign(cells * words, 0);
    rowPair.assign(cells * words, 0);
    colPair.assign(cells * words, 0);
    pointElement.assign(cells, 0);
    for (int cy = 0; cy < kSide; ++cy)
      for (int cx = 0; cx < kSide; ++cx) {
        const int x = cx - kR;
        const int y = cy - kR;
        const size_t at = static_cast<size_t>(cy) * kSide + static_cast<size_t>(cx);
        openExtent(x, y, x + 1, y + 1, &cell[at * words]);
        if (cx + 1 < kSide) openExtent(x, y, x + 2, y + 1, &rowPair[at * words]);
        if (cy + 1 < kSide) openExtent(x, y, x + 1, y + 2, &colPair[at * words]);
        if (x != 0 || y != 0) pointElement[at] = static_cast<uint32_t>(element(x, y));
      }
  }

  // 2 i when (dx, dy) is direction i, 2 i + 1 when it lies strictly between i and i + 1.
  size_t element(int64_t dx, int64_t dy) const {
    size_t lo = 0;  // dirs[0] = (1, 0) is not after any direction
    size_t hi = dirs.size();
    while (hi - lo > 1) {
      const size_t mid = (lo + hi) / 2;
      if (angleLess(dx, dy, dirs[mid].x, dirs[mid].y))
        hi = mid;
      else
        lo = mid;
    }
    const Vertex& d = dirs[lo];
    const bool same = cross(d.x, d.y, dx, dy) == 0 && half(d.x, d.y) == half(dx, dy);
    return same ? 2 * lo : 2 * lo + 1;
  }

  // The elements of the first and last corner counterclockwise of a box [x0, x1] x [y0, y1]
  // relative to u, u outside the open box and not on an edge other than at a corner: its other
  // corners span less than a half-turn.
  void extremes(int64_t x0, int64_t y0, int64_t x1, int64_t y1, size_t& lo, size_t& hi) const {
    const int64_t cs[4][2] = {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}};
    int first = -1;
    int last = -1;
    for (int i = 0; i < 4; ++i) {
      if (cs[i][0] == 0 && cs[i][1] == 0) continue;
      if (first < 0 || cross(cs[first][0], cs[first][1], cs[i][0], cs[i][1]) < 0) first = i;
      if (last < 0 || cross(cs[last][0], cs[last][1], cs[i][0], cs[i][1]) > 0) last = i;
    }
    lo = element(cs[first][0], cs[first][1]);
    hi = element(cs[last][0], cs[last][1]);
  }

  // Marks every element strictly inside the box's angular extent. A box with u on an edge
  // (not a corner) spans a half-turn; it is left out (conservative).
  void openExtent(int x0, int y0, int x1, int y1, uint64_t* mask) const {
    const bool uInClosure = x0 <= 0 && 0 <= x1 && y0 <= 0 && 0 <= y1;
    const bool uCorner = (x0 == 0 || x1 == 0) && (y0 == 0 || y1 == 0);
    if (uInClosure && !uCorner) return;
    size_t lo = 0;
    size_t hi = 0;
    extremes(x0, y0, x1, y1, lo, hi);
    for (size_t e = (lo + 1) % elements; e != hi; e = (e + 1) % elements)
      mask[e >> 6] |= uint64_t{1} << (e & 63);
  }
};

ShadowTable::ShadowTable()
    : dirs_([]() -> const Directions& {
        static const Directions table;  // immutable once built (thread-safe initialisation)
        return table;
      }()),
      covered_(dirs_.words, 0) {}

void ShadowTable::compute(const Grid& grid, const Vertex& u) {
  std::fill(covered_.begin(), covered_.end(), 0);
  const size_t words = dirs_.words;
  // Row cy of the block as kSide bits: bit cx is cell (u.x + cx - kR, u.y + cy - kR).
  uint32_t row[kSide + 1];
  const int64_t bit0 = static_cast<int64_t>(u.x) - kR + 1;  // bit of the block's first cell
  for (int cy = 0; cy < kSide; ++cy) {
    const int y = u.y + cy - kR;
    if (y < -1 || y > grid.height()) {
      row[cy] = (1U << kSide) - 1;
      continue;
    }
    const uint64_t* bits = grid.rowBits(y);
    uint32_t r = 0;
    for (int cx = 0; cx < kSide; ++cx) {
      const int64_t b = bit0 + cx;
      const int64_t x = b - 1;
      const bool blocked =
          x < 0 || x >= grid.width() || ((bits[static_cast<size_t>(b) >> 6] >> (b & 63)) & 1U);
      r |= static_cast<uint32_t>(blocked) << cx;
    }
    row[cy] = r;
  }
  row[kSide] = 0;
  auto orMask = [&](const std::vector<uint64_t>& masks, size_t at) {
    const uint64_t* m = &masks[at * words];
    for (size_t w = 0; w < words; ++w) covered_[w] |= m[w];
  };
  for (int cy = 0; cy < kSide; ++cy) {
    const uint32_t r = row[cy];
    const uint32_t right = r & (r >> 1) & ((1U << (kSide - 1)) - 1);
    const uint32_t up = cy + 1 < kSide ? r & row[cy + 1] : 0;
    for (uint32_t m = r; m; m &= m - 1) {
      const int cx = __builtin_ctz(m);
      const size_t at = static_cast<size_t>(cy) * kSide + static_cast<size_t>(cx);
      orMask(dirs_.cell, at);
      if ((right >> cx) & 1U) orMask(dirs_.rowPair, at);
      if ((up >> cx) & 1U) orMask(dirs_.colPair, at);
    }
  }
  // A ray through a pinch q (q != u, nearer than kRadius) is rejected beyond q: it either enters
  // one of q's blocked cells or passes between them.
  for (int cy = 1; cy < kSide; ++cy) {
    const uint32_t lo = row[cy - 1];
    const uint32_t hi = row[cy];
    // Vertex cx (offset cx - kR) has SW = lo bit cx - 1, SE = lo bit cx, NW = hi bit cx - 1, NE =
    // hi bit cx.
    const uint32_t sw = lo << 1, se = lo, nw = hi << 1, ne = hi;
    uint32_t pinch = ((sw & ne & ~se & ~nw) | (se & nw & ~sw & ~ne)) & ~1U & ((1U << kSide) - 1);
    if (cy == kR) pinch &= ~(1U << kR);  // u itself
    for (; pinch; pinch &= pinch - 1) {
      const int cx = __builtin_ctz(pinch);
      const size_t e =
          dirs_.pointElement[static_cast<size_t>(cy) * kSide + static_cast<size_t>(cx)];
      covered_[e >> 6] |= uint64_t{1} << (e & 63);
    }
  }
}

bool ShadowTable::covers(int64_t dx, int64_t dy) const {
  const size_t e = dirs_.element(dx, dy);
  return (covered_[e >> 6] >> (e & 63)) & 1U;
}

bool ShadowTable::coversBox(int64_t x0, int64_t y0, int64_t x1, int64_t y1) const {
  size_t lo = 0;
  size_t hi = 0;
  dirs_.extremes(x0, y0, x1, y1, lo, hi);
  for (size_t e = lo;; e = (e + 1) % dirs_.elements) {
    if (!((covered_[e >> 6] >> (e & 63)) & 1U)) return false;
    if (e == hi) return true;
  }
}

}  // namespace hvg::detail
