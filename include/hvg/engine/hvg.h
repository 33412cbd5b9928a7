// The HVG engine (Senthil Kumar, Aine, Likhachev, AAAI 2021): tautens a valid path on a grid into
// a path no longer than the shortest path homotopic to it. See docs/algorithm.md.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/util/stop.h"

namespace hvg {

class ThreadPool;
namespace detail {
struct EngineCache;
}

/// How an HvgEngine runs. The engine's constructor throws hvg::Error naming an option outside its
/// range.
struct HvgOptions {
  /// The most threads an engine takes.
  static constexpr unsigned kMaxThreads = 1024;
  /// The largest parallelThreshold (any work of this size is beyond memory: 2^60 means never).
  static constexpr size_t kMaxParallelThreshold = size_t{1} << 60;
  /// Threads taking part in the parallel phases, the caller included (threads - 1 workers are
  /// created once); 0 = std::thread::hardware_concurrency(). At most kMaxThreads.
  unsigned threads = 0;
  bool validateInput = true;  ///< check the input with validatePath; throw hvg::Error if invalid
  bool recordGraph = false;   ///< fill HvgResult::graph (for drawing and debugging)
  /// Size rule for handing work to the pool (never timing or thread count, so results do not
  /// change): the scans when there are at least 2 x this many, the line-of-sight tests of one
  /// A* expansion when there are at least 4 x this many; smaller work runs on the calling thread.
  /// 0..kMaxParallelThreshold.
  size_t parallelThreshold = 1024;
  /// Graphs with at least this many vertices skip candidates hidden by nearby blocked cells
  /// (exact: the same path and edges, fewer line-of-sight tests; docs/algorithm.md). Any value.
  size_t shadowThreshold = 512;
  /// Keep per-map scan tables (a few bits per lattice vertex) and read the scans from them once
  /// the scans made on one content of a grid would have paid for building them (docs/algorithm.md,
  /// "Scan tables"). Only speed and memory change: the same stops, the same result.
  bool scanTables = true;
};

/// What one HVG run did (sizes, times, fallbacks).
struct HvgStats {
  size_t inputPoints = 0;        ///< points of the path as given
  size_t scanOrigins = 0;        ///< points of the path scanned from (lattice points, and crossings
                                 ///< of the path with lattice lines elsewhere)
  size_t pathCorners = 0;        ///< convex corners and pinches that are lattice points of the path
  size_t horizontalCorners = 0;  ///< |V_h|
  size_t verticalCorners = 0;    ///< |V_v|
  size_t graphVertices = 0;      ///< |V_HVG|
  size_t edgesTested = 0;        ///< line-of-sight tests made
  size_t edgesKept = 0;          ///< tests that found a visibility edge
  /// Candidate edges rejected without a line-of-sight test because the blocked cells near the
  /// expanded vertex hide them (large graphs only; docs/algorithm.md, "Shadows and buckets").
  size_t edgesShadowed = 0;
  /// Candidate edges rejected without a line-of-sight test because a box of blocked cells, grown
  /// from the blocked cell an earlier test of the same expansion found, hides them (alone or with
  /// their whole bucket; docs/algorithm.md, "Blocked boxes").
  size_t edgesHidden = 0;
  size_t expanded = 0;  ///< A* states expanded
  /// Candidate vertices the expansions looked at (before the cheap filters; the hot loop's
  /// length, docs/algorithm.md "Where the time goes").
  size_t candidates = 0;
  /// Building the per-map scan tables in this call (0 when the engine had them for this content
  /// of the grid: Grid::id() and Grid::revision(); docs/algorithm.md, "Scan tables").
  double tableMicros = 0.0;
  /// The scans were read from the per-map scan tables (HvgOptions::scanTables).
  bool scansFromTables = false;
  double scanMicros = 0.0;    ///< crossings, scans and V_HVG (the tables' build included)
  double graphMicros = 0.0;   ///< edge candidates and line-of-sight tests (made during A*)
  double searchMicros = 0.0;  ///< the rest of A*
  double totalMicros = 0.0;   ///< the whole run, validation and fallback included
  /// The graph's path would have been longer than the input (or no path was found): the input
  /// was returned unchanged.
  bool returnedInput = false;
  /// Length of the graph's shortest path before the fallback; infinity when the graph (searched
  /// up to the input's length) had none.
  double graphLength = 0.0;
  /// The graph's path failed validatePath (a bug, never expected): the input was returned.
  bool outputRejected = false;
  /// The stop condition fired before the graph search finished: the result is the best path
  /// to g the search had found (if valid and no longer than the input), else the input.
  bool stopped = false;
};

/// What the algorithm did, for pictures (filled when HvgOptions::recordGraph is set).
struct HvgGraph {
  std::vector<std::pair<Point, Point>> scans;  ///< every scan, from its origin to where it stopped
  std::vector<Vertex> horizontal;              ///< V_h
  std::vector<Vertex> vertical;                ///< V_v
  std::vector<Point> vertices;                 ///< V_HVG (s and g first)
  std::vector<std::pair<size_t, size_t>> edges;  ///< visibility edges, indices into vertices
};

/// The output of one HVG run.
struct HvgResult {
  Path path;                 ///< the tautened path; starts and ends exactly at the input's ends
  double length = 0.0;       ///< its Euclidean length
  double inputLength = 0.0;  ///< the input's Euclidean length
  /// The run's statistics.
  HvgStats stats;
  /// The graph, filled when HvgOptions::recordGraph.
  HvgGraph graph;
};

/// The engine owns a pool of worker threads, created once and reused by every call.
/// Results do not depend on the number of threads.
class HvgEngine {
 public:
  /// An engine with these options; creates its worker threads. Throws hvg::Error for an option
  /// outside its range (HvgOptions), or naming how many threads could start if the system
  /// refuses one.
  explicit HvgEngine(HvgOptions options = {});
  ~HvgEngine();
  HvgEngine(const HvgEngine&) = delete;
  HvgEngine& operator=(const HvgEngine&) = delete;

