// Robot options of the hvg command line: ROS map.yaml maps, map edits and inflation for a disc
// robot (--radius). Shared by plan, scen and demo. See docs/cli.md, "Robot maps".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "hvg/io/image.h"
#include "hvg/io/ros_map.h"

namespace hvg::cli {

struct RobotArgs {
  double radius = 0.0;  ///< cells, or metres with a map.yaml
  bool unknownFree = false;
  std::vector<std::string> block;  ///< "X0,Y0,X1,Y1" cell rectangles
  std::vector<std::string> free;
};

/// Adds --radius (and, with edits, --block, --free and --unknown-free) to a sub-command.
void addRobotOptions(CLI::App* sub, RobotArgs* args, bool edits);

/// The map a query plans on, and where it came from.
struct RobotMap {
  Grid original;  ///< as read, after the edits
  Grid grid;      ///< inflated for the robot (== original for radius 0)
  bool ros = false;
  RosMapInfo info;           ///< filled for a map.yaml
  double radius = 0.0;       ///< --radius as given (metres with a map.yaml)
  double radiusCells = 0.0;  ///< the robot's radius in cells
};

/// Reads the map (.map, .yaml/.yml or an image), applies --block then --free (cell rectangles),
/// then inflates for --radius. Throws UsageError for a bad option, hvg::Error for a bad file.
RobotMap loadRobotMap(const std::string& path, const ImageOptions& image, const RobotArgs& args);

/// checkQueryPoint on the planning grid, saying so when the robot's inflation blocked the point.
void checkRobotQueryPoint(const RobotMap& map, const Vertex& v, const std::string& option);

/// "robot" and "world" lines for the text report ("" when neither applies).
std::string describeRobot(const RobotMap& map, const Path& finalPath, double finalLength);
/// The same for --json: keys "radius_cells", "world" (origin, resolution, path in metres).
void addRobotJson(const RobotMap& map, const Path& finalPath, double finalLength,
                  nlohmann::ordered_json& j);

}  // namespace hvg::cli
