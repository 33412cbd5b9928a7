// ROS map_server maps: a map.yaml + PGM written here, with known pixels landing on known cells
// (lower-left pixel = cell (0, 0), y up), map_server's thresholds, negate, the trinary unknowns
// both ways, scale and raw modes, the image row order of plain images, and one test per bad-YAML
// error (each names the file, the line and the key).
#include "hvg/io/ros_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/util/error.h"

namespace fs = std::filesystem;

namespace {

class RosMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hvg_ros_map_test_" + std::to_string(getpid()));
    fs::create_directories(dir_ / "maps");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  // A binary PGM, rows top first.
  std::string writePgm(const std::string& name, int w, int h, const std::vector<int>& grey) const {
    std::string bytes = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (const int g : grey) bytes += static_cast<char>(g);
    return write(name, bytes);
  }
  static std::string yaml(const std::string& image, const std::string& extra = "",
                          const std::string& origin = "[-2.0, 1.5, 0.0]") {
    return "image: " + image + "\nresolution: 0.05\norigin: " + origin +
           "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
  }

  fs::path dir_;
};

// 4 x 3 image, top row first: 0 is black (occupied), 254 white (free), 205 map_saver's unknown.
const std::vector<int> kPixels = {
    0,   254, 254, 205,  // top row: image row 0 -> grid y = 2
    254, 254, 0,   254,  // grid y = 1
    254, 205, 254, 0,    // bottom row -> grid y = 0
};

TEST_F(RosMapTest, LowerLeftPixelIsCellZeroAndYGoesUp) {
  writePgm("maps/room.pgm", 4, 3, kPixels);
  const std::string file = write("maps/room.yaml", yaml("room.pgm"));
  hvg::RosMapInfo info;
  const hvg::Grid g = hvg::readRosMap(file, {}, &info);
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 3);
  EXPECT_EQ(info.image, "room.pgm");
  EXPECT_EQ(info.resolution, 0.05);
  EXPECT_EQ(info.originX, -2.0);
  EXPECT_EQ(info.originY, 1.5);
  EXPECT_EQ(info.mode, "trinary");
  // Image (col, row) lands on cell (col, 2 - row).
  EXPECT_TRUE(g.blocked(0, 2));   // black, top-left
  EXPECT_TRUE(g.blocked(2, 1));   // black
  EXPECT_TRUE(g.blocked(3, 0));   // black, bottom-right
  EXPECT_TRUE(g.blocked(3, 2));   // unknown (205): blocked by default
  EXPECT_TRUE(g.blocked(1, 0));   // unknown
  EXPECT_FALSE(g.blocked(0, 0));  // white, bottom-left
  EXPECT_FALSE(g.blocked(1, 2));
  EXPECT_EQ(g.freeCount(), 7u);
  // readMap dispatches .yaml (and .yml).
  EXPECT_EQ(hvg::readMap(file).toString(), g.toString());
  const std::string yml = write("maps/room.yml", yaml("room.pgm"));
  EXPECT_EQ(hvg::readMap(yml).toString(), g.toString());
}

TEST_F(RosMapTest, UnknownCellsCanBeFree) {
  writePgm("maps/room.pgm", 4, 3, kPixels);
  const std::string file = write("maps/room.yaml", yaml("room.pgm"));
  hvg::RosMapOptions options;
  options.unknownIsFree = true;
  const hvg::Grid g = hvg::readRosMap(file, options);
  EXPECT_FALSE(g.blocked(3, 2));
  EXPECT_FALSE(g.blocked(1, 0));
  EXPECT_TRUE(g.blocked(0, 2));
  EXPECT_EQ(g.freeCount(), 9u);
}

