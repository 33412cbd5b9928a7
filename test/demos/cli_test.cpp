// End-to-end tests of the hvg command line: runs the built bin/hvg and checks its exit codes,
// messages and output files (CSV, paths, JSON, pictures, maps) against independent checks.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/geometry/point.h"
#include "support/cli_run.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

using test_cli::CliRun;
using test_cli::readText;

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

class CliTest : public test_cli::CliFixture {
 protected:
  fs::path file(const std::string& name) const { return dir_ / name; }

  // A 12 x 8 map with a wall, a pinch and a pocket, and a scenario of 6 queries on it.
  static std::vector<std::string> smallRows() {
    return {
        "............",  //
        "..@@@@@@....",  //
        "..@......@..",  //
        "..@..@@..@..",  //
        "..@..@@..@..",  //
        ".....@@..@@.",  //
        "....@...@...",  //
        "...@........",  //
    };
  }
  std::string writeSmallMap() {
    std::string text = "type octile\nheight 8\nwidth 12\nmap\n";
    for (const std::string& row : smallRows()) text += row + "\n";
    writeText(file("small.map"), text);
    return file("small.map").string();
  }
  std::string writeSmallScen() {
    // bucket, map, width, height, start x, y, goal x, y, octile optimum (not checked by hvg)
    const char* rows[] = {
        "0\tsmall.map\t12\t8\t0\t0\t11\t7\t14.0", "0\tsmall.map\t12\t8\t3\t2\t11\t0\t10.0",
        "0\tsmall.map\t12\t8\t7\t4\t0\t7\t8.0",   "0\tsmall.map\t12\t8\t4\t5\t4\t5\t0",
        "0\tsmall.map\t12\t8\t10\t6\t1\t3\t10.0", "0\tsmall.map\t12\t8\t0\t7\t11\t1\t12.0"};
    std::string text = "version 1\n";
    for (const char* r : rows) text += std::string(r) + "\n";
    writeText(file("small.map.scen"), text);
    return file("small.map.scen").string();
  }
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

std::vector<std::string> lines(const std::string& text) { return split(text, '\n'); }

bool anyAngle(const std::string& planner) {
  return planner == "theta" || planner == "lazytheta" || planner == "anya";
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// ---------------------------------------------------------------- argument errors

TEST_F(CliTest, HelpListsTheCommands) {
  const CliRun r = hvg({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"plan", "scen", "gen", "demo"}) EXPECT_TRUE(contains(r.out, cmd)) << cmd;
  const CliRun p = hvg({"plan", "--help"});
  EXPECT_EQ(p.code, 0);
  EXPECT_TRUE(contains(p.out, "--planner"));
  EXPECT_TRUE(contains(p.out, "--post"));
}

TEST_F(CliTest, NoCommandIsAUsageError) {
  const CliRun r = hvg({});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(CliTest, UnknownCommandListsTheValidOnes) {
  const CliRun r = hvg({"frobnicate", "--map", "x"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "frobnicate")) << r.err;
  for (const char* cmd : {"plan", "scen", "gen", "demo"})
    EXPECT_TRUE(contains(r.err, cmd)) << r.err;
}

TEST_F(CliTest, UnknownPlannerListsTheValidOnes) {
  const std::string map = writeSmallMap();
  const CliRun r =
      hvg({"plan", "--map", map, "--start", "0,0", "--goal", "11,7", "--planner", "dijkstra"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "dijkstra")) << r.err;
  for (const char* name : {"astar", "wastar", "jps"}) EXPECT_TRUE(contains(r.err, name)) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(CliTest, UnknownPostProcessorListsTheValidOnes) {
  const std::string map = writeSmallMap();
  const CliRun r =
      hvg({"plan", "--map", map, "--start", "0,0", "--goal", "11,7", "--post", "magic"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "magic")) << r.err;
  for (const char* name : {"none", "hvg"}) EXPECT_TRUE(contains(r.err, name)) << r.err;
}

TEST_F(CliTest, StringPullingAnAnyAnglePathIsAUsageError) {
  const std::string map = writeSmallMap();
  for (const char* planner : {"theta", "lazytheta", "anya"}) {
    const CliRun r = hvg({"plan", "--map", map, "--start", "0,0", "--goal", "11,7", "--planner",
                          planner, "--post", "stringpull"});
    EXPECT_EQ(r.code, 2) << planner;
    EXPECT_TRUE(contains(r.err, "grid path")) << r.err;
  }
}

TEST_F(CliTest, NumbersOutOfRangeAreUsageErrors) {
  const std::string map = writeSmallMap();
  const std::string scen = writeSmallScen();
  const std::vector<std::string> plan{"plan", "--map", map, "--start", "0,0", "--goal", "11,7"};
  auto with = [](std::vector<std::string> args, std::vector<std::string> more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  for (const auto& extra :
       std::vector<std::vector<std::string>>{{"--threads", "5000"},
                                             {"--threads", "-2"},
                                             {"--planner", "wastar", "--weight", "0.5"},
                                             {"--planner", "wastar", "--weight", "nan"},
                                             {"--planner", "wastar", "--weight", "inf"},
                                             {"--threshold", "300"}}) {
    const CliRun r = hvg(with(plan, extra));
    EXPECT_EQ(r.code, 2) << extra[extra.size() - 1] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, extra[extra.size() - 2])) << r.err;
  }
  const CliRun limit = hvg({"scen", "--map", map, "--scen", scen, "--limit", "-1"});
  EXPECT_EQ(limit.code, 2) << limit.err;
  EXPECT_TRUE(contains(limit.err, "--limit")) << limit.err;
  const CliRun density = hvg({"gen", "--size", "10", "--density", "nan"});
  EXPECT_EQ(density.code, 2) << density.err;
  EXPECT_TRUE(contains(density.err, "--density")) << density.err;
}

TEST_F(CliTest, MissingMapIsAUsageError) {
  const CliRun r = hvg({"plan", "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--map")) << r.err;
}

TEST_F(CliTest, BadStartFormatIsAUsageError) {
  const std::string map = writeSmallMap();
  for (const char* bad : {"1.5,2", "3", "a,b", "3,4,5", "3;4", ""}) {
    const CliRun r = hvg({"plan", "--map", map, "--start", bad, "--goal", "11,7"});
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "--start")) << bad << ": " << r.err;
  }
}

TEST_F(CliTest, StartOutsideTheMapIsAUsageError) {
  const std::string map = writeSmallMap();
  for (const char* bad : {"13,0", "-1,3", "0,9", "100000,100000"}) {
    const CliRun r = hvg({"plan", "--map", map, "--start", bad, "--goal", "11,7"});
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "outside")) << bad << ": " << r.err;
  }
  // Inside the map's closure, but all four cells around it are blocked.
  const CliRun r = hvg({"plan", "--map", map, "--start", "6,4", "--goal", "11,7"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "free")) << r.err;
}

