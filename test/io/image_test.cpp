// Image maps: PNG in every colour type the reader converts (written here with libpng), PGM/PPM/PBM
// written by hand, the threshold and polarity options, and every error case.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

class ImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hvg_image_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string writeBytes(const std::string& name, const std::string& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path(name);
  }
  fs::path dir_;
};

struct PngSpec {
  int width = 0;
  int height = 0;
  int colorType = PNG_COLOR_TYPE_GRAY;
  int bitDepth = 8;
  bool interlace = false;
  std::vector<png_color> palette;
  std::vector<png_byte> paletteAlpha;  // tRNS for palette images
  /// Sample values of row y, packed as libpng expects for the colour type and depth.
  std::function<std::vector<png_byte>(int y)> row;
};

PngSpec makeSpec(int width, int height, int colorType = PNG_COLOR_TYPE_GRAY, int bitDepth = 8,
                 bool interlace = false) {
  PngSpec s;
  s.width = width;
  s.height = height;
  s.colorType = colorType;
  s.bitDepth = bitDepth;
  s.interlace = interlace;
  return s;
}

/// The CRC-32 of a PNG chunk (ISO 3309, bit by bit), to forge headers that pass the checksum.
uint32_t pngCrc(const std::string& bytes, size_t from, size_t to) {
  uint32_t c = 0xffffffffU;
  for (size_t i = from; i < to; ++i) {
    c ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xedb88320U ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffU;
}

/// Writes a PNG with libpng; returns false on a libpng error.
bool writePng(const std::string& file, const PngSpec& spec) {
  FILE* fp = std::fopen(file.c_str(), "wb");
  if (!fp) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<std::vector<png_byte>> rows;
  rows.reserve(static_cast<size_t>(spec.height));
  for (int y = 0; y < spec.height; ++y) rows.push_back(spec.row(y));
  std::vector<png_bytep> pointers;
  pointers.reserve(rows.size());
  for (auto& r : rows) pointers.push_back(r.data());
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(spec.width),
               static_cast<png_uint_32>(spec.height), spec.bitDepth, spec.colorType,
               spec.interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty())
    png_set_PLTE(png, info, spec.palette.data(), static_cast<int>(spec.palette.size()));
  if (!spec.paletteAlpha.empty())
    png_set_tRNS(png, info, spec.paletteAlpha.data(), static_cast<int>(spec.paletteAlpha.size()),
                 nullptr);
  png_write_info(png, info);
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
  return true;
}

// The reference picture for most tests: 5 x 3, rows top to bottom.
const std::vector<std::string> kPicture = {"#..#.", ".##..", "....#"};

bool dark(int x, int y) { return kPicture[static_cast<size_t>(y)][static_cast<size_t>(x)] == '#'; }