TEST_F(RosMapTest, NegateMakesWhiteOccupied) {
  writePgm("maps/room.pgm", 4, 3, kPixels);
  const std::string file = write("maps/neg.yaml",
                                 "image: room.pgm\nresolution: 0.05\n"
                                 "origin: [0, 0, 0]\nnegate: 1\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const hvg::Grid g = hvg::readRosMap(file);
  // Negated: 0 -> 255 (free), 254 -> 1 (occupied), 205 -> 50 (occ 0.80: occupied).
  EXPECT_FALSE(g.blocked(0, 2));
  EXPECT_TRUE(g.blocked(1, 2));
  EXPECT_TRUE(g.blocked(3, 2));
  EXPECT_EQ(g.freeCount(), 3u);
}

TEST_F(RosMapTest, ThresholdsAreStrictOnOccupancyProbability) {
  hvg::RosMapInfo info;
  info.occupiedThresh = 0.65;
  info.freeThresh = 0.196;
  info.mode = "trinary";
  // p = (255 - g) / 255.
  EXPECT_EQ(hvg::rosCellValue(0, false, info), 100);
  EXPECT_EQ(hvg::rosCellValue(89, false, info), 100);  // p = 0.651
  EXPECT_EQ(hvg::rosCellValue(90, false, info), -1);   // p = 0.647
  EXPECT_EQ(hvg::rosCellValue(205, false, info), -1);  // p = 0.19608 > 0.196
  EXPECT_EQ(hvg::rosCellValue(206, false, info), 0);   // p = 0.19216
  EXPECT_EQ(hvg::rosCellValue(255, false, info), 0);
  // A threshold hit exactly is neither occupied nor free: p = 0.2 for g = 204.
  info.freeThresh = 0.2;
  EXPECT_EQ(hvg::rosCellValue(204, false, info), -1);
  info.freeThresh = 0.196;
  // Scale: between the thresholds, 1 + 98 (p - free) / (occ - free), truncated.
  info.mode = "scale";
  EXPECT_EQ(hvg::rosCellValue(127, false, info), 67);  // p = 0.50196: 1 + 98 * 0.67392
  EXPECT_EQ(hvg::rosCellValue(205, false, info), 1);
  EXPECT_EQ(hvg::rosCellValue(127, true, info), -1);  // transparent
  EXPECT_EQ(hvg::rosCellValue(0, false, info), 100);
  // Raw: the grey level itself, 255 unknown; negate first.
  info.mode = "raw";
  EXPECT_EQ(hvg::rosCellValue(42, false, info), 42);
  EXPECT_EQ(hvg::rosCellValue(255, false, info), -1);
  info.negate = true;
  EXPECT_EQ(hvg::rosCellValue(0, false, info), -1);
  EXPECT_EQ(hvg::rosCellValue(155, false, info), 100);
}

TEST_F(RosMapTest, ScaleAndRawModesWithTheLethalThreshold) {
  writePgm("maps/s.pgm", 3, 1, {127, 205, 0});
  const std::string scale = write("maps/s.yaml", yaml("s.pgm", "mode: scale\n"));
  EXPECT_EQ(hvg::readRosMap(scale).toString(), "..@\n");  // 67 and 1 are below 100
  hvg::RosMapOptions lethal50;
  lethal50.lethalThreshold = 50;
  EXPECT_EQ(hvg::readRosMap(scale, lethal50).toString(), "@.@\n");
  writePgm("maps/r.pgm", 4, 1, {0, 99, 100, 255});
  const std::string raw = write("maps/r.yaml", yaml("r.pgm", "mode: raw\n"));
  EXPECT_EQ(hvg::readRosMap(raw).toString(), "..@@\n");  // 100 lethal, 255 unknown
  hvg::RosMapOptions unknownFree;
  unknownFree.unknownIsFree = true;
  EXPECT_EQ(hvg::readRosMap(raw, unknownFree).toString(), "..@.\n");
  hvg::RosMapOptions bad;
  bad.lethalThreshold = 0;
  EXPECT_THROW(hvg::readRosMap(raw, bad), hvg::Error);
}

TEST_F(RosMapTest, ImagePathIsRelativeToTheYamlFolderOrAbsolute) {
  const std::string pgm = writePgm("maps/room.pgm", 4, 3, kPixels);
  fs::create_directories(dir_ / "elsewhere");
  const std::string rel = write("elsewhere/up.yaml", yaml("../maps/room.pgm"));
  const std::string abs = write("elsewhere/abs.yaml", yaml(pgm));
  EXPECT_EQ(hvg::readRosMap(rel).freeCount(), 7u);
  EXPECT_EQ(hvg::readRosMap(abs).freeCount(), 7u);
  const std::string missing = write("elsewhere/missing.yaml", yaml("nope.pgm"));
  try {
    hvg::readRosMap(missing);
    FAIL() << "no error for a missing image";
  } catch (const hvg::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.pgm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hvg::readRosMap((dir_ / "none.yaml").string()), hvg::ParseError);
}

TEST_F(RosMapTest, YawIsRefusedNamingTheOriginLine) {
  writePgm("maps/room.pgm", 4, 3, kPixels);
  const std::string file = write("maps/yaw.yaml", yaml("room.pgm", "", "[1.0, 2.0, 0.5]"));
  // parseRosMapYaml reads it ...
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(hvg::parseRosMapYaml(text, file).originYaw, 0.5);
  // ... readRosMap refuses it.
  try {
    hvg::readRosMap(file);
    FAIL() << "no error for a rotated map";
  } catch (const hvg::ParseError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("yaw"), std::string::npos) << e.what();
  }
}

