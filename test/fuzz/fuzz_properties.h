// The properties the fuzz targets check, shared with fuzzer_regressions_test.cpp (which replays the
// seed corpus and every input a fuzzer ever crashed on). Each check takes the raw input and returns
// an empty string when the property holds, else what went wrong. See docs/testing.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/length.h"
#include "hvg/geometry/point.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/io/ros_map.h"
#include "hvg/util/error.h"

namespace hvg {
namespace fuzz {

// ---- fuzz_movingai_map: a Grid matching the header, or hvg::ParseError.
inline std::string checkMovingAiMap(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const Grid grid = parseMovingAiMap(in, "fuzz.map");
    // Every cell can be read and the text form has one line per row.
    if (grid.toString().size() !=
        static_cast<size_t>(grid.height()) * (static_cast<size_t>(grid.width()) + 1))
      return "toString() does not have height lines of width characters";
  } catch (const ParseError&) {
  }
  return {};
}

// ---- fuzz_movingai_scen: queries whose fields are in range, or hvg::ParseError; checkScenario
// against a small map (as `hvg scen` does) accepts only queries on free cells.
inline std::string checkMovingAiScen(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<ScenarioQuery> queries;
  try {
    queries = parseScenario(in, "fuzz.scen");
  } catch (const ParseError&) {
    return {};
  }
  for (const ScenarioQuery& q : queries)
    if (q.line <= 0 || q.width < 0 || q.height < 0) return "query with a bad line or size";
  try {
    Grid grid(8, 8);
    grid.setBlocked(3, 3, true);
    checkScenario(queries, grid, "fuzz.scen");
    for (const ScenarioQuery& q : queries)
      if (grid.blocked(q.startX, q.startY) || grid.blocked(q.goalX, q.goalY))
        return "checkScenario accepted a blocked or outside start or goal";
  } catch (const ParseError&) {
  }
  return {};
}

// ---- fuzz_image: a Grid of the image's size, or hvg::ParseError (PNG, PGM, PPM by content).
inline std::string checkImage(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const Grid grid = decodeImageMap(bytes, "fuzz.img");
    if (grid.freeCount() > static_cast<size_t>(grid.width()) * static_cast<size_t>(grid.height()))
      return "more free cells than cells";
  } catch (const ParseError&) {
  }
  return {};
}

// ---- fuzz_ros_map: the text of a map_server YAML file. Either a ParseError, or the fields keep
// the promises of parseRosMapYaml (and rosCellValue answers every grey level).
inline std::string checkRosMap(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  RosMapInfo info;
  try {
    info = parseRosMapYaml(text, "fuzz.yaml");
  } catch (const ParseError&) {
    return {};
  }
  if (!std::isfinite(info.resolution) || !(info.resolution > 0)) return "bad resolution accepted";
  if (!std::isfinite(info.originX) || !std::isfinite(info.originY) ||
      !std::isfinite(info.originYaw))
    return "non-finite origin accepted";
  if (!(info.freeThresh >= 0 && info.freeThresh <= info.occupiedThresh && info.occupiedThresh <= 1))
    return "thresholds out of order accepted";
  if (info.mode != "trinary" && info.mode != "scale" && info.mode != "raw")
    return "unknown mode accepted: " + info.mode;
  for (int grey = 0; grey < 256; ++grey)
    for (const bool transparent : {false, true}) {
      const int v = rosCellValue(grey, transparent, info);
      if (v < -1 || v > 255) return "cell value out of range: " + std::to_string(v);
    }
  return {};
}

// ---- fuzz_engine: a small grid and a polyline decoded from the input (often invalid). The
// encoding (all bytes optional, missing ones read as 0):
//   byte 0, 1   width 1 + b % 12, height 1 + b % 12
//   byte 2      k = b % (W * H / 3 + 1) blocked cells, then k bytes: cell index b % (W * H)
//   next byte   mode: even = lattice walk, odd = free points in quarter-cell units
//   walk        start x, y (b % (W + 1), b % (H + 1)); then one byte a run: direction b & 7
//               (E, NE, N, NW, W, SW, S, SE), length 1 + (b >> 3) % 4 lattice steps
//   points      two bytes a point: x = (b % (4 W + 9)) / 4 - 1, likewise y (may leave the map)

