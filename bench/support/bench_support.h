// What every bench executable shares: timers, query drawers and a CSV writer whose header names
// the machine, so a figure can always be traced to where and how it was measured.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::bench {

/// CPU time of the calling thread in ms: on a shared machine it does not count time preempted.
double threadCpuMs();
/// Monotonic wall-clock time in ms (arbitrary origin).
double wallMs();

/// Measures one call: thread CPU time and wall time, both in ms.
struct Timing {
  double cpuMs = 0.0;
  double wallMs = 0.0;
};
template <class F>
Timing timed(F&& f) {
  const double c0 = threadCpuMs();
  const double w0 = wallMs();
  f();
  return {threadCpuMs() - c0, wallMs() - w0};
}

struct Query {
  Vertex s;
  Vertex g;
};

/// Far-apart endpoints on a map, as in the paper's runs on generated maps: a start in the
/// leftmost eighth and a goal in the rightmost eighth, both lattice points touching a free cell,
/// from a fixed seed. Whether a path joins them is for the caller's search to find out.
class EdgePairs {
 public:
  explicit EdgePairs(const Grid& grid, uint64_t seed = 20211);
  /// Draws until both ends touch a free cell, at most `tries` times; false if they never did.
  bool next(Query* q, int tries = 1 << 16);
  bool next(Vertex* s, Vertex* g, int tries = 1 << 16) {
    Query q;
    const bool ok = next(&q, tries);
    *s = q.s;
    *g = q.g;
    return ok;
  }

 private:
  const Grid& grid_;
  std::mt19937_64 rng_;
  int strip_;
};

/// `count` pairs of random free lattice points in one component: the first of 20 sampled that
/// holds a third of the lattice, else the largest of them. The pairs are at least minDistance
/// (default: half the map's diagonal) apart, or nearer (halving the distance after every 10000
/// misses) in a small component, and at most maxDistance apart. Fixed seed; empty if the
/// component is a single vertex. The
/// components ignore the pinch rule: callers skip pairs their search finds unconnected.
std::vector<Query> farQueriesInBigComponent(const Grid& grid, size_t count, uint64_t seed,
                                            double minDistance = -1.0,
                                            double maxDistance = HUGE_VAL);

/// `count` queries of a MovingAI scenario spread evenly over it (index (n - 1) k / (count - 1),
/// so the longest, last one is included); lattice vertex = the cell's top-left corner. The
/// scenario is checked against the grid (hvg::Error naming the file otherwise).
std::vector<Query> spreadScenario(const std::string& scenFile, const Grid& grid, size_t count);
/// Every `stride`-th query of a scenario, from the first.
std::vector<Query> strideScenario(const std::string& scenFile, const Grid& grid, size_t stride);
/// The `count` longest queries of a scenario: every k-th of its last quarter (or 5 count).
std::vector<Query> longestScenario(const std::string& scenFile, const Grid& grid, size_t count);

/// The .map files of a folder whose name starts with prefix, sorted (empty if no folder).
std::vector<std::string> listMaps(const std::string& dir, const std::string& prefix = "");

/// One point inside each 8-connected component of blocked cells (the centre of its first cell in
/// row order): the holes of the free space, since no path passes between two blocked cells that
/// touch at a corner (docs/geometry.md).
std::vector<Point> holeMarkers(const Grid& grid);

/// Whether `after` is in another homology class than `before` (two valid paths with the same
/// ends): the loop `before`, then `after` reversed, winds a non-zero number of times around some
/// marker of holeMarkers. Sufficient for a change of homotopy class, not necessary (a loop can
/// wind zero times around every hole and still not be contractible): a lower bound on changes.
/// The winding numbers are computed in doubles (a reporting measure, not a geometric decision).
bool homologyChanged(const Path& before, const Path& after, const std::vector<Point>& holes);

/// The machine and build, as "key: value" lines: cores, CPU model, compiler, build type, UTC
/// date, load average, git commit (HVG_GIT_COMMIT, else `git rev-parse` in the source tree).
std::vector<std::pair<std::string, std::string>> machineDescription();

/// The median of v (0 when empty).
double median(std::vector<double> v);

/// A CSV file that starts with the machine's description as '#' comment lines, then a header.
/// Fields are written as given (no quoting: callers keep commas out of them).
class CsvWriter {
 public:
  /// Throws hvg::Error if the file cannot be opened.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns,
            const std::string& comment = "");
  /// One row; its size must equal the header's (hvg::Error otherwise).
  void row(const std::vector<std::string>& fields);
  static std::string num(double v);

 private:
  std::ofstream out_;
  std::string path_;
  size_t columns_;
};

}  // namespace hvg::bench
