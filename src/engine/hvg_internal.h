// Internal pieces of the HVG engine shared by src/engine/hvg*.cpp (not installed, not public API).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/util/stop.h"
#include "hvg/util/thread_pool.h"

namespace hvg::detail {

/// One stable counting pass: out holds `in` ordered by key(x), keys in [lo, lo + span). Returns
/// where each key's run starts in out (span + 1 offsets, the last |in|). O(|in| + span): for the
/// crossings and scan stops of a path, whose keys (lattice lines) span a few times their number.
template <class T, class Key>
std::vector<uint32_t> countingPass(const std::vector<T>& in, std::vector<T>& out, int64_t lo,
                                   size_t span, Key key) {
  std::vector<uint32_t> start(span + 1, 0);
  for (const T& a : in) ++start[static_cast<size_t>(key(a) - lo) + 1];
  for (size_t k = 0; k < span; ++k) start[k + 1] += start[k];
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  out.resize(in.size());
  for (const T& a : in) out[next[static_cast<size_t>(key(a) - lo)]++] = a;
  return start;
}

/// A point where the path meets a lattice line: the horizontal line y = line (position along it
/// = x) or the vertical line x = line (position = y). pos2 = 2 i when the position is the integer
/// i, 2 i + 1 when it lies strictly between i and i + 1 (decided exactly).
struct LineCrossing {
  int32_t line = 0;
  int64_t pos2 = 0;
  Point at;  ///< the point (rounded when not a lattice point; for pictures only)
};

inline bool operator<(const LineCrossing& a, const LineCrossing& b) {
  return a.line != b.line ? a.line < b.line : a.pos2 < b.pos2;
}
inline bool operator==(const LineCrossing& a, const LineCrossing& b) {
  return a.line == b.line && a.pos2 == b.pos2;
}

/// Where a path meets the lattice, each list sorted and without repeats.
struct PathCrossings {
  std::vector<LineCrossing> horizontal;  ///< with horizontal lines y = k
  std::vector<LineCrossing> vertical;    ///< with vertical lines x = k
  std::vector<Vertex> latticePoints;     ///< lattice points of the path, by (y, x)
};

/// The most crossings (with repeats, both families) a path may have: beyond, pathCrossings
/// throws hvg::Error (see docs/limits.md).
constexpr uint64_t kMaxRawCrossings = 1000000000;

/// The largest bitmap (one bit per lattice position of the path's box, per family) that drops
/// repeated crossings; larger boxes use a hash set (docs/limits.md, "HVG on long paths").
constexpr uint64_t kMaxSeenBits = uint64_t{1} << 26;  // 8 MiB; a 2000 x 2000 box takes 1 MiB

/// How often the path meets the lattice lines, both families, counted with repeats in O(points):
/// an upper bound of the crossings pathCrossings generates (not finite if a point is not).
double rawCrossings(const Path& path);
/// Throws hvg::Error if raw (rawCrossings of a path) is more than kMaxRawCrossings.
void checkCrossingLimit(double raw);

/// Exact crossings of a polyline (finite points inside the map's closure) with the lattice lines,
/// repeats dropped as generated (bitmap up to maxSeenBits, else a hash set: the same result).
/// Time grows with the crossings counted with repeats: callers check rawCrossings against the
/// limit first (HvgEngine::run does, before validating the path).
PathCrossings pathCrossings(const Path& path, uint64_t maxSeenBits = kMaxSeenBits);

/// Corners and pinches among the lattice points of the path, sorted by (y, x).
std::vector<Vertex> pathCorners(const Grid& grid, const PathCrossings& crossings);

/// One scan of Algorithm 1: from a lattice vertex next to a crossing, along the crossing's line.
struct ScanOrigin {
  Vertex from;  ///< the first lattice vertex the scan visits
  int dir = 0;  ///< kE, kW (horizontal line) or kN, kS (vertical line)
  bool stopAtFrom =
      false;  ///< a corner at `from` stops the scan (the crossing is not a lattice point)
  bool horizontal = false;  ///< its corner joins V_h (else V_v)
  Point crossing;           ///< where the path meets the line (for pictures)
};

/// Two scans per crossing: slot 2 k backward and 2 k + 1 forward for the k-th crossing of the
/// horizontal crossings followed by the vertical ones (the only slot <-> crossing mapping).
std::vector<ScanOrigin> scanOrigins(const PathCrossings& crossings);

/// The per-map scan tables: for every lattice line (horizontal y = 0 .. H, vertical x = 0 .. W)
/// the vertices where a forward scan stops (a convex corner, or the next unit move blocked),
/// where a backward one stops, and the convex corners, a bit per vertex (vertex i at bit i + 1, as
/// in hvg_scan.cpp), so a scan reads one word of stops per 64 vertices. Built for one content of
/// one grid (Grid::id(), Grid::revision()); the engine keeps the last one and builds anew on a
/// mismatch.
struct ScanTables {
  uint64_t gridId = 0;
  uint64_t revision = 0;
  size_t rowWords = 0;                                       ///< words per horizontal line
  size_t colWords = 0;                                       ///< words per vertical line
  std::vector<uint64_t> rowForward, rowBackward, rowCorner;  ///< line y at y * rowWords
  std::vector<uint64_t> colForward, colBackward, colCorner;  ///< line x at x * colWords
  double buildMicros = 0.0;
  /// Made from this content of grid.
  bool matches(const Grid& grid) const {
    return gridId == grid.id() && revision == grid.revision();
  }
};

/// The scan tables of the grid as it is now. Not interruptible (no stop condition: the number of
/// stop checks of a run must not depend on whether it builds them); at most once per content.
ScanTables buildScanTables(const Grid& grid);

/// Every scan, each into its own slot, spread over the pool when there are many. Checks stop
/// between batches of scans: once it fired, the stops are incomplete (the caller checks
/// stop.stopped()).
std::vector<ScanStop> runScans(const Grid& grid, const std::vector<ScanOrigin>& origins,
                               ThreadPool* pool, size_t parallelThreshold,
                               const StopCondition& stop = {});
/// As runScans, reading the stops from tables (made from this grid's current content: the
/// caller checks tables.matches(grid)). The same stops.
std::vector<ScanStop> runScans(const Grid& grid, const ScanTables& tables,
                               const std::vector<ScanOrigin>& origins, ThreadPool* pool,
                               size_t parallelThreshold, const StopCondition& stop = {});

/// V_h and V_v: the corners where the horizontal (vertical) scans stopped, plus the convex
/// corners of the path itself (a scan walks past a corner at its origin), sorted, no repeats.
struct CornerFamilies {
  std::vector<Vertex> horizontal;
  std::vector<Vertex> vertical;
};
CornerFamilies cornerFamilies(const Grid& grid, const std::vector<ScanOrigin>& origins,
                              const std::vector<ScanStop>& stops,
                              const std::vector<Vertex>& pathCorners);

/// One vertex of the graph: s (index 0), g (index 1), then lattice vertices.
struct GraphVertex {
  Point pos;
  Vertex lattice;
  bool isLattice = false;
  /// Edge directions (dx, dy) allowed at this vertex: 0 any; -1 only dx * dy <= 0; +1 only >= 0.
  int8_t tangent = 0;
  /// Vertex mask when the vertex is an intermediate pinch (two search states, one per wedge).
  uint8_t pinchMask = 0;
};

/// V_HVG = {s, g} + the path's corners + (V_h n V_v): s and g first, then lattice vertices by
/// (y, x) without repeats (a lattice s or g is not repeated).
std::vector<GraphVertex> graphVertices(const Grid& grid, const Point& s, const Point& g,
                                       const std::vector<Vertex>& pathCorners,
                                       const CornerFamilies& families);

/// The shadows of the blocked cells within Chebyshev distance kRadius of a lattice vertex u, as
/// a set of exact directions from u (the primitive directions with coordinates in
/// [-kRadius, kRadius], sorted by angle, and the open arcs between them). A direction is covered
/// when every segment from u in that direction to a lattice vertex at Chebyshev distance >=
/// kRadius is rejected by checkSegment.
class ShadowTable {
 public:
  static constexpr int kRadius = 8;
  ShadowTable();
  /// The shadows around u (call once per expansion).
  void compute(const Grid& grid, const Vertex& u);
  /// Direction (dx, dy) != 0 is covered.
  bool covers(int64_t dx, int64_t dy) const;
  /// Every direction towards the box [x0, x1] x [y0, y1] (relative to u, u outside it) is covered.
  bool coversBox(int64_t x0, int64_t y0, int64_t x1, int64_t y1) const;

