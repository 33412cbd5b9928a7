// Many queries on one map, on every core: a search and a post-processor per worker, one shared
// const Grid, results in query order and identical whatever the number of workers.
// See docs/concurrency.md ("Batches").
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/geometry/point.h"
#include "hvg/post/post_processor.h"
#include "hvg/search/grid_search.h"
#include "hvg/util/stop.h"

namespace hvg {

/// One query of a batch: two lattice vertices.
struct PlanQuery {
  Vertex start;  ///< where the path starts
  Vertex goal;   ///< where it ends
};

/// How planMany plans.
struct PlanManyOptions {
  std::string search = "jps";  ///< a name of searchNames()
  double weight = 3.0;         ///< the weight of "wastar"
  std::string post = "hvg";    ///< a name of postProcessorNames()
  /// The post-processors' options. Their HVG engines run on one thread each by default: the
  /// workers already use the cores (results do not depend on it).
  PostOptions postOptions = [] {
    PostOptions o;
    o.hvg.threads = 1;
    return o;
  }();
  /// Workers, the calling thread included; 0 = std::thread::hardware_concurrency(). Never more
  /// than there are queries.
  unsigned jobs = 0;
  /// Keep the search's path in PlanResult::search (else only its length and counts).
  bool keepSearchPath = true;
  /// Check every final path with validatePath (PlanResult::check).
  bool checkPaths = false;
  /// Called after each finished query with the number finished so far, by the worker that
  /// finished it; the calls are serialised and their counts increase.
  std::function<void(size_t finished)> progress;
  /// Checked by each worker (on its own copy) before each query, and by its search and
  /// post-processor while they run: once it fires, the query being planned gives up (its
  /// result keeps what was found, with ok false) and the queries not yet started are reported
  /// as stopped. A callback in it is called from every worker, so it must be thread-safe.
  StopCondition stop;
};

/// The outcome of one query of a batch.
struct PlanResult {
  /// The query ran to its end: false if it threw (a start or goal outside the map or touching
  /// no free cell, an input the post-processor refused) or was stopped; error then says why.
  bool ok = false;
  std::string error;          ///< the exception's message when !ok
  SearchResult search;        ///< the search's result (search.found: a path exists)
  double searchMicros = 0.0;  ///< the search's wall time
  PostResult post;            ///< the post-processor's result, when search.found
  PathCheck check;            ///< validatePath on post.path, with checkPaths and search.found
};

/// Plans every query on grid with options.jobs workers, each with its own search
/// (makeSearch(options.search, grid, options.weight)) and post-processor
/// (makePostProcessor(options.post, options.postOptions)); grid is only read. Returns one result
/// per query, in query order, equal to a one-worker run's path for path. A query that fails is
/// reported in its result and does not stop the others. Throws hvg::Error before planning for an
/// unknown search or post-processor name, a bad weight, refused post options, or a
/// post-processor of grid paths after an any-angle search.
std::vector<PlanResult> planMany(const Grid& grid, const std::vector<PlanQuery>& queries,
                                 const PlanManyOptions& options = {});

}  // namespace hvg
