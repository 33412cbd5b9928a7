#include "robot.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "hvg/domain/inflate.h"
#include "hvg/util/error.h"

namespace hvg::cli {

namespace {

bool isYaml(const std::string& path) {
  std::string ext = path.size() >= 5 ? path.substr(path.size() - 5) : path;
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".yaml" || ext.substr(1) == ".yml";
}

struct Rect {
  int x0, y0, x1, y1;
};

Rect parseRect(const std::string& option, const std::string& text) {
  Rect r{};
  int* out[4] = {&r.x0, &r.y0, &r.x1, &r.y1};
  size_t pos = 0;
  bool ok = true;
  for (int i = 0; i < 4 && ok; ++i) {
    const size_t end = i < 3 ? text.find(',', pos) : text.size();
    ok = end != std::string::npos && end > pos;
    if (ok) {
      const char* first = text.data() + pos;
      const char* last = text.data() + end;
      const auto [ptr, ec] = std::from_chars(first, last, *out[i]);
      ok = ec == std::errc() && ptr == last;
      pos = end + 1;
    }
  }
  if (!ok)
    throw UsageError(option +
                     ": expected a cell rectangle X0,Y0,X1,Y1 (four integers, inclusive), " +
                     "got '" + text + "'");
  return r;
}

void applyRect(Grid& grid, const std::string& option, const std::string& text, bool value) {
  const Rect r = parseRect(option, text);
  if (r.x0 > r.x1 || r.y0 > r.y1 || r.x0 < 0 || r.y0 < 0 || r.x1 >= grid.width() ||
      r.y1 >= grid.height())
    throw UsageError(option + " " + text + ": the rectangle must satisfy X0 <= X1, Y0 <= Y1 and " +
                     "lie in the map's cells 0,0.." + std::to_string(grid.width() - 1) + "," +
                     std::to_string(grid.height() - 1));
  grid.setBlockedRect(r.x0, r.y0, r.x1, r.y1, value);
}

std::string metres(double x) { return fixed(x, 4); }

// The whole text is a finite decimal number.
bool parseMetres(const std::string& text, double* value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, *value);
  return first != last && ec == std::errc() && ptr == last && std::isfinite(*value);
}

}  // namespace

void addRobotOptions(CLI::App* sub, RobotArgs* args, bool edits) {
  sub->add_option("--radius", args->radius,
                  "Plan for a disc robot of this radius: cells, or metres with a map.yaml "
                  "(default 0: a point)")
      ->check(CLI::Range(0.0, 1e9));
  if (!edits) return;
  sub->add_option("--block", args->block,
                  "Block the cells X0,Y0,X1,Y1 (inclusive) before planning; repeatable")
      ->type_name("X0,Y0,X1,Y1");
  sub->add_option("--free", args->free,
                  "Free the cells X0,Y0,X1,Y1 after the --block edits; repeatable")
      ->type_name("X0,Y0,X1,Y1");
  sub->add_flag("--unknown-free", args->unknownFree,
                "map.yaml: unknown cells are free (default: blocked)");
}

RobotMap loadRobotMap(const std::string& path, const ImageOptions& image, const RobotArgs& args) {
  RobotMap m;
  m.file = path;
  if (isYaml(path)) {
    RosMapOptions options;
    options.unknownIsFree = args.unknownFree;
    m.original = readRosMap(path, options, &m.info);
    m.ros = true;
  } else {
    if (args.unknownFree)
      throw UsageError("--unknown-free applies to map.yaml maps only (" + path + " is not one)");
    m.original = readMap(path, image);
  }
  for (const std::string& r : args.block) applyRect(m.original, "--block", r, true);
  for (const std::string& r : args.free) applyRect(m.original, "--free", r, false);
  if (!std::isfinite(args.radius) || args.radius < 0.0)
    throw UsageError("--radius: expected a finite number >= 0, got " + exact(args.radius));
  m.radius = args.radius;
  m.radiusCells = m.ros ? radiusInCells(args.radius, m.info.resolution) : args.radius;
  m.grid = inflateGrid(m.original, m.radiusCells);
  return m;
}

void checkRobotQueryPoint(const RobotMap& map, const Vertex& v, const std::string& option) {
  checkQueryPoint(map.original, v, option);
  if (map.radiusCells > 0.0 && !map.grid.inFreeClosure(toPoint(v)))
    throw UsageError(option + " " + std::to_string(v.x) + "," + std::to_string(v.y) +
                     " is closer than the robot's radius (" + exact(map.radiusCells) +
                     " cells) to an obstacle or the map's edge");
}

