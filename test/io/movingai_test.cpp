// MovingAI maps and scenarios: round trips, both scenario flavours, line endings, and every
// error case (the exception type, and the file and line in the message).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/random_map.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

class MovingAiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hvg_movingai_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const char* kMap =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".@G.\n"
    "TS.W\n"
    "..O.\n";

TEST_F(MovingAiTest, ReadsEveryCharacterKind) {
  const Grid g = readMovingAiMap(write("a.map", kMap));
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 3);
  EXPECT_EQ(g.toString(), ".@..\n@..@\n..@.\n");  // row 0 first: y = 0 is the first row
  EXPECT_TRUE(g.blocked(1, 0));
  EXPECT_TRUE(g.free(2, 0));     // G
  EXPECT_TRUE(g.free(1, 1));     // S
  EXPECT_TRUE(g.blocked(0, 1));  // T
  EXPECT_TRUE(g.blocked(3, 1));  // W
  EXPECT_TRUE(g.blocked(2, 2));  // O
}

TEST_F(MovingAiTest, ToleratesCrlfAndMissingFinalNewline) {
  std::string crlf;
  for (const char c : std::string(kMap)) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const std::string expected = readMovingAiMap(write("a.map", kMap)).toString();
  EXPECT_EQ(readMovingAiMap(write("crlf.map", crlf)).toString(), expected);
  std::string noFinal(kMap);
  noFinal.pop_back();
  EXPECT_EQ(readMovingAiMap(write("nofinal.map", noFinal)).toString(), expected);
  EXPECT_EQ(readMovingAiMap(write("crlfnofinal.map", crlf.substr(0, crlf.size() - 2))).toString(),
            expected);
  EXPECT_EQ(readMovingAiMap(write("extra.map", std::string(kMap) + "\n\r\n")).toString(), expected);
  // Width before height is accepted too.
  EXPECT_EQ(
      readMovingAiMap(write("wh.map", "type octile\nwidth 4\nheight 3\nmap\n.@G.\nTS.W\n..O.\n"))
          .toString(),
      expected);
}

TEST_F(MovingAiTest, ParsesFromStream) {
  std::istringstream in(kMap);
  EXPECT_EQ(parseMovingAiMap(in, "memory").width(), 4);
}

TEST_F(MovingAiTest, WriteReadRoundTrip) {
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const Grid g = test::randomGrid(1 + static_cast<int>(seed * 37 % 70),
                                    1 + static_cast<int>(seed * 53 % 90), 0.3, seed);
    writeMovingAiMap(g, path("r.map"));
    const Grid back = readMovingAiMap(path("r.map"));
    EXPECT_EQ(back.width(), g.width());
    EXPECT_EQ(back.height(), g.height());
    EXPECT_EQ(back.toString(), g.toString());
  }
  EXPECT_THROW(writeMovingAiMap(Grid(2, 2), path("no/such/dir/x.map")), Error);
}

/// Expects fn to throw a ParseError naming file and line whose message contains every needle.
template <class Fn>
void expectParseError(Fn fn, const std::string& file, int line,
                      const std::vector<std::string>& needles) {
  try {
    fn();
    ADD_FAILURE() << "no exception for " << file;
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file) << what;
    EXPECT_EQ(e.line(), line) << what;
    const std::string prefix = file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0U) << what;
    for (const std::string& n : needles) EXPECT_NE(what.find(n), std::string::npos) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void expectMapError(const std::string& file, int line, const std::vector<std::string>& needles) {
  expectParseError([&] { readMovingAiMap(file); }, file, line, needles);
}

