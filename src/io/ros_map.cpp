#include "hvg/io/ros_map.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "hvg/io/image.h"
#include "hvg/util/error.h"
#include "read_file.h"

namespace hvg {

namespace {

constexpr const char* kRequired =
    "a map_server YAML needs image, resolution, origin, negate, occupied_thresh and free_thresh";

/// yaml-cpp marks are 0-based; ParseError lines are 1-based (0 = the whole file).
int lineOf(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) {
    std::string s = node.Scalar();
    if (s.size() > 40) s = s.substr(0, 40) + "...";
    return "'" + s + "'";
  }
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

struct Parsed {
  RosMapInfo info;
  int originLine = 0;
};

class Reader {
 public:
  Reader(const YAML::Node& doc, const std::string& name) : doc_(doc), name_(name) {}

  YAML::Node require(const char* key) const {
    const YAML::Node node = doc_[key];
    if (!node.IsDefined())
      throw ParseError(name_, 0, std::string("missing key '") + key + "' (" + kRequired + ")");
    if (node.IsNull())
      throw ParseError(name_, keyLine(key), std::string("key '") + key + "' has no value");
    return node;
  }

  /// The line of the key itself (a null value's mark lies wherever the parser went next).
  int keyLine(const char* key) const {
    for (auto it = doc_.begin(); it != doc_.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key) return lineOf(it->first);
    return 0;
  }

  double number(const YAML::Node& node, const std::string& key, const char* expected) const {
    double v = 0.0;
    bool ok = node.IsScalar();
    if (ok) {
      try {
        v = node.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !std::isfinite(v)) fail(node, key, expected);
    return v;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const char* expected) const {
    throw ParseError(name_, lineOf(node), key + ": expected " + expected + ", got " + shown(node));
  }

 private:
  const YAML::Node& doc_;
  const std::string& name_;
};

Parsed parse(const std::string& text, const std::string& name) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "bad YAML: " + e.msg);
  }
  if (!doc.IsMap())
    throw ParseError(name, doc.IsDefined() && !doc.IsNull() ? lineOf(doc) : 0,
                     std::string("expected a YAML mapping of keys to values (") + kRequired + ")");
  const Reader r(doc, name);
  Parsed out;
  RosMapInfo& info = out.info;
  try {
    const YAML::Node image = r.require("image");
    if (!image.IsScalar() || image.Scalar().empty())
      r.fail(image, "image", "the image file name (a string)");
    info.image = image.Scalar();

    const YAML::Node resolution = r.require("resolution");
    info.resolution = r.number(resolution, "resolution", "a positive number of metres per cell");
    if (!(info.resolution > 0.0))
      r.fail(resolution, "resolution", "a positive number of metres per cell");

    const YAML::Node origin = r.require("origin");
    out.originLine = lineOf(origin);
    if (!origin.IsSequence() || origin.size() != 3)
      r.fail(origin, "origin", "a list of three numbers [x, y, yaw]");
    const char* names[3] = {"origin x", "origin y", "origin yaw"};
    double o[3] = {0, 0, 0};
    for (size_t i = 0; i < 3; ++i) o[i] = r.number(origin[i], names[i], "a finite number");
    info.originX = o[0];
    info.originY = o[1];
    info.originYaw = o[2];

    const YAML::Node negate = r.require("negate");
    const std::string n = negate.IsScalar() ? negate.Scalar() : std::string();
    if (n == "0" || n == "false" || n == "False" || n == "FALSE")
      info.negate = false;
    else if (n == "1" || n == "true" || n == "True" || n == "TRUE")
      info.negate = true;
    else
      r.fail(negate, "negate", "0 or 1 (or false/true)");

    const YAML::Node occupied = r.require("occupied_thresh");
    info.occupiedThresh = r.number(occupied, "occupied_thresh", "a probability in [0, 1]");
    if (info.occupiedThresh < 0.0 || info.occupiedThresh > 1.0)
      r.fail(occupied, "occupied_thresh", "a probability in [0, 1]");
    const YAML::Node free = r.require("free_thresh");
    info.freeThresh = r.number(free, "free_thresh", "a probability in [0, 1]");
    if (info.freeThresh < 0.0 || info.freeThresh > 1.0)
      r.fail(free, "free_thresh", "a probability in [0, 1]");

    info.mode = "trinary";
    const YAML::Node mode = doc["mode"];
    if (mode.IsDefined() && !mode.IsNull()) {
      if (!mode.IsScalar() ||
          (mode.Scalar() != "trinary" && mode.Scalar() != "scale" && mode.Scalar() != "raw"))
        r.fail(mode, "mode", "trinary, scale or raw");
      info.mode = mode.Scalar();
    }
    if (info.freeThresh > info.occupiedThresh ||
        (info.mode == "scale" && info.freeThresh == info.occupiedThresh))
      throw ParseError(name, lineOf(free),
                       "free_thresh " + free.Scalar() + " must be " +
                           (info.mode == "scale" ? "less than" : "at most") + " occupied_thresh " +
                           occupied.Scalar() + (info.mode == "scale" ? " in scale mode" : ""));
  } catch (const YAML::Exception& e) {
    // A structural surprise yaml-cpp reports while we walk the document.
    throw ParseError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "bad YAML: " + e.msg);
  }
  return out;
}

