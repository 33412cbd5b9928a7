// ROS map_server maps: a YAML file (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode) and its PGM/PNG image, read with map_server's conventions.
// The grid's cell (0, 0) is the image's lower-left pixel (y up) and covers the world square
// [originX, originX + resolution] x [originY, originY + resolution]. See docs/ompl.md, "Robot
// maps".
#pragma once

#include <string>

#include "hvg/domain/grid.h"

namespace hvg {

/// The fields of a map_server YAML file.
struct RosMapInfo {
  std::string image;          ///< the image file, as written (relative to the YAML's folder)
  double resolution = 0.0;    ///< metres per cell, > 0
  double originX = 0.0;       ///< world x of the lower-left pixel's lower-left corner (metres)
  double originY = 0.0;       ///< world y of that corner (metres)
  double originYaw = 0.0;     ///< radians; readRosMap refuses a non-zero yaw
  bool negate = false;        ///< true: white is occupied
  double occupiedThresh = 0;  ///< occupancy probability above which a cell is occupied
  double freeThresh = 0;      ///< occupancy probability below which a cell is free
  std::string mode;           ///< "trinary" (the default), "scale" or "raw"
};

/// How readRosMap turns map_server cell values into blocked and free cells.
struct RosMapOptions {
  /// Unknown cells (trinary and scale modes' -1, raw mode's 255) are free instead of blocked.
  bool unknownIsFree = false;
  /// Cells whose map_server value (0..100; raw mode 0..254) is at least this are blocked, as
  /// costmap_2d's lethal_cost_threshold (default 100: scale mode's 1..99 are free).
  int lethalThreshold = 100;
};

/// Parses the text of a map_server YAML file. Required keys: image, resolution, origin, negate,
/// occupied_thresh, free_thresh; mode is optional (trinary); other keys are ignored. Throws
/// hvg::ParseError naming sourceName, the line and the key for bad YAML, a missing key, a value of
/// the wrong type, a non-positive or non-finite resolution, a non-finite origin, thresholds
/// outside [0, 1] or free_thresh > occupied_thresh (or == in scale mode), or an unknown mode.
RosMapInfo parseRosMapYaml(const std::string& text, const std::string& sourceName);

/// map_server's value of one pixel (ROS 1 image_loader): grey after negate is g, the occupancy
/// probability p = (255 - g) / 255; p > occupiedThresh: 100, p < freeThresh: 0, otherwise -1
/// (trinary mode, or a transparent pixel) or 1 + 98 (p - freeThresh) / (occupiedThresh -
/// freeThresh) truncated (scale mode). Raw mode: g itself, 255 being -1.
int rosCellValue(int grey, bool transparent, const RosMapInfo& info);

/// Reads a map_server YAML file and its image (the path relative to the YAML's folder unless
/// absolute) into a grid, image row 0 at the top (y = height - 1). Fills *info if given. Throws
/// hvg::ParseError naming the file at fault, and for origin yaw != 0 (rotated maps are not
/// supported) or bad options.
Grid readRosMap(const std::string& yamlPath, const RosMapOptions& options = {},
                RosMapInfo* info = nullptr);

}  // namespace hvg
