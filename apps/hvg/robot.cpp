#include "robot.h"

#include <cctype>
#include <charconv>
#include <cmath>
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
