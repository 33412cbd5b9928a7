// One property-suite instance: checks every inequality of docs/testing.md for one path and
// returns the whole instance as text when one fails.
#pragma once

#include <cstddef>
#include <string>

#include "exact.h"
#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/post/hvg_plus.h"
#include "watchdog.h"

namespace hvg::test {

/// Counts over a run.
struct PropertyStats {
  size_t instances = 0;      ///< (map, s, g) triples with g reachable
  size_t unreachable = 0;    ///< triples skipped because g cannot be reached
  size_t paths = 0;          ///< paths checked (several per instance)
  size_t hvgShorter = 0;     ///< HVG strictly shorter than the homotopic optimum
  size_t hvgOptimal = 0;     ///< HVG equal to the global optimum
  size_t hvgOtherClass = 0;  ///< HVG path in another homotopy class than the input
  size_t wordUndecided = 0;  ///< a path point on an obstacle ray: classes not compared
  size_t plusShorter = 0;    ///< hvgplus strictly shorter than HVG
  size_t plusOptimal = 0;    ///< hvgplus equal to the global optimum
  size_t failures = 0;
  double sumHvgOverGlobal = 0;  ///< over paths with a positive global length
  double sumHomOverGlobal = 0;
  double sumInputOverGlobal = 0;
  size_t ratioCount = 0;
  std::string summary() const;
};

/// The three engines (1, 2 and 8 threads; the parallel ones with no serial threshold), hvgplus
/// with its default (automatic) corridor on 1 and 8 threads and with the narrowest corridor
/// (radius 1, no tiles), and a watchdog that prints the instance and aborts if a check hangs
/// (limit 60 s).
struct Engines {
  Engines();
  HvgEngine one;
  HvgEngine two;
  HvgEngine eight;
  HvgPlus plusOne;
  HvgPlus plusEight;
  HvgPlus plusNarrow;
  Watchdog watchdog;
};

/// Checks path on grid against global (the global optimum from its start to its goal) and the
/// homotopic oracle. Returns "" or a full report of the failing instance (map, s, g, P, paths).
std::string checkPath(const Grid& grid, const Path& path, const exact::ExactPath& global,
                      exact::HomotopicOracle& homotopic, const exact::HomotopyWord& words,
                      Engines& engines, PropertyStats& stats, const std::string& label);

}  // namespace hvg::test
