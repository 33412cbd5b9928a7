#include "hvg/search/lattice.h"

#include <algorithm>
#include <cmath>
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

namespace {

// canMove from the four cells around a vertex: a diagonal needs the cell it crosses free, a
// straight move one of the two cells beside its edge.
uint8_t movesOf(uint8_t mask) {
  const bool sw = !(mask & kCellSW), se = !(mask & kCellSE), nw = !(mask & kCellNW),
             ne = !(mask & kCellNE);
  const bool allowed[8] = {ne || se, ne, nw || ne, nw, nw || sw, sw, sw || se, se};
  uint8_t m = 0;
  for (int d = 0; d < 8; ++d)
    if (allowed[d]) m = static_cast<uint8_t>(m | (1U << d));
  return m;
}

}  // namespace

LatticeTables::LatticeTables(const Grid& grid) { build(grid); }

bool LatticeTables::refresh(const Grid& grid) {
  if (grid.revision() == revision && grid.width() == width && grid.height() == height) return false;
  build(grid);
  return true;
}

void LatticeTables::build(const Grid& grid) {
  width = grid.width();
  height = grid.height();
  revision = grid.revision();
  // Nodes (at most two per vertex) and move counts below 2^31 keep every index and exact
  // comparison safe.
  const uint64_t vertices = static_cast<uint64_t>(width + 1) * static_cast<uint64_t>(height + 1);
  if (vertices > (uint64_t{1} << 29))
    throw Error("grid search: the " + std::to_string(width) + " x " + std::to_string(height) +
                " grid has more than 2^29 lattice vertices");
  mask.assign(vertices, 0);
  moves.assign(vertices, 0);
  pinchBits_.assign((vertices + 63) / 64, 0);
  pinchRank_.assign(pinchBits_.size(), 0);
  pinchVertex_.clear();
  for (int y = 0; y <= height; ++y)
    for (int x = 0; x <= width; ++x) {
      const uint32_t i = index(x, y);
      const uint8_t m = grid.vertexMask(x, y);
      mask[i] = m;
      moves[i] = movesOf(m);
      if (isPinchMask(m)) {
        pinchBits_[i >> 6] |= uint64_t{1} << (i & 63);
        pinchVertex_.push_back(i);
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
