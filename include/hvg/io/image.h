// Grid maps from images: PNG (libpng), PGM and PPM (binary and ASCII). Pixel row 0 (the top of the
// image) is y = 0, so a picture of the grid drawn with y down looks like the image.
#pragma once

#include <string>

#include "hvg/domain/grid.h"

namespace hvg {

/// How an image's pixels become free and blocked cells.
struct ImageOptions {
  /// Grey level (0..255, after converting colour to luma) that separates dark from light.
  int threshold = 128;
  /// Dark pixels (grey < threshold) are obstacles: the obvious reading of a black-on-white plan.
  bool darkIsBlocked = true;
  /// Pixels with alpha below 128 count as free (a transparent background).
  bool transparentIsFree = true;
};

/// Reads a PNG, PGM or PPM (chosen by content, not extension). Throws hvg::ParseError naming the
/// file (and the pixel or header field) when it cannot be decoded.
Grid readImageMap(const std::string& path, const ImageOptions& options = {});

/// Decodes a PNG, PGM or PPM held in memory (chosen by content); sourceName names it in errors.
Grid decodeImageMap(const std::string& bytes, const std::string& sourceName,
                    const ImageOptions& options = {});

/// Reads any map file: .map (MovingAI), otherwise an image.
Grid readMap(const std::string& path, const ImageOptions& options = {});

}  // namespace hvg