struct BadYaml {
  const char* what;
  std::string text;
  int line;                        // expected ParseError::line()
  std::vector<const char*> words;  // each must appear in the message
};

TEST(RosMapYaml, EveryBadInputNamesTheFileTheLineAndTheKey) {
  const std::string ok =
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const auto without = [&](const std::string& key) {
    std::string out;
    size_t pos = 0;
    while (pos < ok.size()) {
      const size_t end = ok.find('\n', pos);
      const std::string line = ok.substr(pos, end - pos + 1);
      if (line.rfind(key + ":", 0) != 0) out += line;
      pos = end + 1;
    }
    return out;
  };
  const auto with = [&](const std::string& key, const std::string& value) {
    std::string out = without(key);
    return out + key + ": " + value + "\n";  // on line 6
  };
  const std::vector<BadYaml> cases = {
      {"empty", "", 0, {"mapping"}},
      {"a list", "- 1\n- 2\n", 1, {"mapping"}},
      {"a scalar", "hello\n", 1, {"mapping"}},
      {"syntax", "image: [a, b\nresolution: 1\n", 2, {"bad YAML"}},
      {"tab syntax", "image: a\n\tresolution: 1\n", 2, {"bad YAML"}},
      {"no image", without("image"), 0, {"missing key 'image'"}},
      {"no resolution", without("resolution"), 0, {"missing key 'resolution'"}},
      {"no origin", without("origin"), 0, {"missing key 'origin'"}},
      {"no negate", without("negate"), 0, {"missing key 'negate'"}},
      {"no occupied", without("occupied_thresh"), 0, {"missing key 'occupied_thresh'"}},
      {"no free", without("free_thresh"), 0, {"missing key 'free_thresh'"}},
      {"null image", with("image", ""), 6, {"'image' has no value"}},
      {"list image", with("image", "[a]"), 6, {"image:", "a list"}},
      {"text resolution", with("resolution", "fine"), 6, {"resolution:", "'fine'"}},
      {"zero resolution", with("resolution", "0"), 6, {"resolution:", "positive", "'0'"}},
      {"negative resolution", with("resolution", "-0.05"), 6, {"resolution:", "'-0.05'"}},
      {"nan resolution", with("resolution", ".nan"), 6, {"resolution:", "'.nan'"}},
      {"inf resolution", with("resolution", ".inf"), 6, {"resolution:", "'.inf'"}},
      {"short origin", with("origin", "[1, 2]"), 6, {"origin:", "three numbers"}},
      {"scalar origin", with("origin", "3"), 6, {"origin:", "three numbers"}},
      {"text in origin", with("origin", "[1, x, 0]"), 6, {"origin y:", "'x'"}},
      {"inf in origin", with("origin", "[1, 2, -.inf]"), 6, {"origin yaw:", "'-.inf'"}},
      {"bad negate", with("negate", "2"), 6, {"negate:", "'2'"}},
      {"list negate", with("negate", "[0]"), 6, {"negate:", "a list"}},
      {"text occupied", with("occupied_thresh", "high"), 6, {"occupied_thresh:", "'high'"}},
      {"occupied > 1", with("occupied_thresh", "1.5"), 6, {"occupied_thresh:", "[0, 1]"}},
      {"free < 0", with("free_thresh", "-0.1"), 6, {"free_thresh:", "[0, 1]"}},
      {"free > occupied", with("free_thresh", "0.7"), 6, {"free_thresh 0.7", "occupied_thresh"}},
      {"bad mode", ok + "mode: binary\n", 7, {"mode:", "trinary, scale or raw", "'binary'"}},
      {"list mode", ok + "mode: [raw]\n", 7, {"mode:", "a list"}},
      {"scale, equal thresholds",
       with("free_thresh", "0.65") + "mode: scale\n",
       6,
       {"free_thresh", "less than", "scale"}},
  };
  for (const BadYaml& c : cases) {
    try {
      hvg::parseRosMapYaml(c.text, "maps/bad.yaml");
      ADD_FAILURE() << c.what << ": no error for\n" << c.text;
    } catch (const hvg::ParseError& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.file(), "maps/bad.yaml") << c.what;
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << m;
      EXPECT_EQ(m.rfind("maps/bad.yaml", 0), 0u) << c.what << ": " << m;
      for (const char* word : c.words)
        EXPECT_NE(m.find(word), std::string::npos) << c.what << ": '" << word << "' not in " << m;
    }
  }
  // The good text parses, with the optional mode and ignored extra keys.
  const hvg::RosMapInfo info =
      hvg::parseRosMapYaml(ok + "mode: scale\nextra: [1, 2]\n", "maps/ok.yaml");
  EXPECT_EQ(info.mode, "scale");
  EXPECT_EQ(info.freeThresh, 0.196);
  EXPECT_EQ(info.occupiedThresh, 0.65);
  EXPECT_FALSE(info.negate);
  EXPECT_TRUE(hvg::parseRosMapYaml(with("negate", "true"), "x").negate);
}

