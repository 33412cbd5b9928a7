// HVG scans along lattice lines, a 64-vertex word at a time. For a line, P and Q are the bit strips
// of the cells on its two sides (rows y - 1 and y for the horizontal line y, columns x - 1 and x
// for the vertical line x); vertex i of the line is bit j = i + 1, so bit j of a strip is the cell
// just after the vertex and bit j - 1 the cell just before it.
#include <cstdint>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/post/hvg.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

struct LineWord {
  uint64_t forwardBlocked;   // the move to the next vertex is blocked
  uint64_t backwardBlocked;  // the move to the previous vertex is blocked
  uint64_t convex;
};

LineWord lineWord(const uint64_t* p, const uint64_t* q, size_t w) {
  const uint64_t p1 = p[w];
  const uint64_t q1 = q[w];
  const uint64_t p0 = (p1 << 1) | (w > 0 ? p[w - 1] >> 63 : 1);
  const uint64_t q0 = (q1 << 1) | (w > 0 ? q[w - 1] >> 63 : 1);
  const uint64_t any = p0 | p1 | q0 | q1;
  const uint64_t two = (p0 & p1) | (p0 & q0) | (p0 & q1) | (p1 & q0) | (p1 & q1) | (q0 & q1);
  const uint64_t convex = any & ~two;
  return {p1 & q1, p0 & q0, convex};
}

// Scans from bit j0; returns the stop bit and whether it is a convex corner. A corner at j0 stops
// the scan only if stopAtStart.
std::pair<size_t, bool> scanBits(const uint64_t* p, const uint64_t* q, size_t words, size_t j0,
                                 bool forward, bool stopAtStart) {
  size_t w = j0 >> 6;
  const unsigned b = static_cast<unsigned>(j0 & 63);
  const uint64_t startBit = uint64_t{1} << b;
  LineWord lw = lineWord(p, q, w);
  uint64_t skip = stopAtStart ? 0 : lw.convex & startBit;  // the start's corner bit, if ignored
  if (forward) {
    uint64_t m = ((lw.convex & ~skip) | lw.forwardBlocked) & (~uint64_t{0} << b);
    while (m == 0) {
      if (++w >= words) throw Error("HVG scan ran off the grid (internal error)");
      lw = lineWord(p, q, w);
      m = lw.convex | lw.forwardBlocked;
    }
    const unsigned bit = static_cast<unsigned>(__builtin_ctzll(m));
    return {(w << 6) + bit,
            ((lw.convex >> bit) & 1U) != 0 && ((w << 6) + bit != j0 || stopAtStart)};
  }
  uint64_t m =
      ((lw.convex & ~skip) | lw.backwardBlocked) & (b == 63 ? ~uint64_t{0} : (startBit << 1) - 1);
  while (m == 0) {
    if (w == 0) throw Error("HVG scan ran off the grid (internal error)");
    lw = lineWord(p, q, --w);
    m = lw.convex | lw.backwardBlocked;
  }
  const unsigned bit = 63U - static_cast<unsigned>(__builtin_clzll(m));
  return {(w << 6) + bit, ((lw.convex >> bit) & 1U) != 0 && ((w << 6) + bit != j0 || stopAtStart)};
}

}  // namespace

ScanStop scanLine(const Grid& grid, const Vertex& from, int dir, bool stopAtFrom) {
  if (!grid.contains(from) || grid.empty())
    throw Error("HVG scan from (" + std::to_string(from.x) + ", " + std::to_string(from.y) +
                ") outside the " + std::to_string(grid.width()) + " x " +
                std::to_string(grid.height()) + " map");
  ScanStop stop;
  if (dir == kE || dir == kW) {
    const auto [j, corner] =
        scanBits(grid.rowBits(from.y - 1), grid.rowBits(from.y), grid.rowWords(),
                 static_cast<size_t>(from.x) + 1, dir == kE, stopAtFrom);
    stop.at = Vertex{static_cast<int32_t>(j) - 1, from.y};
    stop.corner = corner;
  } else if (dir == kN || dir == kS) {
    const auto [j, corner] =
        scanBits(grid.columnBits(from.x - 1), grid.columnBits(from.x), grid.columnWords(),
                 static_cast<size_t>(from.y) + 1, dir == kN, stopAtFrom);
    stop.at = Vertex{from.x, static_cast<int32_t>(j) - 1};
    stop.corner = corner;
  } else {
    throw Error("HVG scan direction " + std::to_string(dir) + " is not an axis direction");
  }
  return stop;
}

}  // namespace hvg