  /// The directions and the extent of each cell, pair of cells and pinch of the block: the same
  /// for every search, built once (immutable).
  struct Directions;

 private:
  const Directions& dirs_;
  std::vector<uint64_t> covered_;
};

/// A box of blocked map cells: the closed square [x0, x1] x [y0, y1] of the plane (lattice
/// coordinates of its corners, x0 < x1, y0 < y1), every cell in it blocked.
struct BlockedBox {
  int32_t x0 = 0;
  int32_t y0 = 0;
  int32_t x1 = 0;
  int32_t y1 = 0;
};

/// A blocked map cell grown into a box of blocked map cells: the run of blocked cells through it
/// along its row (its column when !alongRows), then the rows (columns) beside it for as long as
/// that run stays blocked; at most kMaxGrow cells each way.
BlockedBox growBlockedBox(const Grid& grid, const Vertex& cell, bool alongRows);

/// What a blocked box hides from a lattice vertex u outside it: the points v such that the
/// direction from u to v lies strictly inside the box's angular extent (between its two extreme
/// corners) and v lies strictly beyond the chord joining those corners. The open segment uv then
/// meets the open box, so checkSegment rejects it (docs/algorithm.md, "Blocked boxes").
class BoxShadow {
 public:
  /// The shadow of box b seen from u; false (and no shadow) if u lies in the closed box.
  bool make(const BlockedBox& b, const Vertex& u);
  /// The point u + (dx, dy) is hidden.
  bool hides(int64_t dx, int64_t dy) const {
    return cross(e1x_, e1y_, dx, dy) > 0 && cross(dx, dy, e2x_, e2y_) > 0 &&
           a_ * dx + b_ * dy + c_ < 0;
  }
  /// Every point of the box [x0, x1] x [y0, y1] (relative to u) is hidden.
  bool hidesBox(int64_t x0, int64_t y0, int64_t x1, int64_t y1) const {
    return hides(x0, y0) && hides(x1, y0) && hides(x0, y1) && hides(x1, y1);
  }

