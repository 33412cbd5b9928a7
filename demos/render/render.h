// Pictures of grids, paths and the HVG's construction (like Figure 3 of the HVG paper), drawn
// with cairo to PNG or SVG. Not part of the engine library: used by the hvg command line and the
// demos. y points down, as in the map file and in images (pixel row 0 is y = 0).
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

/// What to draw. Layers are drawn in order (later on top), after the map and the graph.
struct Drawing {
  const Grid* grid = nullptr;  ///< required
  std::string title;           ///< first line above the map (empty: none)
  std::vector<PathLayer> paths;
  const HvgGraph* graph = nullptr;  ///< the HVG's scans, V_h, V_v, V_HVG and edges (optional)
  std::optional<Point> start;       ///< marked with a green disc
  std::optional<Point> goal;        ///< marked with a red disc
  std::vector<std::string> notes;   ///< extra legend lines (query, timings, ...)
};

struct DrawOptions {
  int maxPixels = 1600;  ///< the map's long side is scaled down to at most this (>= 1 px per cell)
  int maxCellPixels = 40;   ///< small maps are scaled up to at most this many pixels per cell
  bool showScans = true;    ///< the graph's scans
  bool showCorners = true;  ///< V_h, V_v and V_HVG markers
  bool showEdges = true;    ///< the graph's visibility edges
};

/// Pixels per cell chosen for a width x height map (an integer, at least 1).
int cellPixels(int width, int height, const DrawOptions& options = {});

/// Where the map lands in the picture: lattice point (x, y) is at pixel
/// (originX + x * cellPixels, originY + y * cellPixels), y down.
struct PictureGeometry {
  int width = 0;   ///< picture width in pixels
  int height = 0;  ///< picture height in pixels
  int cellPixels = 1;
  double originX = 0.0;
  double originY = 0.0;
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