void expectPicture(const Grid& g) {
  ASSERT_EQ(g.width(), 5);
  ASSERT_EQ(g.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(g.blocked(x, y), dark(x, y)) << x << "," << y;
}

TEST_F(ImageTest, PngGrey8) {
  PngSpec s = makeSpec(5, 3);
  s.row = [](int y) {
    std::vector<png_byte> r;
    r.reserve(5);
    for (int x = 0; x < 5; ++x) r.push_back(dark(x, y) ? 10 : 240);
    return r;
  };
  ASSERT_TRUE(writePng(path("a.png"), s));
  expectPicture(readImageMap(path("a.png")));
  // Polarity: light is blocked.
  ImageOptions light;
  light.darkIsBlocked = false;
  const Grid g = readImageMap(path("a.png"), light);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(g.blocked(x, y), !dark(x, y));
  // readMap dispatches an image by content.
  expectPicture(readMap(path("a.png")));
}

TEST_F(ImageTest, PngThresholdIsStrict) {
  // Grey 0..4 * 50 in one row: with threshold t, blocked iff grey < t.
  PngSpec s = makeSpec(5, 1);
  s.row = [](int) { return std::vector<png_byte>{0, 50, 100, 150, 200}; };
  ASSERT_TRUE(writePng(path("t.png"), s));
  for (int t : {0, 1, 50, 51, 128, 200, 201, 256}) {
    ImageOptions o;
    o.threshold = t;
    const Grid g = readImageMap(path("t.png"), o);
    for (int x = 0; x < 5; ++x) EXPECT_EQ(g.blocked(x, 0), x * 50 < t) << "t=" << t << " x=" << x;
  }
  ImageOptions bad;
  bad.threshold = 300;
  EXPECT_THROW(readImageMap(path("t.png"), bad), Error);
}

TEST_F(ImageTest, PngGreyLowBitDepths) {
  for (int depth : {1, 2, 4}) {
    PngSpec s = makeSpec(5, 3, PNG_COLOR_TYPE_GRAY, depth);
    s.row = [depth](int y) {
      // Pack 5 samples MSB first: 0 (dark) or max (light).
      const int maxv = (1 << depth) - 1;
      std::vector<png_byte> r((5 * static_cast<size_t>(depth) + 7) / 8, 0);
      for (int x = 0; x < 5; ++x) {
        const int v = dark(x, y) ? 0 : maxv;
        const int bit = x * depth;
        r[static_cast<size_t>(bit / 8)] =
            static_cast<png_byte>(r[static_cast<size_t>(bit / 8)] | (v << (8 - depth - bit % 8)));
      }
      return r;
    };
    ASSERT_TRUE(writePng(path("d.png"), s)) << depth;
    expectPicture(readImageMap(path("d.png")));
  }
}

TEST_F(ImageTest, PngGrey16) {
  PngSpec s = makeSpec(5, 3, PNG_COLOR_TYPE_GRAY, 16);
  s.row = [](int y) {
    std::vector<png_byte> r;
    for (int x = 0; x < 5; ++x) {
      // 0x7f00 scales to 127 (< 128, dark); 0x8100 to 129 (light): the low byte matters little.
      const int v = dark(x, y) ? 0x7f00 : 0x8100;
      r.push_back(static_cast<png_byte>(v >> 8));
      r.push_back(static_cast<png_byte>(v & 0xff));
    }
    return r;
  };
  ASSERT_TRUE(writePng(path("g16.png"), s));
  expectPicture(readImageMap(path("g16.png")));
}

TEST_F(ImageTest, PngGreyAlphaTransparentIsFree) {
  PngSpec s = makeSpec(5, 3, PNG_COLOR_TYPE_GRAY_ALPHA, 8);
  // Everything is black; only the dark picture cells are opaque.
  s.row = [](int y) {
    std::vector<png_byte> r;
    for (int x = 0; x < 5; ++x) {
      r.push_back(0);
      r.push_back(dark(x, y) ? 255 : 20);
    }
    return r;
  };
  ASSERT_TRUE(writePng(path("ga.png"), s));
  expectPicture(readImageMap(path("ga.png")));
  ImageOptions opaque;
  opaque.transparentIsFree = false;
  EXPECT_EQ(readImageMap(path("ga.png"), opaque).freeCount(), 0U);
}

TEST_F(ImageTest, PngRgbAndRgbaUseLuma) {
  // Pure green (luma 150) is light, pure blue (luma 29) and red (luma 76) are dark.
  PngSpec s = makeSpec(5, 3, PNG_COLOR_TYPE_RGB, 8);
  s.row = [](int y) {
    std::vector<png_byte> r;
    for (int x = 0; x < 5; ++x) {
      if (dark(x, y)) {
        r.insert(r.end(), {static_cast<png_byte>(x % 2 ? 255 : 0), 0,
                           static_cast<png_byte>(x % 2 ? 0 : 255)});
      } else {
        r.insert(r.end(), {0, 255, 0});
      }
    }
    return r;
  };
  ASSERT_TRUE(writePng(path("rgb.png"), s));
  expectPicture(readImageMap(path("rgb.png")));

  PngSpec a = makeSpec(5, 3, PNG_COLOR_TYPE_RGB_ALPHA, 16);
  a.row = [](int y) {
    std::vector<png_byte> r;
    for (int x = 0; x < 5; ++x) {
      const png_byte v = dark(x, y) ? 0x10 : 0xf0;
      for (int c = 0; c < 3; ++c) r.insert(r.end(), {v, 0});
      r.insert(r.end(), {0xff, 0xff});
    }
    return r;
  };
  ASSERT_TRUE(writePng(path("rgba16.png"), a));
  expectPicture(readImageMap(path("rgba16.png")));
}

TEST_F(ImageTest, PngPaletteWithTransparency) {
  PngSpec s = makeSpec(5, 3, PNG_COLOR_TYPE_PALETTE, 8);
  s.palette = {{0, 0, 0}, {255, 255, 255}, {0, 0, 0}};
  s.paletteAlpha = {255, 255, 0};  // index 2: transparent black
  s.row = [](int y) {
    std::vector<png_byte> r;
    r.reserve(5);
    for (int x = 0; x < 5; ++x) r.push_back(dark(x, y) ? 0 : (x % 2 ? 1 : 2));
    return r;
  };
  ASSERT_TRUE(writePng(path("pal.png"), s));
  expectPicture(readImageMap(path("pal.png")));
  ImageOptions opaque;
  opaque.transparentIsFree = false;
  const Grid g = readImageMap(path("pal.png"), opaque);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(g.blocked(x, y), dark(x, y) || x % 2 == 0);
}

TEST_F(ImageTest, PngInterlacedAndLarge) {
  // A 300 x 7 Adam7 image with a diagonal pattern (sizes not multiples of 8 or 64).
  PngSpec s = makeSpec(300, 7, PNG_COLOR_TYPE_GRAY, 8, true);
  s.row = [](int y) {
    std::vector<png_byte> r;
    r.reserve(300);
    for (int x = 0; x < 300; ++x) r.push_back((x + 2 * y) % 7 == 0 ? 0 : 255);
    return r;
  };
  ASSERT_TRUE(writePng(path("i.png"), s));
  const Grid g = readImageMap(path("i.png"));
  ASSERT_EQ(g.width(), 300);
  ASSERT_EQ(g.height(), 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 300; ++x) ASSERT_EQ(g.blocked(x, y), (x + 2 * y) % 7 == 0);
}

std::string pictureAsciiPgm(int maxval) {
  std::string s = "P2\n# a comment\n5 # width\n3\n" + std::to_string(maxval) + "\n";
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) s += std::to_string(dark(x, y) ? 0 : maxval) + " ";
    s += "\n";
  }
  return s;
}

