// One query: search, post-process, check; and its report (text, JSON, pictures). Shared by the
// plan and demo commands (scen uses runQuery only).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "hvg/domain/path_validator.h"

namespace hvg::cli {

struct QueryRun {
  Vertex start;
  Vertex goal;
  SearchResult search;
  double searchMicros = 0.0;
  PostResult post;  ///< empty when the search found no path
  Path finalPath;   ///< post.path, or the grid path for --post none
  double finalLength = 0.0;
  PathCheck check;  ///< validatePath on finalPath (when found)
};

/// Searches start -> goal and post-processes the path (start and goal already checked).
QueryRun runQuery(const Grid& grid, GridSearch& search, PostStep& post, const Vertex& start,
                  const Vertex& goal);

/// Names shown in reports.
struct QueryNames {
  std::string map;
  std::string planner;
  std::string post;
};

/// The human-readable report, one "key  value" line each.
std::string describeQuery(const Grid& grid, const QueryNames& names, const QueryRun& run);
/// The same as JSON, with both paths.
nlohmann::ordered_json queryJson(const Grid& grid, const QueryNames& names, const QueryRun& run);
/// Writes the picture (the format chosen by the caller). Throws hvg::Error if it cannot.
void drawQuery(const Grid& grid, const QueryNames& names, const QueryRun& run,
               const std::string& file, bool svg);

}  // namespace hvg::cli