TEST_F(MovingAiTest, MapErrors) {
  expectMapError(path("missing.map"), 0, {"cannot open"});
  expectMapError(dir_.string(), 0, {"cannot open", "directory"});
  expectMapError(write("empty.map", ""), 0, {"empty file"});
  expectMapError(write("blank.map", "\n \n"), 0, {"empty file"});
  expectMapError(write("type.map", "kind octile\nheight 1\nwidth 1\nmap\n.\n"), 1, {"type octile"});
  expectMapError(write("type2.map", "type hex\nheight 1\nwidth 1\nmap\n.\n"), 1,
                 {"type octile", "hex"});
  expectMapError(write("key.map", "type octile\nheight 1\ndepth 1\nmap\n.\n"), 3, {"depth"});
  expectMapError(write("num.map", "type octile\nheight 1x\nwidth 1\nmap\n.\n"), 2,
                 {"height", "'1x'"});
  expectMapError(write("neg.map", "type octile\nheight 2\nwidth -1\nmap\n.\n"), 3,
                 {"width", "'-1'"});
  expectMapError(write("zero.map", "type octile\nheight 0\nwidth 3\nmap\n"), 2,
                 {"empty map", "height is 0"});
  expectMapError(write("huge.map", "type octile\nheight 5000000\nwidth 3\nmap\n"), 2,
                 {"larger than"});
  expectMapError(write("twice.map", "type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n"), 3,
                 {"twice", "line 2"});
  expectMapError(write("nomap.map", "type octile\nheight 1\nwidth 1\n"), 4,
                 {"truncated header", "'map'"});
  expectMapError(write("nowidth.map", "type octile\nheight 1\nmap\n.\n"), 3,
                 {"truncated header", "'width W'"});
  expectMapError(write("hdr.map", "type octile\n"), 2, {"truncated header"});
  // Rows.
  expectMapError(write("short.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n"), 6,
                 {"map row 1", "has 2 characters", "width 3"});
  expectMapError(write("long.map", "type octile\nheight 2\nwidth 3\nmap\n....\n...\n"), 5,
                 {"map row 0", "has 4 characters"});
  expectMapError(write("char.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"), 6,
                 {"unknown map character 'x'", "column 2", "map row 1"});
  expectMapError(write("tab.map", "type octile\nheight 1\nwidth 3\nmap\n.\t.\n"), 5,
                 {"byte 0x09", "column 2"});
  expectMapError(write("few.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n"), 7,
                 {"truncated map", "expected 3 rows", "found 2"});
  expectMapError(write("many.map", "type octile\nheight 1\nwidth 3\nmap\n...\n...\n"), 6,
                 {"more map rows", "height 1"});
  expectMapError(write("blankrow.map", "type octile\nheight 2\nwidth 3\nmap\n\n...\n"), 5,
                 {"map row 0", "has 0 characters"});
}

const char* kScenCurrent =
    "version 1\n"
    "0\ta.map\t4\t3\t0\t0\t3\t2\t3.82842712\n"
    "1\ta.map\t4\t3\t1\t1\t3\t0\t2.41421356\n";

const char* kScenOld =
    "version 1\r\n"
    "1\tmaps/rooms/a.map\t4\t3\t0\t0\t3\t2\t3.82843\r\n";

const char* kScenSpaces =
    "version 1.0\n"
    "61 maps/bgmaps/a.map 4 3 0 2 3 0 4.24\n";

TEST_F(MovingAiTest, ScenarioFlavours) {
  const Grid g = readMovingAiMap(write("a.map", kMap));
  const auto cur = readScenario(write("a.map.scen", kScenCurrent));
  ASSERT_EQ(cur.size(), 2U);
  EXPECT_EQ(cur[0].bucket, 0);
  EXPECT_EQ(cur[0].map, "a.map");
  EXPECT_EQ(cur[0].width, 4);
  EXPECT_EQ(cur[0].height, 3);
  EXPECT_EQ(cur[1].startX, 1);
  EXPECT_EQ(cur[1].startY, 1);
  EXPECT_EQ(cur[1].goalX, 3);
  EXPECT_EQ(cur[1].goalY, 0);
  EXPECT_DOUBLE_EQ(cur[1].optimalLength, 2.41421356);
  EXPECT_EQ(cur[1].line, 3);
  checkScenario(cur, g, "a.map.scen");

  const auto old = readScenario(write("old.scen", kScenOld));
  ASSERT_EQ(old.size(), 1U);
  EXPECT_EQ(old[0].map, "maps/rooms/a.map");
  EXPECT_DOUBLE_EQ(old[0].optimalLength, 3.82843);
  checkScenario(old, g, "old.scen");

  const auto spaces = readScenario(write("sp.scen", kScenSpaces));
  ASSERT_EQ(spaces.size(), 1U);
  EXPECT_EQ(spaces[0].bucket, 61);
  EXPECT_EQ(spaces[0].startY, 2);
  checkScenario(spaces, g, "sp.scen");

  std::istringstream in(kScenCurrent);
  EXPECT_EQ(parseScenario(in, "memory").size(), 2U);
  // Only the header: no query.
  EXPECT_TRUE(readScenario(write("none.scen", "version 1\n")).empty());
}

