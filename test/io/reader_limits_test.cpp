// The readers' size limits (docs/limits.md): a header promising more than the Grid supports, or
// more data than the file holds, is a ParseError naming the file and the line, raised before
// anything of the header's size is allocated.
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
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

}  // namespace
}  // namespace hvg