TEST_F(ImageTest, PgmAsciiAndBinary) {
  expectPicture(readImageMap(writeBytes("a.pgm", pictureAsciiPgm(255))));
  expectPicture(readImageMap(writeBytes("b.pgm", pictureAsciiPgm(65535))));
  expectPicture(readImageMap(writeBytes("c.pgm", pictureAsciiPgm(1))));
  std::string bin = "P5 5 3\n#c\n255\n";
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) bin += static_cast<char>(dark(x, y) ? 3 : 250);
  expectPicture(readImageMap(writeBytes("d.pgm", bin)));
  std::string bin16 = "P5\n5 3\n1000\n";
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const int v = dark(x, y) ? 400 : 600;  // 400/1000 -> 102 (dark), 600/1000 -> 153
      bin16 += static_cast<char>(v >> 8);
      bin16 += static_cast<char>(v & 0xff);
    }
  expectPicture(readImageMap(writeBytes("e.pgm", bin16)));
}

TEST_F(ImageTest, PpmAsciiAndBinary) {
  std::string a = "P3\n5 3\n255\n";
  std::string b = "P6\n5 3\n255\n";
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const int r = dark(x, y) ? 255 : 0;  // red is dark (76), green light (150)
      const int g = dark(x, y) ? 0 : 255;
      a += std::to_string(r) + " " + std::to_string(g) + " 0\n";
      b += static_cast<char>(r);
      b += static_cast<char>(g);
      b += static_cast<char>(0);
    }
  expectPicture(readImageMap(writeBytes("a.ppm", a)));
  expectPicture(readImageMap(writeBytes("b.ppm", b)));
  // The extension does not matter: the content does.
  expectPicture(readMap(writeBytes("picture.bin", b)));
}

TEST_F(ImageTest, PbmAsciiAndBinary) {
  std::string a = "P1\n5 3\n";
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) a += dark(x, y) ? '1' : '0';  // digits without separators
    a += '\n';
  }
  expectPicture(readImageMap(writeBytes("a.pbm", a)));
  std::string b = "P4\n5 3\n";
  for (int y = 0; y < 3; ++y) {
    int byte = 0;
    for (int x = 0; x < 5; ++x) byte |= (dark(x, y) ? 1 : 0) << (7 - x);
    b += static_cast<char>(byte);
  }
  expectPicture(readImageMap(writeBytes("b.pbm", b)));
}

TEST_F(ImageTest, ReadMapDispatchesMovingAi) {
  const Grid g = gridFromRows({"..@", "@.."});
  writeMovingAiMap(g, path("m.map"));
  EXPECT_EQ(readMap(path("m.map")).toString(), g.toString());
  // A MovingAI map with another extension is recognised by its header.
  fs::copy_file(path("m.map"), path("m.txt"));
  EXPECT_EQ(readMap(path("m.txt")).toString(), g.toString());
}

/// Expects readImageMap to throw a ParseError for file whose message contains every needle.
void expectParseError(const std::string& file, const std::vector<std::string>& needles,
                      int line = -1) {
  try {
    readImageMap(file);
    ADD_FAILURE() << "no exception for " << file;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file);
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    for (const std::string& n : needles) EXPECT_NE(what.find(n), std::string::npos) << what;
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << what;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for " << file << ": " << e.what();
  }
}

TEST_F(ImageTest, ErrorCannotOpen) {
  expectParseError(path("missing.png"), {"cannot open"}, 0);
  expectParseError(dir_.string(), {"cannot open", "directory"}, 0);
  // readMap of a missing .map goes to the MovingAI reader, with the same kind of error.
  EXPECT_THROW(readMap(path("missing.map")), ParseError);
  EXPECT_THROW(readMap(path("missing.png")), ParseError);
}

