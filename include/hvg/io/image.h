// Grid maps from images: PNG (libpng), PGM and PPM (binary and ASCII). By default pixel row 0 (the
// top of the image) is y = 0, so a picture of the grid drawn with y down looks like the image;
// ImageRowOrder::kBottomRowIsY0 gives the world-map reading (y up, as ROS map_server).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"

namespace hvg {

/// Which image row becomes grid row y = 0.
enum class ImageRowOrder : uint8_t {
  /// The top pixel row is y = 0 (the default: a y-down picture of the grid looks like the image).
  kTopRowIsY0,
  /// The bottom pixel row is y = 0 (y up: a world map looks like the image, as in ROS).
  kBottomRowIsY0,
};

/// How an image's pixels become free and blocked cells.
struct ImageOptions {
  /// Grey level (0..255, after converting colour to luma) that separates dark from light.
  int threshold = 128;
  /// Dark pixels (grey < threshold) are obstacles: the obvious reading of a black-on-white plan.
  bool darkIsBlocked = true;
  /// Pixels with alpha below 128 count as free (a transparent background).
  bool transparentIsFree = true;
  /// Which pixel row is y = 0 (default: the top one).
  ImageRowOrder rowOrder = ImageRowOrder::kTopRowIsY0;
};

/// Decoded pixels, row 0 at the top of the image: 8-bit grey (colour as Rec. 601 luma) and alpha.
struct ImagePixels {
  int width = 0;               ///< pixels per row
  int height = 0;              ///< rows
  std::vector<uint8_t> grey;   ///< grey[y * width + x]
  std::vector<uint8_t> alpha;  ///< empty: the image is opaque
};

/// The pixels of a PNG, PGM or PPM held in memory (errors as decodeImageMap).
ImagePixels decodeImagePixels(const std::string& bytes, const std::string& sourceName);
/// The pixels of an image file (errors as readImageMap).
ImagePixels readImagePixels(const std::string& path);

/// Reads a PNG, PGM or PPM (chosen by content, not extension). Throws hvg::ParseError naming the
/// file (and the pixel or header field) when it cannot be decoded.
Grid readImageMap(const std::string& path, const ImageOptions& options = {});

/// Decodes a PNG, PGM or PPM held in memory (chosen by content); sourceName names it in errors.
Grid decodeImageMap(const std::string& bytes, const std::string& sourceName,
                    const ImageOptions& options = {});

}  // namespace hvg

// readMap (any map file) lives in hvg/io/read_map.h; included here so that code which found it
// in this header keeps compiling. Last, as read_map.h needs ImageOptions from above.
#include "hvg/io/read_map.h"  // IWYU pragma: export
