#include "hvg/io/read_map.h"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "hvg/io/movingai.h"
#include "hvg/io/ros_map.h"
#include "read_file.h"

namespace hvg {

namespace {

bool endsWith(const std::string& path, const std::string& suffix) {
  if (path.size() < suffix.size()) return false;
  std::string ext = path.substr(path.size() - suffix.size());
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == suffix;
}

bool isMovingAiText(std::string_view start) { return start.substr(0, 5) == "type "; }

// Neither a MovingAI map under another name nor an image: the image decoder says so.
bool refusesAsMapOrImage(std::string_view start) {
  return !isMovingAiText(start) && !io_detail::looksLikeImage(start);
}

}  // namespace

Grid readMap(const std::string& path, const ImageOptions& options) {
  io_detail::checkImageOptions(options);
  if (endsWith(path, ".map")) return readMovingAiMap(path);
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) return readRosMap(path);
  const std::string bytes =
      io_detail::readWholeFile(path, io_detail::kMaxMapFileBytes, refusesAsMapOrImage);
  if (isMovingAiText(bytes)) return io_detail::parseMovingAiMapText(bytes, path);
  return decodeImageMap(bytes, path, options);
}

}  // namespace hvg