TEST_F(ImageTest, ErrorNotAnImage) {
  // What the file is not, never its bytes.
  expectParseError(writeBytes("x.png", "GIF89a......"),
                   {"not an image", "neither a PNG signature nor a netpbm magic number"}, 0);
  try {
    readImageMap(writeBytes("y.png", "GIF89a......"));
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()).find("47 49 46"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("GIF"), std::string::npos) << e.what();
  }
  expectParseError(writeBytes("e.png", ""), {"not an image", "empty"}, 0);
  expectParseError(writeBytes("p7.pgm", "P7\n1 1\n255\n"), {"not an image"}, 0);
}

TEST_F(ImageTest, ErrorTruncatedPng) {
  PngSpec s = makeSpec(40, 40);
  s.row = [](int y) { return std::vector<png_byte>(40, static_cast<png_byte>(y * 5)); };
  ASSERT_TRUE(writePng(path("full.png"), s));
  std::ifstream in(path("full.png"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Cut inside the header chunk, then inside the image data.
  expectParseError(writeBytes("cut1.png", bytes.substr(0, 20)), {"PNG header", "truncated"}, 0);
  expectParseError(writeBytes("cut2.png", bytes.substr(0, bytes.size() - 30)), {"PNG pixel data"},
                   0);
  // Corrupt the IHDR checksum.
  std::string bad = bytes;
  bad[29] = static_cast<char>(bad[29] ^ 0x55);
  expectParseError(writeBytes("crc.png", bad), {"PNG header"}, 0);
}

TEST_F(ImageTest, ErrorZeroSize) {
  expectParseError(writeBytes("z.pgm", "P2\n0 3\n255\n"), {"zero size", "0 x 3"}, 2);
  expectParseError(writeBytes("z.ppm", "P6\n4 0\n255\n"), {"zero size"});
  // A PNG claiming width 0 (libpng refuses it in IHDR).
  PngSpec s = makeSpec(1, 1);
  s.row = [](int) { return std::vector<png_byte>{0}; };
  ASSERT_TRUE(writePng(path("one.png"), s));
  std::ifstream in(path("one.png"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (int i = 16; i < 20; ++i) bytes[static_cast<size_t>(i)] = 0;  // IHDR width
  const uint32_t crc = pngCrc(bytes, 12, 29);                       // type + IHDR data
  for (int i = 0; i < 4; ++i)
    bytes[29 + static_cast<size_t>(i)] = static_cast<char>(crc >> (24 - 8 * i));
  expectParseError(writeBytes("w0.png", bytes), {"PNG header", "width"}, 0);
}

TEST_F(ImageTest, ErrorBadHeaderFieldIsNamed) {
  expectParseError(writeBytes("w.pgm", "P2\nfive 3\n255\n"), {"'width'", "five"}, 2);
  expectParseError(writeBytes("h.pgm", "P5\n5\n# c\nx\n255\n"), {"'height'"}, 4);
  expectParseError(writeBytes("m.pgm", "P5\n5 3\n70000\n"), {"'maxval'", "70000"}, 3);
  expectParseError(writeBytes("m0.pgm", "P5\n5 3\n0\n"), {"'maxval'"}, 3);
  expectParseError(writeBytes("t.pgm", "P2\n5 3\n"), {"truncated header", "'maxval'"});
  expectParseError(writeBytes("t.ppm", "P6\n5 3\n255"), {"truncated", "no pixel data"});
}

TEST_F(ImageTest, ErrorTruncatedOrBadPixels) {
  expectParseError(writeBytes("a.pgm", "P2\n2 2\n255\n1 2\n3\n"),
                   {"truncated pixel data", "pixel (1, 1)"}, 6);
  expectParseError(writeBytes("b.pgm", "P2\n2 2\n10\n1 2\n3 11\n"),
                   {"bad sample '11'", "pixel (1, 1)", "0..10"}, 5);
  expectParseError(writeBytes("c.ppm", "P3\n1 1\n255\n1 2 x\n"), {"bad sample 'x'"}, 4);
  expectParseError(writeBytes("d.pgm", std::string("P5\n3 3\n255\n") + "abcdefgh"),
                   {"truncated pixel data", "expected 9 bytes, found 8"});
  expectParseError(writeBytes("e.ppm", std::string("P6\n2 1\n65535\n") + "abcdefghijk"),
                   {"truncated pixel data", "expected 12 bytes, found 11"});
  expectParseError(writeBytes("f.pgm", std::string("P5\n1 1\n300\n") + std::string("\x02\x00", 2)),
                   {"sample 512", "pixel (0, 0)", "maxval 300"});
  expectParseError(writeBytes("g.pbm", "P1\n2 2\n1 0 2 1\n"), {"bad sample '2'"}, 3);
}

}  // namespace
}  // namespace hvg
