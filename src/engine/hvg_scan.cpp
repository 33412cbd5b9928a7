// HVG scans along lattice lines, a 64-vertex word at a time. For a line, P and Q are the bit strips
// of the cells on its two sides (rows y - 1 and y for the horizontal line y, columns x - 1 and x
// for the vertical line x); vertex i of the line is bit j = i + 1, so bit j of a strip is the cell
// just after the vertex and bit j - 1 the cell just before it.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/engine/hvg.h"
#include "hvg/util/error.h"
#include "hvg/util/thread_pool.h"
#include "hvg_internal.h"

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

namespace {

// scanLine's work, written straight into `out` (returning the 12-byte stop made the compiler
// store its fields apart and reload them as one word: a store-forwarding stall per scan).
void scanInto(const Grid& grid, const Vertex& from, int dir, bool stopAtFrom, ScanStop& out) {
  if (!grid.contains(from) || grid.empty())
    throw Error("HVG scan from (" + std::to_string(from.x) + ", " + std::to_string(from.y) +
                ") outside the " + std::to_string(grid.width()) + " x " +
                std::to_string(grid.height()) + " map");
  if (dir == kE || dir == kW) {
    const auto [j, corner] =
        scanBits(grid.rowBits(from.y - 1), grid.rowBits(from.y), grid.rowWords(),
                 static_cast<size_t>(from.x) + 1, dir == kE, stopAtFrom);
    out.at.x = static_cast<int32_t>(j) - 1;
    out.at.y = from.y;
    out.corner = corner;
  } else if (dir == kN || dir == kS) {
    const auto [j, corner] =
        scanBits(grid.columnBits(from.x - 1), grid.columnBits(from.x), grid.columnWords(),
                 static_cast<size_t>(from.y) + 1, dir == kN, stopAtFrom);
    out.at.x = from.x;
    out.at.y = static_cast<int32_t>(j) - 1;
    out.corner = corner;
  } else {
    throw Error("HVG scan direction " + std::to_string(dir) + " is not an axis direction");
  }
}

}  // namespace

ScanStop scanLine(const Grid& grid, const Vertex& from, int dir, bool stopAtFrom) {
  ScanStop stop;
  scanInto(grid, from, dir, stopAtFrom, stop);
  return stop;
}