std::string shortest(double x) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(x);
}

}  // namespace

RosMapInfo parseRosMapYaml(const std::string& text, const std::string& sourceName) {
  return parse(text, sourceName).info;
}

int rosCellValue(int grey, bool transparent, const RosMapInfo& info) {
  double g = grey;
  if (info.negate) g = 255.0 - g;
  if (info.mode == "raw") return g >= 255.0 ? -1 : static_cast<int>(g);
  // map_server's own double expressions, so the same pixels land on the same side.
  const double occ = (255.0 - g) / 255.0;
  if (occ > info.occupiedThresh) return 100;
  if (occ < info.freeThresh) return 0;
  if (info.mode == "trinary" || transparent) return -1;
  const double ratio = (occ - info.freeThresh) / (info.occupiedThresh - info.freeThresh);
  return static_cast<int>(1.0 + 98.0 * ratio);
}

Grid readRosMap(const std::string& yamlPath, const RosMapOptions& options, RosMapInfo* info) {
  if (options.lethalThreshold < 1 || options.lethalThreshold > 255)
    throw Error("RosMapOptions::lethalThreshold " + std::to_string(options.lethalThreshold) +
                " must be in 1..255");
  const Parsed parsed =
      parse(io_detail::readWholeFile(yamlPath, io_detail::kMaxYamlFileBytes), yamlPath);
  const RosMapInfo& m = parsed.info;
  if (m.originYaw != 0.0)
    throw ParseError(yamlPath, parsed.originLine,
                     "origin yaw " + shortest(m.originYaw) +
                         " is not supported: hvg plans on axis-aligned grids; rotate the "
                         "image and set the yaw to 0");
  std::filesystem::path image(m.image);
  if (image.is_relative()) image = std::filesystem::path(yamlPath).parent_path() / image;
  const ImagePixels pixels = readImagePixels(image.string());
  Grid grid(pixels.width, pixels.height);
  for (int j = 0; j < pixels.height; ++j)
    for (int x = 0; x < pixels.width; ++x) {
      const size_t i =
          static_cast<size_t>(j) * static_cast<size_t>(pixels.width) + static_cast<size_t>(x);
      const bool transparent = !pixels.alpha.empty() && pixels.alpha[i] == 0;
      const int v = rosCellValue(pixels.grey[i], transparent, m);
      const bool blocked = v < 0 ? !options.unknownIsFree : v >= options.lethalThreshold;
      if (blocked) grid.setBlocked(x, pixels.height - 1 - j, true);
    }
  if (info) *info = m;
  return grid;
}

}  // namespace hvg
