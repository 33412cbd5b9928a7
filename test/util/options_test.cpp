// Every option of the public options structs at the ends of its range: accepted there (and the
// call then runs without overflow, checked under UBSan in CI), refused with hvg::Error naming the
// option just beyond, before anything is built (docs/limits.md, "Options").
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "hvg/domain/inflate.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/image.h"
#include "hvg/io/ros_map.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

// A 12 x 8 map with a wall, and a valid lattice path around it.
Grid wallMap() {
  return gridFromRows({"............", "............", "....@@@@....", "....@@@@....",
                       "....@@@@....", "............", "............", "............"});
}
const Path kAround = {{1, 1}, {3, 1}, {3, 7}, {11, 7}};

template <class Make>
std::string errorOf(Make make) {
  try {
    make();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Options, HvgOptionsAtTheEndsOfTheirRanges) {
  const Grid g = wallMap();
  double length = -1;
  for (const unsigned threads : {0U, 1U, HvgOptions::kMaxThreads})
    for (const size_t parallel : {size_t{0}, HvgOptions::kMaxParallelThreshold})
      for (const size_t shadow : {size_t{0}, std::numeric_limits<size_t>::max()}) {
        HvgOptions o;
        o.threads = threads;
        o.parallelThreshold = parallel;
        o.shadowThreshold = shadow;
        const HvgResult r = HvgEngine(o).run(g, kAround);
        if (length < 0) length = r.length;
        EXPECT_EQ(r.length, length) << threads << " " << parallel << " " << shadow;
      }
  for (const unsigned threads : {HvgOptions::kMaxThreads + 1, UINT_MAX}) {
    HvgOptions o;
    o.threads = threads;
    const std::string e = errorOf([&] { HvgEngine engine(o); });
    EXPECT_TRUE(has(e, "HvgOptions::threads " + std::to_string(threads) + " must be in 0..1024"))
        << e;
  }
  for (const size_t parallel :
       {HvgOptions::kMaxParallelThreshold + 1, std::numeric_limits<size_t>::max()}) {
    HvgOptions o;
    o.parallelThreshold = parallel;
    const std::string e = errorOf([&] { HvgEngine engine(o); });
    EXPECT_TRUE(has(e, "HvgOptions::parallelThreshold")) << e;
    EXPECT_TRUE(has(e, "at most 2^60")) << e;
  }
}

TEST(Options, HvgPlusOptionsAtTheEndsOfTheirRanges) {
  const Grid g = wallMap();
  HvgOptions one;
  one.threads = 1;
  const int kMax = HvgPlusOptions::kMaxCells;
  const double best = HvgPlus(one).run(g, kAround).length;  // round the wall's top-left corner
  EXPECT_NEAR(best, 5.0 + std::hypot(7.0, 2.0), 1e-9);
  for (const int corridor : {HvgPlusOptions::kAutoCorridor, 0, 1, kMax})
    for (const int tile : {1, kMax})
      for (const int autoRadius : {1, kMax})
        for (const double dense : {0.0, 1e308, HUGE_VAL}) {
          HvgPlusOptions p;
          p.corridor = corridor;
          p.tile = tile;
          p.autoRadius = autoRadius;
          p.denseGraph = dense;
          const HvgResult r = HvgPlus(one, p).run(g, kAround);
          EXPECT_NEAR(r.length, best, 1e-9) << corridor << " " << tile << " " << autoRadius;
        }
  struct Bad {
    HvgPlusOptions options;
    const char* says;
  };
  auto with = [](int corridor, int tile, int autoRadius, double dense) {
    HvgPlusOptions p;
    p.corridor = corridor;
    p.tile = tile;
    p.autoRadius = autoRadius;
    p.denseGraph = dense;
    return p;
  };
  const Bad bad[] = {{with(-2, 16, 8, 0.8), "corridor"},
                     {with(INT_MIN, 16, 8, 0.8), "corridor"},
                     {with(kMax + 1, 16, 8, 0.8), "corridor"},
                     {with(INT_MAX, 16, 8, 0.8), "corridor"},
                     {with(0, 0, 8, 0.8), "tile"},
                     {with(0, kMax + 1, 8, 0.8), "tile"},
                     {with(0, INT_MAX, 8, 0.8), "tile"},
                     {with(0, 16, 0, 0.8), "autoRadius"},
                     {with(0, 16, INT_MAX, 0.8), "autoRadius"},
                     {with(0, 16, 8, -1e-300), "denseGraph"},
                     {with(0, 16, 8, -HUGE_VAL), "denseGraph"},
                     {with(0, 16, 8, std::nan("")), "denseGraph"}};
  for (const Bad& b : bad) {
    const std::string e = errorOf([&] { HvgPlus plus(one, b.options); });
    EXPECT_TRUE(has(e, std::string("HvgPlusOptions::") + b.says)) << b.says << ": " << e;
  }
}

TEST(Options, ImageAndRosMapOptionsAreCheckedBeforeAnyFileIsRead) {
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8);
  for (const int threshold : {-1, 257, INT_MAX, INT_MIN}) {
    ImageOptions o;
    o.threshold = threshold;
    for (const std::string& e : {errorOf([&] { readImageMap("/nonexistent.png", o); }),
                                 errorOf([&] { decodeImageMap(png, "x.png", o); }),
                                 errorOf([&] { readMap("/nonexistent.png", o); })})
      EXPECT_TRUE(has(e, "ImageOptions::threshold " + std::to_string(threshold))) << e;
  }
  ImageOptions rows;
  rows.rowOrder = static_cast<ImageRowOrder>(2);
  EXPECT_TRUE(has(errorOf([&] { decodeImageMap(png, "x.png", rows); }), "ImageOptions::rowOrder"));
  for (const int threshold : {0, 256}) {  // the ends: all free or all dark
    ImageOptions o;
    o.threshold = threshold;
    const Grid g = decodeImageMap("P2\n2 1\n255\n0 255\n", "x.pgm", o);
    EXPECT_EQ(g.freeCount(), threshold == 0 ? 2U : 0U);
  }
  for (const int lethal : {0, 256, INT_MIN, INT_MAX}) {
    RosMapOptions o;
    o.lethalThreshold = lethal;
    const std::string e = errorOf([&] { readRosMap("/nonexistent.yaml", o); });
    EXPECT_TRUE(has(e, "RosMapOptions::lethalThreshold " + std::to_string(lethal))) << e;
  }
}

TEST(Options, InflateBorderValues) {
  const Grid g(4, 4);
  EXPECT_TRUE(
      has(errorOf([&] { inflateGrid(g, 1.0, static_cast<InflateBorder>(7)); }), "InflateBorder"));
  EXPECT_EQ(inflateGrid(g, 1.0, InflateBorder::kOutsideIgnored).freeCount(), 16U);
}

}  // namespace
}  // namespace hvg
