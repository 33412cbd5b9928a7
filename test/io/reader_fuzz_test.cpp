// Robustness: thousands of corrupted maps, scenarios and images (bytes flipped, inserted, deleted,
// truncated) must each either load or throw hvg::ParseError naming the file; never another
// exception, a crash or a huge allocation.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void spit(const std::string& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const size_t at = rng() % s.size();
    switch (rng() % 6) {
      case 0:
        s[at] = static_cast<char>(rng());
        break;
      case 1:
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 2:
        s.insert(at, 1, "0123456789 \n\t.@-#x"[rng() % 19]);
        break;
      case 3:
        s.erase(at, 1 + rng() % 8);
        break;
      case 4:
        s.resize(at);
        break;
      default:
        s.insert(at, s.substr(rng() % s.size(), 1 + rng() % 16));
        break;
    }
  }
  return s;
}

struct Outcome {
  int loaded = 0;
  int rejected = 0;
};

/// Runs read(bytes, name) on mutations of original (in memory: the readers of files share the
/// parsers); every failure must be a ParseError naming the source.
void fuzz(const std::string& original, const std::string& file,
          const std::function<void(const std::string&, const std::string&)>& read, int rounds,
          uint64_t seed, Outcome& out) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < rounds; ++i) {
    const std::string bytes = mutate(original, rng);
    try {
      read(bytes, file);
      ++out.loaded;
    } catch (const ParseError& e) {
      ++out.rejected;
      ASSERT_EQ(e.file(), file) << e.what();
      ASSERT_EQ(std::string(e.what()).rfind(file, 0), 0U) << e.what();
    } catch (const std::exception& e) {
      FAIL() << "round " << i << ": not a ParseError: " << e.what();
    }
  }
}

bool writeGreyPng(const std::string& file, int w, int h, int colorType, int depth, bool interlace) {
  FILE* fp = std::fopen(file.c_str(), "wb");
  if (!fp) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const int channels = colorType == PNG_COLOR_TYPE_RGB_ALPHA    ? 4
                       : colorType == PNG_COLOR_TYPE_RGB        ? 3
                       : colorType == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                : 1;
  const size_t rowBytes = (static_cast<size_t>(w) * channels * depth + 7) / 8;
  std::vector<std::vector<png_byte>> rows(static_cast<size_t>(h), std::vector<png_byte>(rowBytes));
  for (int y = 0; y < h; ++y)
    for (size_t k = 0; k < rowBytes; ++k)
      rows[static_cast<size_t>(y)][k] =
          static_cast<png_byte>((k * 37 + static_cast<size_t>(y) * 11) % 256);
  std::vector<png_bytep> ptrs;
  for (auto& r : rows) ptrs.push_back(r.data());
  png_color palette[4] = {{0, 0, 0}, {255, 255, 255}, {90, 90, 90}, {200, 10, 10}};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), depth,
               colorType, interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette, 4);
  png_write_info(png, info);
  png_write_image(png, ptrs.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
  return true;
}

class ReaderFuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hvg_fuzz_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

TEST_F(ReaderFuzz, MovingAiMapsAndScenarios) {
  const Grid g = test::randomGrid(23, 17, 0.3, 1);
  writeMovingAiMap(g, path("orig.map"));
  const std::string map = slurp(path("orig.map"));
  Outcome out;
  fuzz(
      map, "f.map",
      [](const std::string& bytes, const std::string& name) {
        std::istringstream in(bytes);
        parseMovingAiMap(in, name);
      },
      3000, 1, out);
  const std::string scen =
      "version 1\n0\tf.map\t23\t17\t0\t0\t3\t2\t3.82842712\n1\tf.map\t23\t17\t1\t1\t9\t4\t8.5\n";
  fuzz(
      scen, "f.scen",
      [&](const std::string& bytes, const std::string& name) {
        std::istringstream in(bytes);
        checkScenario(parseScenario(in, name), g, name);
      },
      3000, 2, out);
  std::printf("[ info ] %d corrupted maps/scenarios loaded, %d rejected with a ParseError\n",
              out.loaded, out.rejected);
  EXPECT_GT(out.rejected, 1000);
}