void checkScenarioOnMap(const std::vector<ScenarioQuery>& queries, const RobotMap& map,
                        const std::string& scen) {
  try {
    checkScenario(queries, map.original, scen);
  } catch (const ParseError& e) {
    if (!map.ros) throw;
    const std::string where =
        e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : std::string()) + ": ";
    const std::filesystem::path image =
        std::filesystem::path(map.file).parent_path() / map.info.image;
    throw ParseError(e.file(), e.line(),
                     std::string(e.what()).substr(where.size()) +
                         " (the map is a map.yaml, read y up as ROS does: its cell (x, y) is "
                         "image row H - 1 - y, while a .scen counts y down from the image's top "
                         "row, so the scenario's y is flipped here; run it against the image, "
                         "--map " +
                         image.lexically_normal().string() + ", or write it with y' = " +
                         std::to_string(map.original.height() - 1) + " - y)");
  }
}

WorldQueryPoint worldQueryPoint(const RobotMap& map, const std::string& option,
                                const std::string& text) {
  const size_t comma = text.find(',');
  WorldQueryPoint p;
  if (comma == std::string::npos || !parseMetres(text.substr(0, comma), &p.world.x) ||
      !parseMetres(text.substr(comma + 1), &p.world.y))
    throw UsageError(option + ": expected a world point X,Y in metres (two numbers, e.g. " +
                     "1.5,-2.25), got '" + text + "'");
  if (!map.ros)
    throw UsageError(option + " needs a map with a world frame (a map.yaml); this map has " +
                     "none: give the lattice point with " +
                     option.substr(0, option.find("-world")));
  const RosMapInfo& i = map.info;
  const double x1 = i.originX + map.grid.width() * i.resolution;
  const double y1 = i.originY + map.grid.height() * i.resolution;
  const double cx = (p.world.x - i.originX) / i.resolution;
  const double cy = (p.world.y - i.originY) / i.resolution;
  const double slack = 1e-9;  // cells: a bound written in metres may round just outside
  if (!(cx >= -slack && cx <= map.grid.width() + slack && cy >= -slack &&
        cy <= map.grid.height() + slack))
    throw UsageError(option + " " + text + " is outside the map's frame: x from " +
                     exact(i.originX) + " to " + exact(x1) + " m, y from " + exact(i.originY) +
                     " to " + exact(y1) + " m");
  p.lattice = {static_cast<int32_t>(std::lround(std::clamp(cx, 0.0, 1.0 * map.grid.width()))),
               static_cast<int32_t>(std::lround(std::clamp(cy, 0.0, 1.0 * map.grid.height())))};
  p.offset = std::hypot(cx - p.lattice.x, cy - p.lattice.y) * i.resolution;
  return p;
}

std::string describeWorldPoint(const WorldQueryPoint& p, const std::string& which) {
  return "world    " + which + " (" + exact(p.world.x) + ", " + exact(p.world.y) +
         ") m -> lattice point " + std::to_string(p.lattice.x) + "," + std::to_string(p.lattice.y) +
         " (" + metres(p.offset) + " m away)\n";
}

std::string describeRobot(const RobotMap& map, const Path& finalPath, double finalLength) {
  std::ostringstream out;
  if (map.radiusCells > 0.0) {
    out << "robot    disc of radius " << exact(map.radiusCells) << " cells";
    if (map.ros) out << " (" << exact(map.radius) << " m)";
    out << ": the inflated map has " << map.grid.freeCount() << " of " << map.original.freeCount()
        << " free cells\n";
  }
  if (map.ros) {
    const RosMapInfo& i = map.info;
    out << "world    origin (" << exact(i.originX) << ", " << exact(i.originY) << ") m, "
        << exact(i.resolution) << " m/cell";
    if (!finalPath.empty()) {
      const Point& a = finalPath.front();
      const Point& b = finalPath.back();
      out << "; from (" << metres(i.originX + a.x * i.resolution) << ", "
          << metres(i.originY + a.y * i.resolution) << ") to ("
          << metres(i.originX + b.x * i.resolution) << ", "
          << metres(i.originY + b.y * i.resolution) << ") m, length "
          << metres(finalLength * i.resolution) << " m";
    }
    out << "\n";
  }
  return out.str();
}

void addRobotJson(const RobotMap& map, const Path& finalPath, double finalLength,
                  nlohmann::ordered_json& j) {
  if (map.radiusCells > 0.0) j["radius_cells"] = map.radiusCells;
  if (!map.ros) return;
  const RosMapInfo& i = map.info;
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (const Point& p : finalPath)
    path.push_back({i.originX + p.x * i.resolution, i.originY + p.y * i.resolution});
  j["world"] = {{"origin", {i.originX, i.originY}},
                {"resolution", i.resolution},
                {"length", finalLength * i.resolution},
                {"path", path}};
}

}  // namespace hvg::cli
