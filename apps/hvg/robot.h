// Robot options of the hvg command line: ROS map.yaml maps, map edits and inflation for a disc
// robot (--radius). Shared by plan, scen and demo. See docs/cli.md, "Robot maps".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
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
  std::string file;  ///< the map file as given
  Grid original;     ///< as read, after the edits
  Grid grid;         ///< inflated for the robot (== original for radius 0)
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

/// checkScenario against the map as read. For a map.yaml, whose rows are read y up (ROS), a
/// failure also says that the scenario's y counts down from the image's top row (MovingAI), so
/// that its cell (x, y) is this map's cell (x, H - 1 - y).
void checkScenarioOnMap(const std::vector<ScenarioQuery>& queries, const RobotMap& map,
                        const std::string& scen);

/// A query end given in metres (--start-world X,Y) and the lattice point it plans from.
struct WorldQueryPoint {
  Point world;          ///< as given, metres
  Vertex lattice;       ///< the nearest lattice point
  double offset = 0.0;  ///< metres between the two
};

/// "1.5,-2.25" in metres -> the nearest lattice point of a map.yaml's frame. Throws UsageError
/// naming the option for bad text, a map without a world frame, or a point outside the frame's
/// bounds [x0, x0 + W r] x [y0, y0 + H r].
WorldQueryPoint worldQueryPoint(const RobotMap& map, const std::string& option,
                                const std::string& text);
/// "world    start (X, Y) m -> lattice point I,J (D m away)".
std::string describeWorldPoint(const WorldQueryPoint& p, const std::string& which);

/// "robot" and "world" lines for the text report ("" when neither applies).
std::string describeRobot(const RobotMap& map, const Path& finalPath, double finalLength);
/// The same for --json: keys "radius_cells", "world" (origin, resolution, path in metres).
void addRobotJson(const RobotMap& map, const Path& finalPath, double finalLength,
                  nlohmann::ordered_json& j);

}  // namespace hvg::cli
