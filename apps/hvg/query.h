// One query: search, post-process, check; and its report (text, JSON, pictures). Shared by the
// plan and demo commands (scen uses runQuery only).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "hvg/domain/path_validator.h"
#include "render/render.h"
#include "robot.h"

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
/// Writes the picture of a query on map.grid (the format chosen by the caller): a map.yaml as
/// RViz shows it (y up, axes in metres), other maps y down with axes in cells, the cells the
/// robot's inflation blocked apart from the map's own. Returns where the map is in the picture.
/// Throws hvg::Error if it cannot.
PictureGeometry drawQuery(const RobotMap& map, const QueryNames& names, const QueryRun& run,
                          const std::string& file, bool svg);
/// The picture's geometry for --json: its size, pixels per cell, the map's top-left pixel, y up.
nlohmann::ordered_json pictureJson(const PictureGeometry& g);

}  // namespace hvg::cli