void expectScenError(const std::string& file, int line, const std::vector<std::string>& needles) {
  expectParseError([&] { readScenario(file); }, file, line, needles);
}

TEST_F(MovingAiTest, ScenarioErrors) {
  expectScenError(path("missing.scen"), 0, {"cannot open"});
  expectScenError(dir_.string(), 0, {"directory"});
  expectScenError(write("empty.scen", ""), 0, {"empty scenario"});
  expectScenError(write("hdr.scen", "1\ta.map\t4\t3\t0\t0\t3\t2\t3.8\n"), 1, {"version 1"});
  expectScenError(write("ver.scen", "version 2\n"), 1, {"unsupported", "'2'"});
  expectScenError(write("fields.scen", "version 1\n1\ta.map\t4\t3\t0\t0\t3\t2\n"), 2,
                  {"expected 9 fields", "got 8"});
  expectScenError(write("int.scen", "version 1\n1\ta.map\t4\t3\tzero\t0\t3\t2\t3.8\n"), 2,
                  {"field 5 (start x)", "'zero'"});
  expectScenError(write("bucket.scen", "version 1\n\n1.5\ta.map\t4\t3\t0\t0\t3\t2\t3.8\n"), 3,
                  {"field 1 (bucket)"});
  expectScenError(write("len.scen", "version 1\n1\ta.map\t4\t3\t0\t0\t3\t2\tabc\n"), 2,
                  {"field 9 (optimal length)", "'abc'"});
  expectScenError(write("neg.scen", "version 1\n1\ta.map\t4\t3\t0\t0\t3\t2\t-1\n"), 2, {"field 9"});
  expectScenError(write("size.scen", "version 1\n1\ta.map\t0\t3\t0\t0\t3\t2\t1\n"), 2,
                  {"must be positive"});
}

TEST_F(MovingAiTest, CheckScenarioErrors) {
  const Grid g = readMovingAiMap(write("a.map", kMap));
  const auto check = [&](const std::string& line, int lineNo,
                         const std::vector<std::string>& needles) {
    const std::string file = write("c.scen", "version 1\n" + line + "\n");
    const auto qs = readScenario(file);
    expectParseError([&] { checkScenario(qs, g, file); }, file, lineNo, needles);
  };
  check("0\ta.map\t5\t3\t0\t0\t3\t2\t1", 2, {"size 5 x 3", "4 x 3"});
  check("0\ta.map\t4\t3\t4\t0\t3\t2\t1", 2, {"start cell (4, 0)", "outside"});
  check("0\ta.map\t4\t3\t0\t-1\t3\t2\t1", 2, {"start cell (0, -1)", "outside"});
  check("0\ta.map\t4\t3\t0\t0\t3\t3\t1", 2, {"goal cell (3, 3)", "outside"});
  check("0\ta.map\t4\t3\t1\t0\t3\t2\t1", 2, {"start cell (1, 0)", "blocked"});
  check("0\ta.map\t4\t3\t0\t0\t2\t2\t1", 2, {"goal cell (2, 2)", "blocked"});
}

TEST_F(MovingAiTest, LoadsLargeMapsAndRandomMapsRoundTrip) {
  // A 2000 x 1500 generated map through the writer and the reader.
  const Grid g = randomMap(2000, 1500, 0.25, 3);
  writeMovingAiMap(g, path("big.map"));
  const Grid back = readMovingAiMap(path("big.map"));
  EXPECT_EQ(back.freeCount(), g.freeCount());
  EXPECT_EQ(back.toString(), g.toString());
}

}  // namespace
}  // namespace hvg