TEST_F(CliTest, BadMapFilesNameTheFile) {
  const CliRun missing =
      hvg({"plan", "--map", file("nope.map").string(), "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_TRUE(contains(missing.err, "nope.map")) << missing.err;

  writeText(file("bad.map"), "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
  const CliRun bad =
      hvg({"plan", "--map", file("bad.map").string(), "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_TRUE(contains(bad.err, "bad.map")) << bad.err;
}

TEST_F(CliTest, ScenarioThatDoesNotFitTheMapIsABadInput) {
  const std::string map = writeSmallMap();
  writeText(file("wrong.scen"),
            "version 1\n0\tsmall.map\t12\t8\t0\t0\t11\t7\t14\n"
            "0\tsmall.map\t12\t8\t2\t1\t11\t7\t14\n");  // (2,1) is blocked
  const CliRun r = hvg({"scen", "--map", map, "--scen", file("wrong.scen").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "wrong.scen:3")) << r.err;
}

// ---------------------------------------------------------------- plan

TEST_F(CliTest, PlanPrintsLengthsAndTimes) {
  const std::string map = writeSmallMap();
  const CliRun r = hvg({"plan", "--map", map, "--start", "0,0", "--goal", "11,7", "--png",
                        file("plan.png").string(), "--svg", file("plan.svg").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key : {"search", "astar", "post", "hvg", "length", "vertices", "µs", "|V_h|",
                          "|V_v|", "|V_HVG|", "edges", "valid"})
    EXPECT_TRUE(contains(r.out, key)) << key << " in\n" << r.out;
  EXPECT_GT(fs::file_size(file("plan.png")), 1000u);
  EXPECT_GT(fs::file_size(file("plan.svg")), 1000u);
  EXPECT_EQ(readText(file("plan.png")).substr(1, 3), "PNG");
}

TEST_F(CliTest, PlanJsonHasAValidShortPath) {
  const std::string map = writeSmallMap();
  const Grid grid = gridFromRows(smallRows());
  for (const std::string planner : {"astar", "wastar", "jps", "theta", "lazytheta", "anya"}) {
    for (const std::string post : {"none", "hvg", "hvgplus", "greedy", "stringpull"}) {
      if (post == "stringpull" && anyAngle(planner)) continue;  // a usage error, tested below
      const CliRun r = hvg({"plan", "--map", map, "--start", "0,7", "--goal", "11,1", "--planner",
                            planner, "--post", post, "--json", "--threads", "2"});
      ASSERT_EQ(r.code, 0) << planner << "+" << post << ": " << r.err;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      ASSERT_TRUE(j.at("found").get<bool>());
      Path path;
      for (const auto& p : j.at("path"))
        path.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
      Path gridPath;
      for (const auto& p : j.at("grid_path"))
        gridPath.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
      ASSERT_GE(path.size(), 2u);
      EXPECT_EQ(path.front(), (Point{0, 7}));
      EXPECT_EQ(path.back(), (Point{11, 1}));
      EXPECT_TRUE(validatePath(grid, path).valid()) << validatePath(grid, path).message;
      EXPECT_TRUE(validatePath(grid, gridPath).valid());
      EXPECT_NEAR(j.at("length").get<double>(), pathLength(path), 1e-9);
      EXPECT_NEAR(j.at("search").at("length").get<double>(), pathLength(gridPath), 1e-9);
      EXPECT_LE(pathLength(path), pathLength(gridPath) + 1e-9);
      EXPECT_TRUE(j.at("valid").get<bool>());
      if (post == "hvg" || post == "hvgplus") {
        const auto& h = j.at("postprocessing").at("hvg");
        EXPECT_GT(h.at("graph_vertices").get<int>(), 0);
        EXPECT_GE(h.at("scan_micros").get<double>(), 0.0);
        // Every test is of a candidate the expansions looked at.
        EXPECT_GE(h.at("candidates").get<long>(), h.at("edges_tested").get<long>());
      } else if (post == "none") {
        EXPECT_EQ(path, gridPath);
      }
    }
  }
}

TEST_F(CliTest, PlanOnAnImageMap) {
  // A PGM: a dark wall (0) across a light (255) room, open at the right. y = 0 is the top row.
  std::string pgm = "P2\n6 4\n255\n";
  const char* rows[] = {"255 255 255 255 255 255", "0 0 0 0 255 255", "255 255 255 255 255 255",
                        "255 255 255 255 255 255"};
  for (const char* row : rows) pgm += std::string(row) + "\n";
  writeText(file("room.pgm"), pgm);
  const CliRun r = hvg(
      {"plan", "--map", file("room.pgm").string(), "--start", "0,0", "--goal", "0,4", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("width").get<int>(), 6);
  EXPECT_EQ(j.at("height").get<int>(), 4);
  // Around the wall's end at (4, 1)-(4, 2): longer than the straight 4.
  EXPECT_GT(j.at("length").get<double>(), 4.0 + 1e-9);
  // Inverted, the wall's four cells are the only free ones: (0, 4) touches none of them.
  const CliRun inv = hvg(
      {"plan", "--map", file("room.pgm").string(), "--start", "0,1", "--goal", "0,4", "--invert"});
  EXPECT_EQ(inv.code, 2) << inv.err;
  EXPECT_TRUE(contains(inv.err, "--goal")) << inv.err;
}

// ---------------------------------------------------------------- scen

struct CsvRow {
  std::map<std::string, std::string> fields;
  double number(const std::string& key) const { return std::stod(fields.at(key)); }
};

std::vector<CsvRow> parseCsv(const std::string& text, std::vector<std::string>* header) {
  std::vector<std::string> all = lines(text);
  std::vector<CsvRow> rows;
  if (all.empty()) return rows;
  *header = split(all[0], ',');
  for (size_t i = 1; i < all.size(); ++i) {
    std::vector<std::string> cells = split(all[i], ',');
    while (cells.size() < header->size()) cells.emplace_back();
    CsvRow row;
    for (size_t k = 0; k < header->size(); ++k) row.fields[(*header)[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

std::vector<Path> parsePaths(const std::string& text, size_t* nopath) {
  std::vector<Path> paths;
  *nopath = 0;
  for (const std::string& line : lines(text)) {
    Path p;
    if (line == "nopath") {
      ++*nopath;
    } else {
      std::istringstream in(line);
      double x = 0;
      double y = 0;
      while (in >> x >> y) p.push_back({x, y});
      EXPECT_TRUE(in.eof()) << "bad paths line: " << line;
    }
    paths.push_back(p);
  }
  return paths;
}

TEST_F(CliTest, ScenCsvAndPathsAgreeAndAreValid) {
  const std::string map = writeSmallMap();
  const std::string scen = writeSmallScen();
  const Grid grid = gridFromRows(smallRows());
  for (const std::string planner : {"astar", "jps", "anya"}) {
    for (const std::string post : {"none", "hvg", "hvgplus", "greedy", "stringpull"}) {
      if (post == "stringpull" && anyAngle(planner)) continue;
      const CliRun r =
          hvg({"scen", "--map", map, "--scen", scen, "--planner", planner, "--post", post, "--csv",
               file("out.csv").string(), "--paths", file("out.paths").string()});
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_TRUE(contains(r.out, "found     6 of 6")) << r.out;
      std::vector<std::string> header;
      const std::vector<CsvRow> rows = parseCsv(readText(file("out.csv")), &header);
      const std::vector<std::string> expected{
          "index",       "sx",           "sy",       "gx",        "gy",     "octile",
          "grid_length", "final_length", "vertices", "search_us", "post_us"};
      EXPECT_EQ(header, expected);
      size_t nopath = 0;
      const std::vector<Path> paths = parsePaths(readText(file("out.paths")), &nopath);
      ASSERT_EQ(rows.size(), 6u);
      ASSERT_EQ(paths.size(), 6u);
      EXPECT_EQ(nopath, 0u);
      for (size_t i = 0; i < rows.size(); ++i) {
        const CsvRow& row = rows[i];
        const Path& path = paths[i];
        EXPECT_EQ(row.fields.at("index"), std::to_string(i));
        ASSERT_FALSE(path.empty()) << i;
        EXPECT_EQ(path.front(), (Point{row.number("sx"), row.number("sy")})) << i;
        EXPECT_EQ(path.back(), (Point{row.number("gx"), row.number("gy")})) << i;
        const PathCheck check = validatePath(grid, path);
        EXPECT_TRUE(check.valid()) << i << ": " << check.message;
        // The written text reads back as the very doubles that were measured.
        EXPECT_NEAR(pathLength(path), row.number("final_length"), 1e-12 * (1 + pathLength(path)))
            << i;
        EXPECT_EQ(static_cast<size_t>(row.number("vertices")), path.size()) << i;
        EXPECT_LE(row.number("final_length"), row.number("grid_length") + 1e-9) << i;
        if (post == "none") {
          EXPECT_NEAR(row.number("final_length"), row.number("grid_length"), 1e-9) << i;
        }
        EXPECT_GE(row.number("search_us"), 0.0);
      }
      // The scenario's own columns are copied through.
      EXPECT_EQ(rows[1].fields.at("sx"), "3");
      EXPECT_EQ(rows[1].fields.at("gy"), "0");
      EXPECT_EQ(rows[3].number("final_length"), 0.0);  // start == goal
    }
  }
}

TEST_F(CliTest, ScenLimitRunsTheFirstQueries) {
  const std::string map = writeSmallMap();
  const std::string scen = writeSmallScen();
  const CliRun r = hvg({"scen", "--map", map, "--scen", scen, "--limit", "2", "--csv",
                        file("out.csv").string(), "--paths", file("out.paths").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> header;
  EXPECT_EQ(parseCsv(readText(file("out.csv")), &header).size(), 2u);
  size_t nopath = 0;
  EXPECT_EQ(parsePaths(readText(file("out.paths")), &nopath).size(), 2u);
}

TEST_F(CliTest, ScenOnASharedStreetMap) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const std::string map = test::sharedMapsDir() + "/street/256/Berlin_0_256.map";
  const CliRun r = hvg({"scen", "--map", map, "--scen", map + ".scen", "--limit", "40", "--csv",
                        file("out.csv").string(), "--paths", file("out.paths").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  size_t nopath = 0;
  const std::vector<Path> paths = parsePaths(readText(file("out.paths")), &nopath);
  std::vector<std::string> header;
  const std::vector<CsvRow> rows = parseCsv(readText(file("out.csv")), &header);
  ASSERT_EQ(paths.size(), 40u);
  ASSERT_EQ(rows.size(), 40u);
  EXPECT_EQ(nopath, 0u);
  // An independent reading of the map: MovingAI rows, '.' 'G' 'S' free.
  std::ifstream in(map);
  std::string line;
  std::vector<std::string> cells;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the street maps have CRLF
    for (char& c : line) c = (c == '.' || c == 'G' || c == 'S') ? '.' : '@';
    if (!line.empty()) cells.push_back(line);
  }
  const Grid grid = gridFromRows(cells);
  ASSERT_EQ(grid.width(), 256);
  for (size_t i = 0; i < paths.size(); ++i) {
    EXPECT_TRUE(validatePath(grid, paths[i]).valid()) << i;
    EXPECT_NEAR(pathLength(paths[i]), rows[i].number("final_length"), 1e-9) << i;
    // Never longer than the grid path, and never shorter than the straight line.
    EXPECT_LE(rows[i].number("final_length"), rows[i].number("grid_length") + 1e-9) << i;
    EXPECT_GE(rows[i].number("final_length") + 1e-9, distance(paths[i].front(), paths[i].back()));
  }
}

// --post hvgplus on a street map: per query never longer than --post hvg, never shorter than
// ANYA's optimum, and shorter than HVG on some queries.
TEST_F(CliTest, ScenHvgPlusIsBetweenTheOptimumAndHvg) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const std::string map = test::sharedMapsDir() + "/street/256/Berlin_0_256.map";
  auto lengths = [&](const std::string& planner, const std::string& post) {
    const CliRun r = hvg({"scen", "--map", map, "--scen", map + ".scen", "--limit", "300",
                          "--planner", planner, "--post", post, "--csv", file("out.csv").string()});
    EXPECT_EQ(r.code, 0) << r.err;
    std::vector<std::string> header;
    std::vector<double> out;
    for (const CsvRow& row : parseCsv(readText(file("out.csv")), &header))
      out.push_back(row.number("final_length"));
    return out;
  };
  const std::vector<double> hvgLengths = lengths("jps", "hvg");
  const std::vector<double> plus = lengths("jps", "hvgplus");
  const std::vector<double> optimum = lengths("anya", "none");
  ASSERT_EQ(plus.size(), 300u);
  ASSERT_EQ(hvgLengths.size(), plus.size());
  ASSERT_EQ(optimum.size(), plus.size());
  size_t shorter = 0;
  for (size_t i = 0; i < plus.size(); ++i) {
    EXPECT_LE(plus[i], hvgLengths[i] + 1e-9) << i;
    EXPECT_GE(plus[i], optimum[i] - 1e-9) << i;
    shorter += plus[i] < hvgLengths[i] - 1e-9;
  }
  EXPECT_GT(shorter, 0u);
}

// ---------------------------------------------------------------- gen

TEST_F(CliTest, GenIsDeterministic) {
  const CliRun a = hvg({"gen", "--size", "64", "--density", "30", "--seed", "7"});
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string first = readText(file("random64-30-7.map"));
  ASSERT_FALSE(first.empty()) << a.out;
  const CliRun b = hvg({"gen", "--size", "64", "--density", "30", "--seed", "7", "--out",
                        file("again.map").string()});
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(readText(file("again.map")), first);
  const CliRun c = hvg({"gen", "--size", "64", "--density", "30", "--seed", "8", "--out",
                        file("other.map").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(readText(file("other.map")), first);

  // The written map: 64 x 64 with round(0.3 * 64 * 64) = 1229 blocked cells.
  const std::vector<std::string> rows = lines(first);
  ASSERT_EQ(rows.size(), 4u + 64u);
  EXPECT_EQ(rows[0], "type octile");
  EXPECT_EQ(rows[1], "height 64");
  EXPECT_EQ(rows[2], "width 64");
  EXPECT_EQ(rows[3], "map");
  size_t blocked = 0;
  for (size_t y = 4; y < rows.size(); ++y) {
    EXPECT_EQ(rows[y].size(), 64u);
    for (char ch : rows[y]) blocked += ch != '.';
  }
  EXPECT_EQ(blocked, 1229u);

  const CliRun rect =
      hvg({"gen", "--width", "20", "--height", "10", "--density", "12.5", "--seed", "3"});
  ASSERT_EQ(rect.code, 0) << rect.err;
  EXPECT_TRUE(fs::exists(file("random20x10-12.5-3.map"))) << rect.out;
}

TEST_F(CliTest, GenArgumentErrors) {
  EXPECT_EQ(hvg({"gen", "--density", "30"}).code, 2);
  EXPECT_EQ(hvg({"gen", "--size", "10", "--width", "5", "--height", "5", "--density", "30"}).code,
            2);
  EXPECT_EQ(hvg({"gen", "--width", "5", "--density", "30"}).code, 2);
  EXPECT_EQ(hvg({"gen", "--size", "10", "--density", "150"}).code, 2);
  EXPECT_EQ(hvg({"gen", "--size", "0", "--density", "30"}).code, 2);
  EXPECT_EQ(hvg({"gen", "--size", "10"}).code, 2);
  const CliRun r =
      hvg({"gen", "--size", "10", "--density", "30", "--out", "/nonexistent-folder/x.map"});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.err, "/nonexistent-folder/x.map")) << r.err;
}

// ---------------------------------------------------------------- demo

TEST_F(CliTest, DemoWritesPictures) {
  const CliRun r = hvg({"demo", "--out", file("pictures").string(), "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path png = file("pictures") / "hvg-demo.png";
  const fs::path svg = file("pictures") / "hvg-demo.svg";
  ASSERT_TRUE(fs::exists(png)) << r.out;
  ASSERT_TRUE(fs::exists(svg)) << r.out;
  EXPECT_GT(fs::file_size(png), 10000u);
  EXPECT_GT(fs::file_size(svg), 10000u);
  EXPECT_EQ(readText(png).substr(1, 3), "PNG");
  EXPECT_TRUE(contains(readText(svg), "</svg>"));
  EXPECT_TRUE(contains(r.out, png.string())) << r.out;
  EXPECT_TRUE(contains(r.out, "HVG")) << r.out;
}

}  // namespace
}  // namespace hvg