namespace detail {

namespace {

// The first lattice vertex reached going backward (left, down) and forward from a crossing.
int32_t backwardStart(int64_t pos2) { return static_cast<int32_t>((pos2 - (pos2 & 1)) / 2); }
int32_t forwardStart(int64_t pos2) { return static_cast<int32_t>((pos2 + (pos2 & 1)) / 2); }

void addOrigins(const std::vector<LineCrossing>& crossings, bool horizontal,
                std::vector<ScanOrigin>& out) {
  for (const LineCrossing& c : crossings) {
    ScanOrigin o;
    o.stopAtFrom = (c.pos2 & 1) != 0;  // from a lattice point of the path: walk past its corner
    o.horizontal = horizontal;
    o.crossing = c.at;
    o.from =
        horizontal ? Vertex{backwardStart(c.pos2), c.line} : Vertex{c.line, backwardStart(c.pos2)};
    o.dir = horizontal ? kW : kS;
    out.push_back(o);
    o.from =
        horizontal ? Vertex{forwardStart(c.pos2), c.line} : Vertex{c.line, forwardStart(c.pos2)};
    o.dir = horizontal ? kE : kN;
    out.push_back(o);
  }
}

// Sorted by (y, x) without repeats: two counting passes (x, then y) when the box of the
// vertices is small next to their number, as for scan stops along a path; std::sort otherwise.
void sortUnique(std::vector<Vertex>& v) {
  if (v.size() > 32) {
    Vertex lo = v.front(), hi = v.front();
    for (const Vertex& a : v) {
      lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
      hi = {std::max(hi.x, a.x), std::max(hi.y, a.y)};
    }
    const auto w = static_cast<size_t>(int64_t{hi.x} - lo.x + 1);
    const auto h = static_cast<size_t>(int64_t{hi.y} - lo.y + 1);
    if (w <= 4 * v.size() && h <= 4 * v.size()) {
      std::vector<Vertex> byX;
      countingPass(v, byX, lo.x, w, [](const Vertex& a) { return a.x; });
      countingPass(byX, v, lo.y, h, [](const Vertex& a) { return a.y; });
      v.erase(std::unique(v.begin(), v.end()), v.end());
      return;
    }
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::vector<ScanOrigin> scanOrigins(const PathCrossings& crossings) {
  std::vector<ScanOrigin> out;
  out.reserve(2 * (crossings.horizontal.size() + crossings.vertical.size()));
  addOrigins(crossings.horizontal, true, out);
  addOrigins(crossings.vertical, false, out);
  return out;
}

namespace {

// The stop words of lines 0 .. lines - 1 of one family (line k between the strips bits(k - 1) and
// bits(k)).
template <class Bits>
void fillLines(size_t lines, size_t words, Bits bits, std::vector<uint64_t>& forward,
               std::vector<uint64_t>& backward, std::vector<uint64_t>& corner) {
  forward.resize(lines * words);
  backward.resize(lines * words);
  corner.resize(lines * words);
  for (size_t k = 0; k < lines; ++k) {
    const uint64_t* p = bits(static_cast<int>(k) - 1);
    const uint64_t* q = bits(static_cast<int>(k));
    for (size_t w = 0; w < words; ++w) {
      const LineWord lw = lineWord(p, q, w);
      forward[k * words + w] = lw.convex | lw.forwardBlocked;
      backward[k * words + w] = lw.convex | lw.backwardBlocked;
      corner[k * words + w] = lw.convex;
    }
  }
}

}  // namespace

ScanTables buildScanTables(const Grid& grid) {
  const auto start = std::chrono::steady_clock::now();
  ScanTables t;
  t.gridId = grid.id();
  t.revision = grid.revision();
  t.rowWords = grid.rowWords();
  t.colWords = grid.columnWords();
  if (!grid.empty()) {
    fillLines(
        static_cast<size_t>(grid.height()) + 1, t.rowWords, [&](int y) { return grid.rowBits(y); },
        t.rowForward, t.rowBackward, t.rowCorner);
    fillLines(
        static_cast<size_t>(grid.width()) + 1, t.colWords,
        [&](int x) { return grid.columnBits(x); }, t.colForward, t.colBackward, t.colCorner);
  }
  t.buildMicros =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return t;
}

namespace {

// The first set bit at or after bit j (forward) or at or before it (backward) of a line's stop
// bits; skipping bit j itself when `skip`. The map's blocked border stops every scan.
size_t nextStop(const uint64_t* bits, size_t words, size_t j, bool skip, bool forward) {
  size_t w = j >> 6;
  const unsigned b = static_cast<unsigned>(j & 63);
  const uint64_t self = skip ? ~(uint64_t{1} << b) : ~uint64_t{0};
  if (forward) {
    uint64_t m = bits[w] & self & (~uint64_t{0} << b);
    while (m == 0) {
      if (++w >= words) throw Error("HVG scan ran off the grid (internal error)");
      m = bits[w];
    }
    return (w << 6) + static_cast<size_t>(__builtin_ctzll(m));
  }
  uint64_t m = bits[w] & self & (b == 63 ? ~uint64_t{0} : (uint64_t{2} << b) - 1);
  while (m == 0) {
    if (w == 0) throw Error("HVG scan ran off the grid (internal error)");
    m = bits[--w];
  }
  return (w << 6) + 63 - static_cast<size_t>(__builtin_clzll(m));
}

// One scan read from the tables; the same stop as scanInto.
void tableScan(const ScanTables& t, const ScanOrigin& o, ScanStop& out) {
  const bool forward = o.dir == kE || o.dir == kN;
  const bool horizontal = o.dir == kE || o.dir == kW;
  const auto line = static_cast<size_t>(horizontal ? o.from.y : o.from.x);
  const size_t words = horizontal ? t.rowWords : t.colWords;
  const uint64_t* stops = &(horizontal ? (forward ? t.rowForward : t.rowBackward)
                                       : (forward ? t.colForward : t.colBackward))[line * words];
  const uint64_t* corners = &(horizontal ? t.rowCorner : t.colCorner)[line * words];
  auto corner = [&](size_t b) { return ((corners[b >> 6] >> (b & 63)) & 1U) != 0; };
  const auto j = static_cast<size_t>(horizontal ? o.from.x : o.from.y) + 1;
  // A corner at the origin is walked past unless stopAtFrom (never a blocked move there too).
  const size_t bit = nextStop(stops, words, j, !o.stopAtFrom && corner(j), forward);
  const auto at = static_cast<int32_t>(bit) - 1;
  out.at = horizontal ? Vertex{at, o.from.y} : Vertex{o.from.x, at};
  out.corner = corner(bit) && (bit != j || o.stopAtFrom);
}

// Every scan into its slot, in batches between checks of the stop condition, spread over the pool
// when there are many.
template <class ScanOne>
std::vector<ScanStop> scanAll(const std::vector<ScanOrigin>& origins, ThreadPool* pool,
                              size_t parallelThreshold, const StopCondition& stop,
                              ScanOne scanOne) {
  const size_t n = origins.size();
  std::vector<ScanStop> stops(n);
  auto scan = [&](size_t lo, size_t hi) {
    for (size_t t = lo; t < hi; ++t) scanOne(origins[t], stops[t]);
  };
  // Scans between two checks of the stop condition (one batch when it can never fire).
  constexpr size_t kStopBatch = 2048;
  const size_t batch = stop.never() ? std::max<size_t>(n, 1) : kStopBatch;
  for (size_t lo = 0; lo < n; lo += batch) {
    if (stop()) break;
    const size_t hi = std::min(n, lo + batch);
    const size_t m = hi - lo;
    if (pool && pool->size() > 1 && m >= 2 * parallelThreshold)
      pool->parallelFor(lo, hi, (m + size_t{4} * pool->size() - 1) / (size_t{4} * pool->size()),
                        scan);
    else
      scan(lo, hi);
  }
  return stops;
}

}  // namespace

std::vector<ScanStop> runScans(const Grid& grid, const std::vector<ScanOrigin>& origins,
                               ThreadPool* pool, size_t parallelThreshold,
                               const StopCondition& stop) {
  return scanAll(origins, pool, parallelThreshold, stop, [&](const ScanOrigin& o, ScanStop& s) {
    scanInto(grid, o.from, o.dir, o.stopAtFrom, s);
  });
}

std::vector<ScanStop> runScans(const Grid& grid, const ScanTables& tables,
                               const std::vector<ScanOrigin>& origins, ThreadPool* pool,
                               size_t parallelThreshold, const StopCondition& stop) {
  return scanAll(origins, pool, parallelThreshold, stop, [&](const ScanOrigin& o, ScanStop& s) {
    const bool axis = o.horizontal ? o.dir == kE || o.dir == kW : o.dir == kN || o.dir == kS;
    if (!axis || !grid.contains(o.from) || grid.empty())
      scanInto(grid, o.from, o.dir, o.stopAtFrom, s);  // throws, as without tables
    else
      tableScan(tables, o, s);
  });
}

CornerFamilies cornerFamilies(const Grid& grid, const std::vector<ScanOrigin>& origins,
                              const std::vector<ScanStop>& stops,
                              const std::vector<Vertex>& pathCorners) {
  CornerFamilies f;
  for (size_t t = 0; t < origins.size(); ++t)
    if (stops[t].corner) (origins[t].horizontal ? f.horizontal : f.vertical).push_back(stops[t].at);
  for (const Vertex& v : pathCorners)  // a corner at a scan's origin counts for both families
    if (grid.isConvexCorner(v.x, v.y)) {
      f.horizontal.push_back(v);
      f.vertical.push_back(v);
    }
  sortUnique(f.horizontal);
  sortUnique(f.vertical);
  return f;
}

}  // namespace detail

}  // namespace hvg