 private:
  static int64_t cross(int64_t ax, int64_t ay, int64_t bx, int64_t by) { return ax * by - ay * bx; }
  int64_t e1x_ = 0, e1y_ = 0, e2x_ = 0, e2y_ = 0;  // extreme corners, counterclockwise, from u
  int64_t a_ = 0, b_ = 0, c_ = 0;                  // beyond the chord: a x + b y + c < 0
};

/// The lattice vertices of a graph (all but s and g) in square buckets, the buckets in square
/// regions, each with the box of its members and a lower bound of their distance to g: the
/// structure an expansion walks instead of the open set. Vertices of the three tangent rules
/// (GraphVertex::tangent) are kept in separate regions, so that a box the rule forbids from u is
/// skipped whole. A vertex leaves its bucket once every state of it is closed.
class CandidateBuckets {
 public:
  static constexpr int32_t kBucketSide = 16;  ///< lattice units
  static constexpr int32_t kRegionSide = 128;
  /// The box of some vertices and its distance to g (at most any member's).
  struct Box {
    Vertex lo;
    Vertex hi;
    double toGoal = 0.0;
  };
  struct Bucket {
    Box box;
    /// At least the g value of every open state of a member (infinity until first visited).
    double maxG = 0.0;
    uint32_t begin = 0;  ///< members[begin, begin + live) are the open members
    uint32_t live = 0;
    uint32_t region = 0;
  };
  struct Region {
    Box box;
    uint32_t begin = 0;  ///< buckets[begin, end)
    uint32_t end = 0;
    uint32_t live = 0;   ///< open members of its buckets
    int8_t tangent = 0;  ///< the tangent rule of every member
  };
  explicit CandidateBuckets(const std::vector<GraphVertex>& vertices);
  /// Vertex vi (a lattice vertex other than s and g) has no open state left.
  void remove(uint32_t vi);
  const std::vector<Region>& regions() const { return regions_; }
  std::vector<Bucket>& buckets() { return buckets_; }
  const std::vector<uint32_t>& members() const { return members_; }

 private:
  std::vector<Region> regions_;
  std::vector<Bucket> buckets_;
  std::vector<uint32_t> members_;
  std::vector<uint32_t> bucketOf_;  // per vertex
  std::vector<uint32_t> slotOf_;    // per vertex: its place in members_
};

struct GraphSearch {
  bool found = false;
  std::vector<size_t> vertexPath;  ///< indices into the vertices, s to g
  size_t edgesTested = 0;
  size_t edgesKept = 0;
  size_t shadowed = 0;    ///< candidates rejected by the shadows, without a line-of-sight test
  size_t hidden = 0;      ///< candidates hidden by a blocked box an earlier test found
  size_t candidates = 0;  ///< candidate vertices the expansions looked at
  size_t expanded = 0;
  bool stopped = false;       ///< the stop condition fired (found: a path to g, not the best)
  double graphMicros = 0.0;   ///< candidate filtering and line-of-sight tests
  double searchMicros = 0.0;  ///< the rest of A*
};

/// A* from vertex 0 to vertex 1 over the visibility graph of `vertices`, whose edges are found
/// when a state is expanded; only paths no longer than `bound` are searched for. When stop fires
/// between two expansions, the path to g found so far (if any) is returned, with stopped set.
GraphSearch searchGraph(const Grid& grid, const std::vector<GraphVertex>& vertices, double bound,
                        ThreadPool* pool, size_t parallelThreshold, size_t shadowThreshold,
                        const StopCondition& stop = {});

/// Every visibility edge (i < j) allowed by the tangent and pinch rules, in (i, j) order.
std::vector<std::pair<size_t, size_t>> allEdges(const Grid& grid,
                                                const std::vector<GraphVertex>& vertices,
                                                ThreadPool* pool, size_t parallelThreshold);

}  // namespace hvg::detail
