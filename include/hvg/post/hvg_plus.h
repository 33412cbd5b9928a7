// hvgplus: HVG, then an exact any-angle search (ANYA) between the ends of HVG's path, keeping
// the shorter. Never longer than HVG, never shorter than the optimum, and free to leave HVG's
// homotopy class (for any class, or any class inside a corridor around HVG's path when
// HvgPlusOptions::corridor is set). See docs/algorithm.md ("hvgplus").
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"

namespace hvg {

class Anya;

/// How hvgplus widens its search beyond HVG's homotopy class. HvgPlus's constructor throws
/// hvg::Error naming an option outside its range.
struct HvgPlusOptions {
  /// The largest corridor, tile and autoRadius in cells: a map's side (2^20) at most.
  static constexpr int kMaxCells = 1 << 20;
  /// Where ANYA searches. kAutoCorridor (default): a corridor of radius autoRadius when HVG's
  /// graph is dense (|V_HVG| >= denseGraph * HVG's length: clutter, where neighbouring classes
  /// hold the gains and the whole map is costly), else the whole map. 0: always the whole map.
  /// > 0: always a corridor of this radius in cells: the cells within this Chebyshev distance of
  /// HVG's path keep their value, every other cell is blocked for the search. -1..kMaxCells.
  int corridor = kAutoCorridor;
  /// The corridor is widened to whole tiles of tile x tile cells (aligned on multiples of tile):
  /// straight walls give the search fewer corners than a ragged band. 1..kMaxCells.
  int tile = 16;
  /// The corridor radius kAutoCorridor uses on dense graphs. 1..kMaxCells.
  int autoRadius = 8;
  /// kAutoCorridor's threshold on |V_HVG| per unit of HVG's length (measured: about 0.1-0.5 on
  /// the street, game, room and maze maps, 0.66 on random512-10, 1.0 on random512-40). >= 0
  /// (0: always dense; infinity: never).
  double denseGraph = 0.8;
  /// The value of corridor that lets hvgplus choose.
  static constexpr int kAutoCorridor = -1;
};

/// What one hvgplus run did beyond HVG.
struct HvgPlusStats {
  double hvgLength = 0.0;  ///< length of HVG's output
  /// Length of the path with the search's part (infinity if it found none or did not run).
  double corridorLength = 0.0;
  int corridor = 0;             ///< the radius used (0: the whole map; kAutoCorridor resolved)
  size_t corridorCells = 0;     ///< cells the search could use (the map's, without corridor)
  size_t corridorExpanded = 0;  ///< nodes the search expanded
  double corridorMicros = 0.0;  ///< building the corridor (if any) and searching
  bool improved = false;        ///< the search's path was kept (strictly shorter than HVG's)
};

/// The hvgplus post-processor, reusable across queries and maps: it keeps an HVG engine (and its
/// threads), the search's memory (and a scratch grid for a corridor). Results do not depend on the
/// number of threads.
class HvgPlus {
 public:
  /// A post-processor whose HVG engine has these options; throws hvg::Error for an option
  /// outside its range (HvgOptions, HvgPlusOptions).
  explicit HvgPlus(HvgOptions options = {}, HvgPlusOptions plus = {});
  ~HvgPlus();
  HvgPlus(const HvgPlus&) = delete;
  HvgPlus& operator=(const HvgPlus&) = delete;

  /// HVG on the path, then ANYA between its ends (an end that is not a lattice point is joined
  /// to the nearest corner it sees of its free cell, and that candidate is tautened by HVG);
  /// returns the shorter (HVG's on a tie). A map with 2^31 lattice vertices or more (ANYA's
  /// limit) gets HVG's result. The input rules and errors are HVG's
  /// (HvgEngine::run). The result's stats are HVG's, with totalMicros covering the whole run.
  HvgResult run(const Grid& grid, const Path& path);
  /// As run(grid, Path), for a path of lattice vertices.
  HvgResult run(const Grid& grid, const LatticePath& path);
  /// As run(grid, path), but returns soon after \p stop fires: HVG's result as
  /// HvgEngine::run(grid, path, stop) gives it, without the search if it fired before; if it
  /// fires during the search, HVG's result (HvgStats::stopped set either way).
  HvgResult run(const Grid& grid, const Path& path, const StopCondition& stop);
  /// As run(grid, Path, StopCondition), for a path of lattice vertices.
  HvgResult run(const Grid& grid, const LatticePath& path, const StopCondition& stop);

  /// What the last run did beyond HVG.
  const HvgPlusStats& lastStats() const { return stats_; }
  /// The options given to the constructor.
  const HvgPlusOptions& plusOptions() const { return plus_; }

 private:
  struct Row {
    int y, x0, x1;
  };
  void markCorridor(const Grid& grid, const Path& hvgPath, int radius);

  HvgPlusOptions plus_;
  HvgEngine engine_;
  Grid scratch_;  // the map's size; blocked except on the current corridor
  struct BoundSearch {
    std::unique_ptr<Anya> search;  // bound to *grid
    const Grid* grid = nullptr;
    int width = 0;
    int height = 0;
  };
  BoundSearch mapSearch_;       // on the map of the last run without corridor
  BoundSearch corridorSearch_;  // on scratch_
  std::vector<Row> corridor_;   // the cells of scratch_ now copied from the map
  HvgPlusStats stats_;
};

/// One call: a temporary HvgPlus (thread pool, scratch grid) for one path.
HvgResult hvgPlus(const Grid& grid, const Path& path, const HvgOptions& options = {});
/// As hvgPlus(grid, path, options) with the given HvgPlusOptions.
HvgResult hvgPlus(const Grid& grid, const Path& path, const HvgOptions& options,
                  const HvgPlusOptions& plus);

}  // namespace hvg
