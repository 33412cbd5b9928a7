// floorplan_demo [OUT_DIR]: one A* path across the bundled office floor plan (data/floorplan.png),
// post-processed by HVG, greedy smoothing and string pulling; prints their lengths and times and
// draws all of them on one picture (floorplan-demo.png and .svg in OUT_DIR, default ".").
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/image.h"
#include "hvg/post/greedy.h"
#include "hvg/post/string_pull.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "render/render.h"

namespace {

struct Method {
  const char* name;
  hvg::Rgb color;
  double width;
  std::function<hvg::Path(const hvg::Grid&, const hvg::Path&)> run;
};

int run(const std::string& outDir) {
  const std::string map = std::string(HVG_DATA_DIR) + "/floorplan.png";
  const hvg::Grid grid = hvg::readMap(map);
  // From the west room of the top row, through the corridor, to the far corner of the east room
  // of the bottom row.
  const hvg::Vertex start{6, 40};
  const hvg::Vertex goal{194, 140};

  auto astar = hvg::makeSearch("astar", grid);
  auto t0 = std::chrono::steady_clock::now();
  const hvg::SearchResult found = astar->search(start, goal);
  const double searchUs =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  if (!found.found) throw hvg::Error(map + ": no path from (6, 40) to (194, 140)");
  const hvg::Path gridPath = hvg::toPath(found.path);
  std::printf("floorplan.png (%d x %d), A* from (%d, %d) to (%d, %d)\n", grid.width(),
              grid.height(), start.x, start.y, goal.x, goal.y);
  std::printf("  %-11s length %9.4f  %4zu vertices  %8.0f us\n", "A*", found.length,
              gridPath.size(), searchUs);

  hvg::HvgEngine engine;
  // HVG first (thick), the others thinner on top so that equal paths stay visible.
  const std::vector<Method> methods = {
      {"hvg",
       {0.10, 0.35, 0.85},
       2.5,
       [&engine](const hvg::Grid& g, const hvg::Path& p) { return engine.run(g, p).path; }},
      {"greedy", {0.15, 0.65, 0.25}, 1.5, hvg::greedySmooth},
      {"stringpull", {0.60, 0.20, 0.70}, 1.5, hvg::stringPull},
  };
  hvg::Drawing d;
  d.grid = &grid;
  d.title = "floorplan.png: A* path post-processed three ways";
  d.start = hvg::toPoint(start);
  d.goal = hvg::toPoint(goal);
  char label[160];
  std::snprintf(label, sizeof label, "A*: %.3f, %zu vertices", found.length, gridPath.size());
  d.paths.push_back(hvg::gridPathLayer(gridPath, label));
  bool allValid = true;
  for (const Method& m : methods) {
    t0 = std::chrono::steady_clock::now();
    const hvg::Path path = m.run(grid, gridPath);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const hvg::PathCheck check = hvg::validatePath(grid, path);
    allValid = allValid && check.valid();
    const double length = hvg::pathLength(path);
    std::printf("  %-11s length %9.4f  %4zu vertices  %8.0f us  %s\n", m.name, length, path.size(),
                us, check.valid() ? "valid" : check.message.c_str());
    std::snprintf(label, sizeof label, "%s: %.3f (%+.2f%%), %zu vertices", m.name, length,
                  (length / found.length - 1) * 100, path.size());
    d.paths.push_back({path, label, m.color, m.width});
  }
  std::filesystem::create_directories(outDir);
  const std::string png = (std::filesystem::path(outDir) / "floorplan-demo.png").string();
  const std::string svg = (std::filesystem::path(outDir) / "floorplan-demo.svg").string();
  hvg::writePng(d, png);
  hvg::writeSvg(d, svg);
  std::printf("picture %s\npicture %s\n", png.c_str(), svg.c_str());
  return allValid ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 ||
      (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
    std::fprintf(stderr, "usage: floorplan_demo [OUT_DIR]\n");
    return argc > 2 ? 2 : 0;
  }
  try {
    return run(argc == 2 ? argv[1] : ".");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floorplan_demo: error: %s\n", e.what());
    return 1;
  }
}
