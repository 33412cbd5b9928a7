#include "hvg/search/lattice.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/util/error.h"

namespace hvg {

double OctileLength::value() const {
  return static_cast<double>(straight) + static_cast<double>(diagonal) * search_detail::kSqrt2;
}

int compareOctile(const OctileLength& a, const OctileLength& b) {
  const int64_t ds = a.straight - b.straight;
  const int64_t dd = a.diagonal - b.diagonal;
  // The sign of ds + dd * sqrt2; sqrt2 is irrational, so it is zero only if both are.
  if (dd == 0) return (ds > 0) - (ds < 0);
  if (ds == 0) return (dd > 0) - (dd < 0);
  if ((ds > 0) == (dd > 0)) return ds > 0 ? 1 : -1;
  const uint64_t s2 =
      static_cast<uint64_t>(ds < 0 ? -ds : ds) * static_cast<uint64_t>(ds < 0 ? -ds : ds);
  const uint64_t d = static_cast<uint64_t>(dd < 0 ? -dd : dd);
  const uint64_t d2 = 2 * d * d;
  // ds and dd have opposite signs: the one with the larger square decides.
  if (ds > 0) return s2 > d2 ? 1 : -1;
  return d2 > s2 ? 1 : -1;
}

OctileLength octileDistance(const Vertex& a, const Vertex& b) {
  const int64_t dx = std::abs(static_cast<int64_t>(b.x) - a.x);
  const int64_t dy = std::abs(static_cast<int64_t>(b.y) - a.y);
  const int64_t lo = std::min(dx, dy);
  return {std::max(dx, dy) - lo, lo};
}

namespace search_detail {

void checkVertexLimit(const Grid& grid, const char* searchName, int log2Vertices) {
  const uint64_t vertices =
      static_cast<uint64_t>(grid.width() + 1) * static_cast<uint64_t>(grid.height() + 1);
  const uint64_t limit = uint64_t{1} << log2Vertices;
  if (vertices > limit)
    throw Error(std::string(searchName) + ": the " + std::to_string(grid.width()) + " x " +
                std::to_string(grid.height()) + " grid has " + std::to_string(vertices) +
                " lattice vertices, more than the 2^" + std::to_string(log2Vertices) + " (" +
                std::to_string(limit) + ") this search supports");
}

LatticeTables::LatticeTables(const Grid& grid) { build(grid); }

bool LatticeTables::refresh(const Grid& grid) {
  if (!stale(grid)) return false;
  build(grid);
  return true;
}

namespace {

// kSpread[b]: byte i is bit i of b (eight vertices' bits of one cell spread to their bytes).
struct SpreadTable {
  uint64_t bytes[256];
  constexpr SpreadTable() : bytes() {
    for (int b = 0; b < 256; ++b)
      for (int i = 0; i < 8; ++i)
        if ((b >> i) & 1) bytes[b] |= uint64_t{1} << (8 * i);
  }
};
constexpr SpreadTable kSpread{};
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "masks are stored eight at a time");

// The masks of n <= 63 vertices from the words below and above them (see build).
void writeMasks(uint64_t below, uint64_t above, int n, uint8_t* out) {
  int k = 0;
  for (; k + 8 <= n; k += 8) {
    const uint64_t m =
        kSpread.bytes[(below >> k) & 0xFF] | kSpread.bytes[(below >> (k + 1)) & 0xFF] << 1 |
        kSpread.bytes[(above >> k) & 0xFF] << 2 | kSpread.bytes[(above >> (k + 1)) & 0xFF] << 3;
    std::memcpy(out + k, &m, sizeof m);
  }
  for (; k < n; ++k) out[k] = static_cast<uint8_t>(((below >> k) & 3U) | ((above >> k) & 3U) << 2);
}

}  // namespace

void LatticeTables::build(const Grid& grid) {
  // Node ids (at most two per vertex) are 32 bits; the searches check their own, smaller limits
  // (checkVertexLimit) when they are made.
  checkVertexLimit(grid, "grid search", 31);
  width = grid.width();
  height = grid.height();
  revision = grid.revision();
  const uint64_t vertices = vertexCount();
  mask.assign(vertices, 0);
  pinchBits_.assign((vertices + 63) / 64, 0);
  pinchRank_.assign(pinchBits_.size(), 0);
  pinchVertex_.clear();
  // Vertex row y, 63 vertices x0 .. x0 + 62 at a time: bit k of `below` / `above` is cell
  // x0 - 1 + k of cell row y - 1 / y, so vertex x0 + k has SW, SE = bits k, k + 1 of below and
  // NW, NE = bits k, k + 1 of above.
  for (int y = 0; y <= height; ++y) {
    const Grid::LineView rowBelow = grid.row(y - 1);
    const Grid::LineView rowAbove = grid.row(y);
    for (int x0 = 0; x0 <= width; x0 += 63) {
      const uint64_t below = rowBelow.word(x0 - 1);
      const uint64_t above = rowAbove.word(x0 - 1);
      const int n = std::min(63, width + 1 - x0);
      writeMasks(below, above, n, &mask[index(x0, y)]);
      const uint64_t sw = below, se = below >> 1, nw = above, ne = above >> 1;
      uint64_t pinches = ((sw & ne & ~se & ~nw) | (se & nw & ~sw & ~ne)) &
                         (n == 63 ? ~uint64_t{0} >> 1 : (uint64_t{1} << n) - 1);
      for (; pinches; pinches &= pinches - 1) {
        const uint32_t i = index(x0 + __builtin_ctzll(pinches), y);
        pinchBits_[i >> 6] |= uint64_t{1} << (i & 63);
        pinchVertex_.push_back(i);
      }
    }
  }
  uint32_t rank = 0;
  for (size_t b = 0; b < pinchBits_.size(); ++b) {
    pinchRank_[b] = rank;
    rank += static_cast<uint32_t>(__builtin_popcountll(pinchBits_[b]));
  }
}

bool turnAllowed(uint8_t mask, int arrived, int leave) {
  if (!isPinchMask(mask)) return true;
  const int back = opposite(arrived);
  return pinchWedge(mask, kDirX[back], kDirY[back]) == pinchWedge(mask, kDirX[leave], kDirY[leave]);
}

int arrivalWedge(uint8_t mask, int arrived) {
  const int back = opposite(arrived);
  return pinchWedge(mask, kDirX[back], kDirY[back]);
}

bool latticeLineOfSight(const Grid& grid, const Vertex& a, const Vertex& b) {
  return lineOfSight(grid, a, b);
}

void checkEndpoint(const Grid& grid, const Vertex& v, const char* which, const char* searchName) {
  const std::string where = "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ")";
  if (!grid.contains(v))
    throw Error(std::string(searchName) + ": " + which + " " + where + " is outside the map's " +
                "lattice [0, " + std::to_string(grid.width()) + "] x [0, " +
                std::to_string(grid.height()) + "]");
  if (grid.vertexMask(v.x, v.y) == (kCellSW | kCellSE | kCellNW | kCellNE))
    throw Error(std::string(searchName) + ": " + which + " " + where + " touches no free cell");
}

}  // namespace search_detail
}  // namespace hvg