struct EngineInput {
  Grid grid;
  Path path;
  bool lattice = true;  ///< every point is a lattice point
};

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool more() const { return pos_ < size_; }
  unsigned next() { return pos_ < size_ ? data_[pos_++] : 0U; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

inline EngineInput decodeEngineInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  const int w = 1 + static_cast<int>(in.next() % 12);
  const int h = 1 + static_cast<int>(in.next() % 12);
  const unsigned cells = static_cast<unsigned>(w * h);
  std::vector<uint8_t> blocked(cells, 0);
  const unsigned k = in.next() % (cells / 3 + 1);
  for (unsigned i = 0; i < k; ++i) blocked[in.next() % cells] = 1;
  EngineInput out{Grid(w, h, blocked), {}, true};
  const bool walk = in.more() && in.next() % 2 == 0;
  if (walk) {
    static const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static const int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    int x = static_cast<int>(in.next() % static_cast<unsigned>(w + 1));
    int y = static_cast<int>(in.next() % static_cast<unsigned>(h + 1));
    out.path.push_back({static_cast<double>(x), static_cast<double>(y)});
    while (in.more()) {
      const unsigned b = in.next();
      const int steps = 1 + static_cast<int>((b >> 3) % 4);
      x += kDx[b & 7] * steps;
      y += kDy[b & 7] * steps;
      out.path.push_back({static_cast<double>(x), static_cast<double>(y)});
    }
  } else {
    while (in.more()) {
      const double x = static_cast<double>(in.next() % static_cast<unsigned>(4 * w + 9)) / 4 - 1;
      const double y = static_cast<double>(in.next() % static_cast<unsigned>(4 * h + 9)) / 4 - 1;
      out.path.push_back({x, y});
      out.lattice = out.lattice && isLattice(out.path.back());
    }
  }
  return out;
}

/// The grid and the path as text, for a failure message or a regression test.
inline std::string describe(const EngineInput& input) {
  std::string s = input.grid.toString();
  s += "path:";
  for (const Point& p : input.path)
    s += " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
  return s + "\n";
}

/// hvg::Error exactly when validatePath rejects the input; otherwise a valid path with the
/// input's ends, no longer than the input (exact isNotLonger).
inline std::string checkEngine(const uint8_t* data, size_t size) {
  const EngineInput input = decodeEngineInput(data, size);
  HvgOptions options;
  options.threads = 1;
  static HvgEngine engine(options);
  const bool valid = validatePath(input.grid, input.path).valid();
  HvgResult result;
  try {
    result = engine.run(input.grid, input.path);
  } catch (const Error& e) {
    if (valid && !input.path.empty())
      return std::string("hvg::Error on a valid input: ") + e.what() + "\n" + describe(input);
    return {};
  }
  const auto fail = [&](const char* what) { return what + std::string("\n") + describe(input); };
  if (input.path.empty()) return result.path.empty() ? std::string() : fail("non-empty result");
  if (!valid) return fail("an invalid input was accepted");
  if (result.stats.outputRejected) return fail("the engine rejected its own output");
  if (!validatePath(input.grid, result.path).valid()) return fail("invalid output");
  if (result.path.front() != input.path.front() || result.path.back() != input.path.back())
    return fail("output ends differ from the input's");
  if (!isNotLonger(result.path, input.path)) {
    // Exact on lattice inputs; on others isNotLonger may miss a tie (length.h), so accept a
    // difference within rounding there.
    const double out = pathLength(result.path);
    const double in = pathLength(input.path);
    if (input.lattice || out > in + 1e-9 * (1.0 + in)) return fail("output longer than the input");
  }
  return {};
}

/// The body of every LLVMFuzzerTestOneInput: runs check and aborts (a libFuzzer crash, with the
/// input saved) when the property fails.
inline int runTarget(std::string (*check)(const uint8_t*, size_t), const char* target,
                     const uint8_t* data, size_t size) {
  const std::string failure = check(data, size);
  if (!failure.empty()) {
    std::fprintf(stderr, "%s: %s\n", target, failure.c_str());
    std::abort();
  }
  return 0;
}

}  // namespace fuzz
}  // namespace hvg