TEST_F(ReaderFuzz, Images) {
  Outcome out;
  struct Kind {
    int colorType;
    int depth;
    bool interlace;
  };
  const Kind kinds[] = {{PNG_COLOR_TYPE_GRAY, 8, false},   {PNG_COLOR_TYPE_GRAY, 1, false},
                        {PNG_COLOR_TYPE_GRAY, 16, true},   {PNG_COLOR_TYPE_GRAY_ALPHA, 8, false},
                        {PNG_COLOR_TYPE_RGB, 8, true},     {PNG_COLOR_TYPE_RGB_ALPHA, 16, false},
                        {PNG_COLOR_TYPE_PALETTE, 2, false}};
  uint64_t seed = 10;
  for (const Kind& k : kinds) {
    ASSERT_TRUE(writeGreyPng(path("orig.png"), 13, 9, k.colorType, k.depth, k.interlace));
    fuzz(
        slurp(path("orig.png")), "f.png",
        [](const std::string& bytes, const std::string& name) { decodeImageMap(bytes, name); }, 600,
        seed++, out);
  }
  std::string pgm = "P5\n# c\n13 9\n255\n";
  std::string pgm16 = "P5 13 9 65535\n";
  std::string ppm = "P6\n13 9\n255\n";
  std::string ascii = "P2\n13 9\n255\n";
  for (int i = 0; i < 13 * 9; ++i) {
    pgm += static_cast<char>(i * 7);
    pgm16 += static_cast<char>(i);
    pgm16 += static_cast<char>(i * 3);
    ppm += std::string(3, static_cast<char>(i * 5));
    ascii += std::to_string(i * 2) + (i % 13 == 12 ? "\n" : " ");
  }
  for (const std::string* s : {&pgm, &pgm16, &ppm, &ascii})
    fuzz(
        *s, "f.pnm",
        [](const std::string& bytes, const std::string& name) { decodeImageMap(bytes, name); },
        1000, seed++, out);
  std::printf("[ info ] %d corrupted images loaded, %d rejected with a ParseError\n", out.loaded,
              out.rejected);
  EXPECT_GT(out.rejected, 1000);
}

TEST_F(ReaderFuzz, HugeClaimsAreRejectedBeforeAllocating) {
  // Headers claiming 16384 x 16384 (and larger) over a few bytes of data.
  spit(path("big.pgm"), "P5 16384 16384 255\nabc");
  EXPECT_THROW(readImageMap(path("big.pgm")), ParseError);
  spit(path("big2.pgm"), "P2 16384 16384 255\n1 2 3");
  EXPECT_THROW(readImageMap(path("big2.pgm")), ParseError);
  spit(path("huge.pgm"), "P5 1048576 1048576 255\nabc");
  EXPECT_THROW(readImageMap(path("huge.pgm")), ParseError);
  spit(path("big.map"), "type octile\nheight 1048576\nwidth 1048576\nmap\n...\n");
  EXPECT_THROW(readMovingAiMap(path("big.map")), ParseError);
  // A PNG whose IHDR says 16384 x 16384 but whose data is that of a 13 x 9 image.
  ASSERT_TRUE(writeGreyPng(path("small.png"), 13, 9, PNG_COLOR_TYPE_GRAY, 8, false));
  std::string png = slurp(path("small.png"));
  const unsigned char dims[8] = {0, 0, 0x40, 0, 0, 0, 0x40, 0};
  for (int i = 0; i < 8; ++i) png[static_cast<size_t>(16 + i)] = static_cast<char>(dims[i]);
  uint32_t c = 0xffffffffU;  // recompute the IHDR CRC so that only the size is wrong
  for (size_t i = 12; i < 29; ++i) {
    c ^= static_cast<unsigned char>(png[i]);
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xedb88320U ^ (c >> 1) : c >> 1;
  }
  c ^= 0xffffffffU;
  for (int i = 0; i < 4; ++i)
    png[static_cast<size_t>(29 + i)] = static_cast<char>(c >> (24 - 8 * i));
  spit(path("big.png"), png);
  try {
    readImageMap(path("big.png"));
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot hold 16384 x 16384"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hvg
