// Pictures of grids, paths and the HVG's construction (like Figure 3 of the HVG paper), drawn
// with cairo to PNG or SVG, with axes in cells or metres. Not part of the engine library: used by
// the hvg command line and the demos. y points down by default, as in MovingAI maps and images
// (pixel row 0 is y = 0); Drawing::yUp draws a map.yaml as RViz shows it (y = 0 at the bottom).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"

namespace hvg {

/// A colour, each channel in [0, 1].
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

/// One polyline of a picture, with its legend entry.
struct PathLayer {
  Path path;
  std::string label;  ///< legend text, e.g. "A*: 123.46 (140 vertices)"; empty: no legend entry
  Rgb color;
  double width = 1.0;  ///< line width in multiples of the picture's base line width
};

/// The grid path's usual style: thin orange.
PathLayer gridPathLayer(Path path, std::string label);
/// The final (post-processed) path's usual style: thick blue.
PathLayer finalPathLayer(Path path, std::string label);

/// A map's world frame: lattice point (x, y) is at (originX + x r, originY + y r) metres, r the
/// resolution.
struct WorldFrame {
  double originX = 0.0;
  double originY = 0.0;
  double resolution = 1.0;  ///< metres per cell
};

/// What to draw. Layers are drawn in order (later on top), after the map and the graph.
struct Drawing {
  const Grid* grid = nullptr;  ///< required
  std::string title;           ///< first line above the map (empty: none)
  std::vector<PathLayer> paths;
  const HvgGraph* graph = nullptr;  ///< the HVG's scans, V_h, V_v, V_HVG and edges (optional)
  std::optional<Point> start;       ///< marked with a green disc
  std::optional<Point> goal;        ///< marked with a red disc
  std::vector<std::string> notes;   ///< extra legend lines (query, timings, ...)
  /// y up (lattice y = 0 at the bottom), as RViz shows a map.yaml; false: y down, as MovingAI
  /// maps and images.
  bool yUp = false;
  /// Axes in metres in this frame; none: axes in cells.
  std::optional<WorldFrame> frame;
  /// The map before inflation (same size as grid): cells free in it but blocked in grid are
  /// drawn apart, as inflated for the robot.
  const Grid* original = nullptr;
  std::string inflatedLabel = "inflated (within the robot's radius of an obstacle)";  ///< legend
};

struct DrawOptions {
  int maxPixels = 1600;  ///< the map's long side is scaled down to at most this (>= 1 px per cell)
  int maxCellPixels = 40;   ///< small maps are scaled up to at most this many pixels per cell
  bool showScans = true;    ///< the graph's scans
  bool showCorners = true;  ///< V_h, V_v and V_HVG markers
  bool showEdges = true;    ///< the graph's visibility edges
  bool showAxes = true;     ///< ticks and labels along the map's left and bottom sides
};

/// Pixels per cell chosen for a width x height map (an integer, at least 1).
int cellPixels(int width, int height, const DrawOptions& options = {});

/// Where the map lands in the picture: its top-left corner is at pixel (originX, originY), and
/// lattice point (x, y) at (pixelX(x), pixelY(y)).
struct PictureGeometry {
  int width = 0;   ///< picture width in pixels
  int height = 0;  ///< picture height in pixels
  int cellPixels = 1;
  double originX = 0.0;
  double originY = 0.0;
  bool yUp = false;   ///< Drawing::yUp
  int mapHeight = 0;  ///< the grid's height in cells
  /// The pixel column of lattice x.
  double pixelX(double x) const { return originX + x * cellPixels; }
  /// The pixel row of lattice y (counted from the top for yUp).
  double pixelY(double y) const { return originY + (yUp ? mapHeight - y : y) * cellPixels; }
};
/// The geometry writePng and writeSvg use for this drawing. Same errors as writePng.
PictureGeometry pictureGeometry(const Drawing& drawing, const DrawOptions& options = {});

/// Writes the drawing as a PNG file. Throws hvg::Error naming the file if it cannot be written
/// and if the drawing has no grid.
void writePng(const Drawing& drawing, const std::string& file, const DrawOptions& options = {});
/// Writes the drawing as an SVG file: the map as rectangles (one per run of blocked cells in a
/// row), or, beyond 40000 runs, as an embedded image at the picture's resolution. Same errors as
/// writePng.
void writeSvg(const Drawing& drawing, const std::string& file, const DrawOptions& options = {});

}  // namespace hvg
