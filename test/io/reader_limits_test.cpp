// The readers' size limits (docs/limits.md): a header promising more than the Grid supports, or
// more data than the file holds, is a ParseError naming the file and the line, raised before
// anything of the header's size is allocated; a file larger than the readers' cap is refused
// before it is read (a pipe or device once the cap is read).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../src/io/read_file.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/io/read_map.h"
#include "hvg/io/ros_map.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

std::string mapError(const std::string& text) {
  std::istringstream in(text);
  try {
    parseMovingAiMap(in, "big.map");
  } catch (const ParseError& e) {
    return e.what();
  }
  return {};
}

std::string imageError(const std::string& bytes) {
  try {
    decodeImageMap(bytes, "big.img");
  } catch (const ParseError& e) {
    return e.what();
  }
  return {};
}

TEST(ReaderLimits, MapHeadersBeyondTheGridLimits) {
  EXPECT_EQ(mapError("type octile\nheight 65536\nwidth 65536\nmap\n"),
            "big.map:3: map 65536 x 65536 has 4294967296 cells, more than the 2^31 "
            "(2147483648) supported");
  EXPECT_EQ(mapError("type octile\nwidth 2000000\nheight 2\nmap\n"),
            "big.map:2: width 2000000 is larger than the maximum 1048576");
  // Within the limits but with no rows: refused before a grid of the header's size exists.
  EXPECT_EQ(mapError("type octile\nheight 40000\nwidth 40000\nmap\n"),
            "big.map:5: truncated map: expected 40000 rows (height), found 0 (rows start on "
            "line 5)");
}

TEST(ReaderLimits, ImageHeadersBeyondTheLimits) {
  // 2^20 x 2^20 binary PGM: too many pixels for the decoder (2^28 at most).
  const std::string pgm = imageError("P5\n1048576 1048576\n255\n");
  EXPECT_NE(pgm.find("big.img:"), std::string::npos) << pgm;
  EXPECT_NE(pgm.find("1048576 x 1048576 is larger than the supported"), std::string::npos) << pgm;
  // Within the limits, but the file is far shorter than the pixels it promises.
  const std::string shortPgm = imageError("P5\n16384 16384\n255\n\x01\x02");
  EXPECT_NE(shortPgm.find("big.img"), std::string::npos) << shortPgm;
  EXPECT_EQ(imageError("P5\n2 1\n255\n\x01\x02"), "");
}

uint32_t crc32(const std::string& bytes) {
  uint32_t c = 0xffffffffU;
  for (const char ch : bytes) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320U & (0U - (c & 1U)));
  }
  return ~c;
}

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

TEST(ReaderLimits, PngHeaderBeyondTheLimits) {
  // A well-formed PNG header (correct CRC) 2^20 + 1 pixels wide: refused from the IHDR chunk,
  // before any row buffer exists.
  const std::string ihdr = "IHDR" + be32((1U << 20) + 1) + be32(1) + std::string("\x08\0\0\0\0", 5);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc32(ihdr));
  const std::string e = imageError(png);
  EXPECT_EQ(e.rfind("big.img", 0), 0U) << e;
  EXPECT_NE(e.find("width"), std::string::npos) << e;
}

// ---- The one whole-file reader: a cap on the size, the same cap for pipes and devices, and no
// file bytes in an error.

class ReaderCaps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("hvg_reader_caps_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A sparse file of `size` bytes (no disk blocks): zeros, after `start`.
  std::string sparseFile(const std::string& name, uint64_t size, const std::string& start = {}) {
    std::string path = (dir_ / name).string();
    {
      std::ofstream out(path, std::ios::binary);
      out << start;
    }
    EXPECT_EQ(truncate(path.c_str(), static_cast<off_t>(size)), 0) << path;
    return path;
  }
  std::string textFile(const std::string& name, const std::string& text) {
    std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    return path;
  }

  std::filesystem::path dir_;
};