  /// The options given to the constructor.
  const HvgOptions& options() const { return options_; }

  /// Tautens a valid path (any polyline: lattice or not). Throws hvg::Error naming the segment
  /// and the rule if options().validateInput and the path is invalid. An empty path gives an
  /// empty result; a single point (or s = g) gives that point.
  HvgResult run(const Grid& grid, const Path& path);
  /// As run(grid, Path), for a path of lattice vertices.
  HvgResult run(const Grid& grid, const LatticePath& path);
  /// As run(grid, path), but returns soon after \p stop fires (checked between scans and
  /// between graph expansions), with HvgStats::stopped: then the result is the best valid path
  /// found so far, never longer than the input (the input itself if none).
  HvgResult run(const Grid& grid, const Path& path, const StopCondition& stop);
  /// As run(grid, Path, StopCondition), for a path of lattice vertices.
  HvgResult run(const Grid& grid, const LatticePath& path, const StopCondition& stop);

 private:
  HvgOptions options_;
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<detail::EngineCache> cache_;  // the last grid's scan tables
};

/// Where one HVG scan stops.
struct ScanStop {
  Vertex at;            ///< the last lattice vertex reached
  bool corner = false;  ///< `at` is a convex corner (else the next move is blocked)
};

/// One scan: from lattice vertex `from` (inside [0, W] x [0, H]) along the lattice line in axis
/// direction dir (kE, kN, kW or kS of lattice_moves.h), one lattice step at a time, until it
/// reaches a convex corner or the next unit move is blocked. A convex corner at `from` stops it
/// only if stopAtFrom (the engine scans from a lattice point of the path with stopAtFrom = false
/// and counts the point itself separately). Word-level bit operations on the grid's rows or
/// columns. Throws hvg::Error for a diagonal dir or a vertex outside the map.
ScanStop scanLine(const Grid& grid, const Vertex& from, int dir, bool stopAtFrom = true);

/// One call: a temporary engine (and thread pool) for one path.
HvgResult tautenPath(const Grid& grid, const Path& path, const HvgOptions& options = {});

}  // namespace hvg
