// Any map file by its name or its content: MovingAI .map, ROS map_server .yaml/.yml, or an image
// (PNG, PGM, PPM). See docs/limits.md ("Files") for the size cap every reader applies.
#pragma once

#include <string>

#include "hvg/domain/grid.h"
#include "hvg/io/image.h"

namespace hvg {

/// Reads any map file: .map (MovingAI), .yaml/.yml (ROS map_server, see hvg/io/ros_map.h: its
/// own conventions, options ignored), otherwise a MovingAI map if the file starts with "type ",
/// else an image (options apply). The file is read once, through the readers' size cap. Throws
/// hvg::ParseError naming the file (and the line) when it cannot be read or parsed.
Grid readMap(const std::string& path, const ImageOptions& options = {});

}  // namespace hvg