// Mutated files either parse or throw hvg::ParseError: never another exception, never a crash.
TEST(RosMapYaml, MutatedTextOnlyEverThrowsParseError) {
  const std::string ok =
      "image: m.pgm\nresolution: 0.05\norigin: [-1.5, 2, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  const std::string alphabet = ":[]{},-.#&*!|>'\"%@` \n\t0123456789eEnaxyz\\";
  std::mt19937_64 rng(14);
  int parsed = 0;
  int rejected = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = ok;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % (text.size() + 1);
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          text.insert(at, 1, c);
          break;
        case 1:
          if (at < text.size()) text.erase(at, 1);
          break;
        default:
          if (at < text.size()) text[at] = c;
      }
    }
    try {
      const hvg::RosMapInfo info = hvg::parseRosMapYaml(text, "fuzz.yaml");
      EXPECT_GT(info.resolution, 0.0);
      EXPECT_LE(info.freeThresh, info.occupiedThresh);
      ++parsed;
    } catch (const hvg::ParseError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.yaml", 0), 0u);
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 1000);
  EXPECT_GT(rejected, 1000);
}

TEST(ImageRowOrder, BottomRowIsY0FlipsTheImage) {
  const std::string pgm = "P2\n2 3\n255\n0 255\n255 255\n255 255\n";  // black top-left pixel
  const hvg::Grid top = hvg::decodeImageMap(pgm, "t.pgm");
  EXPECT_TRUE(top.blocked(0, 0));
  EXPECT_EQ(top.freeCount(), 5u);
  hvg::ImageOptions options;
  options.rowOrder = hvg::ImageRowOrder::kBottomRowIsY0;
  const hvg::Grid bottom = hvg::decodeImageMap(pgm, "t.pgm", options);
  EXPECT_TRUE(bottom.blocked(0, 2));
  EXPECT_FALSE(bottom.blocked(0, 0));
  EXPECT_EQ(bottom.freeCount(), 5u);
}

}  // namespace
