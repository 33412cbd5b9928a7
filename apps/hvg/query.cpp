#include "query.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace hvg::cli {

namespace {

std::string point(const Vertex& v) { return std::to_string(v.x) + "," + std::to_string(v.y); }

std::string change(double from, double to) {
  const std::string pct = percentChange(from, to, 2);
  return pct.empty() ? pct : " (" + pct + ")";
}

std::string hvgLine(const HvgStats& s) {
  std::ostringstream out;
  out << "scans " << micros(s.scanMicros) << ", graph " << micros(s.graphMicros) << ", search "
      << micros(s.searchMicros) << ", total " << micros(s.totalMicros) << "; |V_h| "
      << s.horizontalCorners << ", |V_v| " << s.verticalCorners << ", |V_HVG| " << s.graphVertices
      << ", edges " << s.edgesKept << " of " << s.edgesTested << " tested, " << s.scanOrigins
      << " scan origins" << (s.returnedInput ? "; returned the input unchanged" : "")
      << (s.outputRejected ? " (its graph path failed validatePath)" : "");
  return out.str();
}

nlohmann::ordered_json pathJson(const Path& path) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Point& p : path) out.push_back({p.x, p.y});
  return out;
}

}  // namespace

QueryRun runQuery(const Grid& grid, GridSearch& search, PostStep& post, const Vertex& start,
                  const Vertex& goal) {
  QueryRun run;
  run.start = start;
  run.goal = goal;
  const auto t0 = std::chrono::steady_clock::now();
  run.search = search.search(start, goal);
  run.searchMicros =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  if (!run.search.found) return run;
  run.post = post.run(grid, run.search.path);
  run.finalPath = run.post.path;
  run.finalLength = pathLength(run.finalPath);
  run.check = validatePath(grid, run.finalPath);
  return run;
}

std::string describeQuery(const Grid& grid, const QueryNames& names, const QueryRun& run) {
  std::ostringstream out;
  out << "map      " << names.map << " (" << grid.width() << " x " << grid.height() << ", "
      << grid.freeCount() << " free cells)\n";
  out << "query    " << point(run.start) << " -> " << point(run.goal) << "\n";
  const SearchResult& s = run.search;
  if (!s.found) {
    out << "search   " << names.planner << ": no path (" << s.expanded << " expanded, "
        << micros(run.searchMicros) << ")\n";
    return out.str();
  }
  out << "search   " << names.planner << ": length " << fixed(s.length, 6) << ", " << s.path.size()
      << " vertices, " << s.expanded << " expanded, " << micros(run.searchMicros) << "\n";
  out << "post     " << names.post << ": length " << fixed(run.finalLength, 6)
      << change(s.length, run.finalLength) << ", " << run.finalPath.size() << " vertices, "
      << micros(run.post.micros) << "\n";
  if (run.post.hasHvgStats) out << "hvg      " << hvgLine(run.post.hvg) << "\n";
  out << "check    "
      << (run.check.valid() ? std::string("the final path is valid (validatePath)")
                            : "INVALID final path: " + run.check.message)
      << "\n";
  return out.str();
}