template <class Read>
std::string parseErrorOf(Read read) {
  try {
    read();
  } catch (const ParseError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ParseError: ") + e.what();
  }
  return "no error";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

constexpr uint64_t kCap = (uint64_t{1} << 31) + (uint64_t{1} << 23);  // 2155872256

TEST_F(ReaderCaps, FilesLargerThanTheCapAreRefusedBeforeReading) {
  // One byte over the cap: refused from the file's size, nothing read or allocated.
  const std::string map = sparseFile("big.map", kCap + 1, "type octile\n");
  const std::string scen = sparseFile("big.map.scen", kCap + 1, "version 1\n");
  const std::string png = sparseFile("big.png", kCap + 1, "\x89PNG\r\n\x1a\n");
  const std::string pgm = sparseFile("big.pgm", kCap + 1, "P5\n16384 16384\n65535\n");
  const std::string other = sparseFile("big.bin", kCap + 1, "type octile\n");
  const std::string over = "file of 2155872257 bytes is larger than 2155872256 bytes";
  for (const std::string& e :
       {parseErrorOf([&] { readMovingAiMap(map); }), parseErrorOf([&] { readScenario(scen); }),
        parseErrorOf([&] { readImageMap(png); }), parseErrorOf([&] { readImagePixels(pgm); }),
        parseErrorOf([&] { readMap(map); }), parseErrorOf([&] { readMap(png); }),
        parseErrorOf([&] { readMap(other); })}) {
    EXPECT_TRUE(has(e, over)) << e;
    EXPECT_TRUE(has(e, "refused before reading it")) << e;
    EXPECT_TRUE(has(e, dir_.string())) << e;  // the file is named
  }
  // A map_server YAML is a dozen lines: its cap is 1 MiB.
  const std::string yaml = textFile("big.yaml", std::string((1 << 20) + 1, '#'));
  const std::string e = parseErrorOf([&] { readRosMap(yaml); });
  EXPECT_TRUE(has(e, "big.yaml: file of 1048577 bytes is larger than 1048576 bytes")) << e;
  // At the cap a regular file is read (here: a short map is refused by its parser instead).
  const std::string small = textFile("small.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
  EXPECT_EQ(readMovingAiMap(small).width(), 1);
}

TEST_F(ReaderCaps, DevicesAndPipesAreReadThroughTheSameCap) {
  // /dev/zero never ends: each reader stops at its first block, whose start its parser refuses.
  EXPECT_TRUE(has(parseErrorOf([] { readMap("/dev/zero"); }), "/dev/zero: not an image"));
  EXPECT_TRUE(has(parseErrorOf([] { readImageMap("/dev/zero"); }), "not an image"));
  EXPECT_TRUE(has(parseErrorOf([] { readMovingAiMap("/dev/zero"); }), "expected 'type octile'"));
  EXPECT_TRUE(has(parseErrorOf([] { readScenario("/dev/zero"); }), "expected a scenario header"));
  // A device whose start a parser could accept is read until the cap.
  const std::string e =
      parseErrorOf([] { io_detail::readWholeFile("/dev/zero", uint64_t{1} << 20); });
  EXPECT_TRUE(has(e, "/dev/zero: more than 1048576 bytes")) << e;
  EXPECT_TRUE(has(e, "pipe or device")) << e;
  // A pipe shorter than the cap is read whole.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const std::string text = "type octile\nheight 1\nwidth 2\nmap\n.@\n";
  ASSERT_EQ(write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fds[1]);
  const Grid g = readMap("/proc/self/fd/" + std::to_string(fds[0]));
  close(fds[0]);
  EXPECT_EQ(g.toString(), gridFromRows({".@"}).toString());
}

TEST_F(ReaderCaps, AnUndecodableYamlImageIsNamedNotShown) {
  // The image a map.yaml names may be any file: the error says what it is not, never its bytes.
  const std::string secret = textFile("passwd", "root:x:0:0:root:/root:/bin/bash\n");
  const std::string yaml = textFile("map.yaml",
                                    "image: passwd\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string e = parseErrorOf([&] { readRosMap(yaml); });
  EXPECT_TRUE(has(e, secret + ": not an image")) << e;
  EXPECT_TRUE(has(e, "neither a PNG signature nor a netpbm magic number")) << e;
  EXPECT_FALSE(has(e, "root:x")) << e;
  EXPECT_FALSE(has(e, "72 6f 6f 74")) << e;  // "root" in hex
  // An image that never ends is refused at once, not read until memory runs out.
  const std::string zero = textFile("zero.yaml",
                                    "image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_TRUE(has(parseErrorOf([&] { readRosMap(zero); }), "/dev/zero: not an image"));
  EXPECT_TRUE(has(parseErrorOf([&] { readMap(zero); }), "/dev/zero: not an image"));
}

TEST_F(ReaderCaps, StreamsHaveTheSameCap) {
  std::istringstream in(std::string((1 << 20) + 1, 'x'));
  const std::string e =
      parseErrorOf([&] { io_detail::readWholeStream(in, "stream", uint64_t{1} << 20); });
  EXPECT_TRUE(has(e, "stream: more than 1048576 bytes")) << e;
}

}  // namespace
}  // namespace hvg
