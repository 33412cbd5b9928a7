// The one whole-file reader of the map, image, scenario and YAML readers (internal): a size cap
// checked before a regular file is read, the same cap for pipes, devices and streams while they
// are read, and an early stop when the start already shows the parser will refuse the file. See
// docs/limits.md, "Files".
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include "hvg/domain/grid.h"
#include "hvg/io/image.h"

namespace hvg::io_detail {

/// The most bytes a map, image or scenario file may have: the largest .map (2^31 cells, a line
/// end per row) and its header fit, and so does every binary image at the decoders' limit of
/// 2^28 pixels (at most 2^31 bytes of samples, PNG stored without compression).
constexpr uint64_t kMaxMapFileBytes = (uint64_t{1} << 31) + (uint64_t{1} << 23);
/// The most bytes of a map_server YAML file (a dozen keys).
constexpr uint64_t kMaxYamlFileBytes = uint64_t{1} << 20;

/// True when a file that starts with these bytes is refused by its parser whatever follows.
using RefusesStart = bool (*)(std::string_view start);

/// The bytes of the file at path: the whole file, or only its first block when refusesStart says
/// the parser will refuse it (the parser then reports what is wrong from that block). Throws
/// hvg::ParseError naming the file for a directory, a file that cannot be opened or read, and a
/// file larger than maxBytes: a regular file before anything is read, any other (a pipe, a
/// device) once more than maxBytes have been read.
std::string readWholeFile(const std::string& path, uint64_t maxBytes,
                          RefusesStart refusesStart = nullptr);

/// The rest of a stream, with the same cap (hvg::ParseError naming sourceName).
std::string readWholeStream(std::istream& in, const std::string& sourceName, uint64_t maxBytes);

/// A PNG signature or a netpbm magic number (P1..P6 and a blank or comment) at the start.
bool looksLikeImage(std::string_view start);
/// Throws hvg::Error naming an ImageOptions field outside its range (image.cpp).
void checkImageOptions(const ImageOptions& options);
/// The MovingAI map parser on the text of a .map file (movingai.cpp).
Grid parseMovingAiMapText(std::string_view text, const std::string& sourceName);

}  // namespace hvg::io_detail