nlohmann::ordered_json queryJson(const Grid& grid, const QueryNames& names, const QueryRun& run) {
  nlohmann::ordered_json j;
  j["map"] = names.map;
  j["width"] = grid.width();
  j["height"] = grid.height();
  j["start"] = {run.start.x, run.start.y};
  j["goal"] = {run.goal.x, run.goal.y};
  j["planner"] = names.planner;
  j["post"] = names.post;
  j["found"] = run.search.found;
  const SearchResult& s = run.search;
  j["search"] = {{"length", s.found ? nlohmann::ordered_json(s.length) : nullptr},
                 {"vertices", s.path.size()},
                 {"expanded", s.expanded},
                 {"generated", s.generated},
                 {"micros", run.searchMicros}};
  if (!s.found) return j;
  nlohmann::ordered_json post = {
      {"length", run.finalLength}, {"vertices", run.finalPath.size()}, {"micros", run.post.micros}};
  if (run.post.hasHvgStats) {
    const HvgStats& h = run.post.hvg;
    post["hvg"] = {
        {"scan_micros", h.scanMicros},
        {"graph_micros", h.graphMicros},
        {"search_micros", h.searchMicros},
        {"total_micros", h.totalMicros},
        {"input_points", h.inputPoints},
        {"scan_origins", h.scanOrigins},
        {"path_corners", h.pathCorners},
        {"horizontal_corners", h.horizontalCorners},
        {"vertical_corners", h.verticalCorners},
        {"graph_vertices", h.graphVertices},
        {"edges_tested", h.edgesTested},
        {"edges_kept", h.edgesKept},
        {"expanded", h.expanded},
        {"candidates", h.candidates},
        {"graph_length", std::isfinite(h.graphLength) ? nlohmann::ordered_json(h.graphLength)
                                                      : nlohmann::ordered_json(nullptr)},
        {"returned_input", h.returnedInput},
        {"output_rejected", h.outputRejected}};
  }
  j["postprocessing"] = post;
  j["length"] = run.finalLength;
  j["valid"] = run.check.valid();
  if (!run.check.valid()) j["invalid_reason"] = run.check.message;
  j["path"] = pathJson(run.finalPath);
  j["grid_path"] = pathJson(toPath(s.path));
  return j;
}

PictureGeometry drawQuery(const RobotMap& map, const QueryNames& names, const QueryRun& run,
                          const std::string& file, bool svg) {
  const Grid& grid = map.grid;
  Drawing d;
  d.grid = &grid;
  d.yUp = map.ros;
  if (map.ros) d.frame = WorldFrame{map.info.originX, map.info.originY, map.info.resolution};
  if (map.radiusCells > 0.0) {
    d.original = &map.original;
    d.inflatedLabel = "inflated for the robot's radius (" + exact(map.radiusCells) + " cells" +
                      (map.ros ? ", " + exact(map.radius) + " m)" : ")");
  }
  d.title = std::filesystem::path(names.map).filename().string() + " (" +
            std::to_string(grid.width()) + " x " + std::to_string(grid.height()) +
            "): " + names.planner + " + " + names.post;
  d.start = toPoint(run.start);
  d.goal = toPoint(run.goal);
  const SearchResult& s = run.search;
  if (!s.found) {
    d.notes.push_back(names.planner + " found no path");
  } else {
    d.paths.push_back(gridPathLayer(toPath(s.path), names.planner + " path: " + fixed(s.length, 3) +
                                                        ", " + std::to_string(s.path.size()) +
                                                        " vertices"));
    if (names.post != "none")
      d.paths.push_back(
          finalPathLayer(run.finalPath, names.post + ": " + fixed(run.finalLength, 3) +
                                            change(s.length, run.finalLength) + ", " +
                                            std::to_string(run.finalPath.size()) + " vertices"));
    if (run.post.hasHvgStats && !run.post.graph.vertices.empty()) d.graph = &run.post.graph;
    std::string timing = "search " + micros(run.searchMicros);
    if (names.post != "none") timing += ", " + names.post + " " + micros(run.post.micros);
    if (run.post.hasHvgStats)
      timing += " (scans " + micros(run.post.hvg.scanMicros) + ", graph " +
                micros(run.post.hvg.graphMicros) + ", search " + micros(run.post.hvg.searchMicros) +
                ")";
    d.notes.push_back(timing);
    if (!run.check.valid()) d.notes.push_back("INVALID final path: " + run.check.message);
  }
  if (svg)
    writeSvg(d, file);
  else
    writePng(d, file);
  return pictureGeometry(d);
}

nlohmann::ordered_json pictureJson(const PictureGeometry& g) {
  return {{"width", g.width},      {"height", g.height},   {"cell_pixels", g.cellPixels},
          {"map_left", g.originX}, {"map_top", g.originY}, {"y_up", g.yUp}};
}

}  // namespace hvg::cli
