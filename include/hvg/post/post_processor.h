// The post-processors by name, behind one interface: none, hvg, hvgplus, greedy, stringpull.
// For the command line, batches (planMany), the Python module and the OMPL plugin.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/util/stop.h"

namespace hvg {

/// How makePostProcessor builds a post-processor.
struct PostOptions {
  /// The HVG engine's options (hvg and hvgplus; the others ignore them). With
  /// hvg.validateInput false, hvg and hvgplus trust the caller to pass a valid path.
  HvgOptions hvg;
  /// hvgplus's options (the others ignore them).
  HvgPlusOptions plus;
};

/// What one post-processing run did.
struct PostResult {
  Path path;                 ///< the output; starts and ends exactly at the input's ends
  double length = 0.0;       ///< its Euclidean length
  double inputLength = 0.0;  ///< the input's Euclidean length
  double micros = 0.0;       ///< wall time of the run
  /// The stop condition fired before the run finished: path is the best valid one found by
  /// then, never longer than the input.
  bool stopped = false;
  /// hvg and hvgplus: HVG's statistics are in hvg (zero for the others).
  bool hasHvgStats = false;
  HvgStats hvg;  ///< HVG's statistics (hasHvgStats); hvgplus: totalMicros covers the whole run
  /// hvgplus: what it did beyond HVG is in plus.
  bool hasPlusStats = false;
  HvgPlusStats plus;  ///< hvgplus's statistics (hasPlusStats)
  /// HVG's graph, when PostOptions::hvg.recordGraph (hvg and hvgplus).
  HvgGraph graph;
};

/// A post-processor: turns a valid path on a grid into a valid path between the same ends that
/// is never longer. One object serves one thread at a time and is reusable across queries and
/// grids (the HVG engines keep their threads and memory).
class PostProcessor {
 public:
  virtual ~PostProcessor() = default;
  /// Post-processes path on grid, giving up soon after \p stop fires (PostResult::stopped):
  /// hvg and hvgplus check it as HvgEngine::run and HvgPlus::run do, greedy before each sweep,
  /// stringpull before each re-routing round, none never. Throws hvg::Error if the path is empty
  /// or not valid (validatePath's message; hvg and hvgplus with validateInput off check only the
  /// range), or, for stringpull, not a grid path (unit and diagonal moves between lattice points).
  virtual PostResult run(const Grid& grid, const Path& path, const StopCondition& stop) = 0;
  /// As run(grid, path, stop) with a condition that never fires.
  PostResult run(const Grid& grid, const Path& path) { return run(grid, path, StopCondition{}); }
  /// As run(grid, Path, stop), for a path of lattice vertices (a search's path).
  PostResult run(const Grid& grid, const LatticePath& path, const StopCondition& stop) {
    return run(grid, toPath(path), stop);
  }
  /// As run(grid, Path), for a path of lattice vertices.
  PostResult run(const Grid& grid, const LatticePath& path) {
    return run(grid, toPath(path), StopCondition{});
  }
  /// The name makePostProcessor takes (none, hvg, hvgplus, greedy, stringpull).
  virtual const char* name() const = 0;
};

/// The post-processor named name: "none" (the input, checked and returned unchanged), "hvg"
/// (HvgEngine), "hvgplus" (HvgPlus), "greedy" (greedySmooth), "stringpull" (stringPull). Throws
/// hvg::Error listing the valid names for an unknown name, or for options HvgPlus refuses.
std::unique_ptr<PostProcessor> makePostProcessor(const std::string& name,
                                                 const PostOptions& options = {});

/// The names makePostProcessor accepts, in a fixed order.
std::vector<std::string> postProcessorNames();

/// Whether the post-processor named name takes grid paths only (stringpull), so not the paths of
/// the any-angle searches (isAnyAngleSearch). Throws hvg::Error for an unknown name.
bool postProcessorNeedsGridPath(const std::string& name);

}  // namespace hvg
