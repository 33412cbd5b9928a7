// The common interface of every search on the corner lattice (A*, weighted A*, JPS, Theta*,
// Lazy Theta*, ANYA). Each search object is bound to one grid and reuses its memory across queries.
#pragma once

#include <cstddef>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/util/stop.h"

namespace hvg {

/// What a search returns. A query with no path is a normal result (found == false), not an error.
struct SearchResult {
  /// Whether start and goal are connected.
  bool found = false;
  /// Start to goal. Grid searches give every lattice vertex visited; any-angle searches their
  /// turning points.
  LatticePath path;
  double length = 0.0;             ///< Euclidean length of path (octile length for a grid path)
  size_t expanded = 0;             ///< nodes expanded
  size_t generated = 0;            ///< nodes pushed on the open list
  size_t lineOfSightTests = 0;     ///< Theta* and Lazy Theta*: segments tested
  size_t lineOfSightFailures = 0;  ///< of which blocked
  /// The stop condition fired before the search finished: found is false and path empty.
  bool stopped = false;
  /// Microseconds this query spent building the search's per-map tables (the lattice tables,
  /// JPS's jump rays), included in its time: on the first query after construction or an edit
  /// of the grid (Grid::revision()), 0 when they were current.
  double tableMicros = 0.0;
};

/// A search between two lattice vertices of a grid (the grid must outlive it); see
/// planners.h for the searches by name. One search object serves one call at a time (it reuses
/// its memory across queries): the library's searches throw hvg::Error from a search() called
/// while another call on the same object runs (use one object per thread).
class GridSearch {
 public:
  virtual ~GridSearch() = default;
  /// Throws hvg::Error if start or goal is outside the map or touches no free cell, or if
  /// another call on this object is running.
  SearchResult search(const Vertex& start, const Vertex& goal) {
    return search(start, goal, StopCondition{});
  }
  /// As search(start, goal), giving up (SearchResult::stopped) soon after \p stop fires.
  virtual SearchResult search(const Vertex& start, const Vertex& goal,
                              const StopCondition& stop) = 0;
  /// The name used on the command line (astar, wastar, jps, theta, lazytheta, anya).
  virtual const char* name() const = 0;
};

}  // namespace hvg
