// bin/hvg on robot maps: the "Robot maps" examples of docs/cli.md run as written; map.yaml maps
// written here come out with y up and world coordinates in the JSON; --unknown-free, --block and
// --free edit the map; --radius paths (cells, and metres with a map.yaml) keep distance >= R from
// the original map's obstacles (exact check, test/support/clearance.h); the errors name the file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/io/ros_map.h"
#include "support/clearance.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;

namespace {

using hvg::test_cli::CliRun;
using hvg::test_cli::readText;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

hvg::Path jsonPath(const nlohmann::json& j) {
  hvg::Path p;
  for (const auto& q : j) p.push_back({q[0].get<double>(), q[1].get<double>()});
  return p;
}

class CliRobotTest : public hvg::test_cli::CliFixture {
 protected:
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return (dir_ / name).string();
  }

  // A 10 x 8 PGM, top row first: a wall in column 5 over the top 5 image rows (grid cells
  // x = 5, y = 3..7 with y up), and map_saver's unknown grey (205) at column 8, rows 6..7 (grid
  // y = 0..1).
  std::string writeRoom(const std::string& extra = "") {
    std::string bytes = "P5\n10 8\n255\n";
    for (int row = 0; row < 8; ++row)
      for (int col = 0; col < 10; ++col) {
        int v = 254;
        if (col == 5 && row <= 4) v = 0;
        if (col == 8 && row >= 6) v = 205;
        bytes += static_cast<char>(v);
      }
    write("room.pgm", bytes);
    return write("room.yaml",
                 "image: room.pgm\nresolution: 0.05\norigin: [-2.0, 1.5, 0.0]\nnegate: 0\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                     extra);
  }

  nlohmann::json planJson(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"plan"};
    all.insert(all.end(), args.begin(), args.end());
    all.push_back("--json");
    const CliRun r = hvg(all);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }
};

TEST_F(CliRobotTest, DocsExamplesRunAsWritten) {
  const std::string doc = readText(fs::path(HVG_SOURCE_DIR) / "docs" / "cli.md");
  const size_t marker = doc.find("<!-- robot-maps-examples");
  ASSERT_NE(marker, std::string::npos) << "docs/cli.md lost its robot-maps-examples block";
  const size_t open = doc.find("```\n", marker);
  const size_t close = doc.find("```\n", open + 4);
  ASSERT_NE(close, std::string::npos);
  struct Example {
    std::string command;
    std::vector<std::string> output;
  };
  std::vector<Example> examples;
  for (const std::string& line : lines(doc.substr(open + 4, close - open - 4))) {
    if (line.rfind("$ hvg ", 0) == 0)
      examples.push_back({line.substr(6), {}});
    else if (!examples.empty())
      examples.back().output.push_back(line);
  }
  ASSERT_GE(examples.size(), 5u);
  int checkedLines = 0;
  for (const Example& e : examples) {
    std::vector<std::string> args;
    std::istringstream in(e.command);
    for (std::string a; in >> a;) args.push_back(a);
    const CliRun r = hvg(args, HVG_SOURCE_DIR);
    bool error = false;
    bool usage = false;
    for (const std::string& line : e.output) {
      error = error || contains(line, ": error: ");
      usage = usage || contains(line, "--help' for usage");
    }
    EXPECT_EQ(r.code, error ? (usage ? 2 : 1) : 0) << e.command << "\n" << r.err;
    for (const std::string& line : e.output) {
      if (contains(line, "µs")) continue;  // times vary
      EXPECT_TRUE(contains(r.out + r.err, line + "\n"))
          << e.command << ": the docs show\n  " << line << "\nbut hvg printed\n"
          << r.out << r.err;
      ++checkedLines;
    }
  }
  EXPECT_GE(checkedLines, 20);
}

TEST_F(CliRobotTest, MapYamlIsYUpWithWorldCoordinates) {
  const std::string yaml = writeRoom();
  // Below the wall (y up): straight; above it: around the wall's lower end at (5, 3)-(6, 3).
  const nlohmann::json low = planJson({"--map", yaml, "--start", "1,2", "--goal", "7,2"});
  EXPECT_DOUBLE_EQ(low["length"].get<double>(), 6.0);
  const nlohmann::json high = planJson({"--map", yaml, "--start", "1,6", "--goal", "9,6"});
  EXPECT_NEAR(high["length"].get<double>(), std::hypot(4.0, 3.0) + 1 + std::hypot(3.0, 3.0), 1e-9);
  // World frame: origin + lattice point * 0.05.
  const nlohmann::json& w = high["world"];
  EXPECT_EQ(w["origin"][0].get<double>(), -2.0);
  EXPECT_EQ(w["origin"][1].get<double>(), 1.5);
  EXPECT_EQ(w["resolution"].get<double>(), 0.05);
  const hvg::Path cells = jsonPath(high["path"]);
  const hvg::Path world = jsonPath(w["path"]);
  ASSERT_EQ(cells.size(), world.size());
  EXPECT_NEAR(world.front().x, -1.95, 1e-12);  // lattice point (1, 6)
  EXPECT_NEAR(world.front().y, 1.8, 1e-12);
  EXPECT_NEAR(world[1].x, -1.75, 1e-12);  // the wall's lower end (5, 3)
  EXPECT_NEAR(world[1].y, 1.65, 1e-12);
  EXPECT_NEAR(w["length"].get<double>(), high["length"].get<double>() * 0.05, 1e-12);
  // The text report has the world line.
  const CliRun text = hvg({"plan", "--map", yaml, "--start", "1,6", "--goal", "9,6"});
  EXPECT_TRUE(
      contains(text.out, "world    origin (-2, 1.5) m, 0.05 m/cell; from (-1.9500, 1.8000)"))
      << text.out;
}

TEST_F(CliRobotTest, PictureOfAMapYamlIsItsImageTheRightWayUp) {
  const std::string yaml = writeRoom();
  const std::string png = (dir_ / "room.png").string();
  // A short query in the image's bottom-left corner, away from the cells compared below.
  const nlohmann::json j =
      planJson({"--map", yaml, "--start", "0,0", "--goal", "1,0", "--png", png});
  const nlohmann::json& pic = j["picture"];
  ASSERT_TRUE(pic["y_up"].get<bool>());
  const int cell = pic["cell_pixels"].get<int>();
  const double left = pic["map_left"].get<double>();
  const double top = pic["map_top"].get<double>();
  const hvg::ImagePixels source = hvg::readImagePixels((dir_ / "room.pgm").string());
  const hvg::ImagePixels picture = hvg::readImagePixels(png);
  ASSERT_EQ(picture.width, pic["width"].get<int>());
  int compared = 0;
  for (int row = 0; row < source.height; ++row)
    for (int col = 0; col < source.width; ++col) {
      if (row == source.height - 1 && col <= 2) continue;  // the path and its markers
      const bool blocked = source.grey[row * source.width + col] != 254;  // wall or unknown
      const int x = static_cast<int>(left + (col + 0.5) * cell);
      const int y = static_cast<int>(top + (row + 0.5) * cell);
      const int grey = picture.grey[y * picture.width + x];
      EXPECT_EQ(grey < 128, blocked) << "image pixel (" << col << ", " << row << ")";
      ++compared;
    }
  EXPECT_EQ(compared, 77);
}

TEST_F(CliRobotTest, WorldCoordinatesAreCheckedAgainstTheFrame) {
  const std::string yaml = writeRoom();  // origin (-2, 1.5), 0.05 m cells, 10 x 8
  // Lattice point (1, 6) is (-1.95, 1.8) m; (9, 6) is (-1.55, 1.8) m.
  const nlohmann::json cells = planJson({"--map", yaml, "--start", "1,6", "--goal", "9,6"});
  const nlohmann::json metres =
      planJson({"--map", yaml, "--start-world", "-1.95,1.8", "--goal-world", "-1.56,1.79"});
  EXPECT_EQ(metres["path"], cells["path"]);
  const CliRun text =
      hvg({"plan", "--map", yaml, "--start-world", "-1.95,1.8", "--goal-world", "-1.56,1.79"});
  EXPECT_TRUE(
      contains(text.out, "world    goal (-1.56, 1.79) m -> lattice point 9,6 (0.0141 m away)"))
      << text.out;
  // The frame's far corner is in it; a centimetre beyond is not.
  EXPECT_EQ(hvg({"plan", "--map", yaml, "--start-world", "-1.5,1.9", "--goal", "1,2"}).code, 0);
  const CliRun outside =
      hvg({"plan", "--map", yaml, "--start-world", "-1.49,1.8", "--goal", "1,2"});
  EXPECT_EQ(outside.code, 2);
  EXPECT_TRUE(contains(outside.err,
                       "--start-world -1.49,1.8 is outside the map's frame: x from -2 to -1.5 m"))
      << outside.err;
  // Inside the frame, but too close to the wall for the robot.
  const CliRun close = hvg(
      {"plan", "--map", yaml, "--start-world", "-1.76,1.8", "--goal", "1,2", "--radius", "0.1"});
  EXPECT_EQ(close.code, 2);
  EXPECT_TRUE(contains(close.err, "--start-world -1.76,1.8 -> 5,6 is closer than the robot's"))
      << close.err;
  // A map without a frame, bad numbers, both forms or neither.
  const std::string berlin = HVG_DATA_DIR "/Berlin_0_256.map";
  const CliRun noFrame = hvg({"plan", "--map", berlin, "--start-world", "1,1", "--goal", "2,2"});
  EXPECT_EQ(noFrame.code, 2);
  EXPECT_TRUE(contains(noFrame.err, "--start-world needs a map with a world frame")) << noFrame.err;
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--start-world", "1;2", "--goal", "1,2"},
        {"--start-world", "nan,1.8", "--goal", "1,2"},
        {"--start", "1,6", "--start-world", "-1.95,1.8", "--goal", "1,2"},
        {"--goal", "1,2"}}) {
    std::vector<std::string> args = {"plan", "--map", yaml};
    args.insert(args.end(), bad.begin(), bad.end());
    const CliRun r = hvg(args);
    EXPECT_EQ(r.code, 2) << bad.front();
    EXPECT_TRUE(contains(r.err, "--start")) << r.err;
  }
}

TEST_F(CliRobotTest, ScenOnAMapYamlSaysItsYIsFlipped) {
  const std::string yaml = writeRoom();
  // Cell (5, 6) of the image read y down (row 6) is free; on the map.yaml (y up) it is the wall.
  const std::string scen = write("room.scen", "version 1\n0\troom.pgm\t10\t8\t5\t6\t9\t6\t4\n");
  const CliRun onYaml = hvg({"scen", "--map", yaml, "--scen", scen});
  EXPECT_EQ(onYaml.code, 1);
  EXPECT_TRUE(contains(onYaml.err,
                       "room.scen:2: start cell (5, 6) is blocked (the map is a map.yaml, "
                       "read y up as ROS does"))
      << onYaml.err;
  EXPECT_TRUE(contains(onYaml.err, "--map " + (dir_ / "room.pgm").string())) << onYaml.err;
  EXPECT_TRUE(contains(onYaml.err, "y' = 7 - y")) << onYaml.err;
  const CliRun onImage = hvg({"scen", "--map", (dir_ / "room.pgm").string(), "--scen", scen});
  EXPECT_EQ(onImage.code, 0) << onImage.err;
  // On a map read y down, a blocked cell is just that.
  const std::string wall = write("wall.scen", "version 1\n0\troom.pgm\t10\t8\t5\t2\t9\t6\t4\n");
  const CliRun blocked = hvg({"scen", "--map", (dir_ / "room.pgm").string(), "--scen", wall});
  EXPECT_EQ(blocked.code, 1);
  EXPECT_TRUE(contains(blocked.err, "start cell (5, 2) is blocked\n")) << blocked.err;
}

TEST_F(CliRobotTest, ScenHelpNamesEveryMapFormat) {
  const CliRun r = hvg({"scen", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* format : {"MovingAI .map", "PNG/PGM/PPM", "map.yaml"})
    EXPECT_TRUE(contains(r.out, format)) << format << "\n" << r.out;
}

TEST_F(CliRobotTest, UnknownCellsAreBlockedUnlessAskedOtherwise) {
  const std::string yaml = writeRoom();
  // The straight line from (7, 0) to (10, 2) crosses the unknown cells (8, 0) and (8, 1).
  const nlohmann::json blocked = planJson({"--map", yaml, "--start", "7,0", "--goal", "10,2"});
  const nlohmann::json free =
      planJson({"--map", yaml, "--start", "7,0", "--goal", "10,2", "--unknown-free"});
  EXPECT_NEAR(free["length"].get<double>(), std::hypot(3.0, 2.0), 1e-9);
  EXPECT_GT(blocked["length"].get<double>(), std::hypot(3.0, 2.0) + 0.1);
  const std::string berlin = std::string(HVG_DATA_DIR) + "/Berlin_0_256.map";
  const CliRun onMovingAi =
      hvg({"plan", "--map", berlin, "--start", "41,156", "--goal", "252,233", "--unknown-free"});
  EXPECT_EQ(onMovingAi.code, 2);
  EXPECT_TRUE(contains(onMovingAi.err, "--unknown-free applies to map.yaml maps only"))
      << onMovingAi.err;
}

TEST_F(CliRobotTest, BlockAndFreeEditTheMapBeforePlanning) {
  const std::string yaml = writeRoom();
  const nlohmann::json open = planJson({"--map", yaml, "--start", "1,2", "--goal", "7,2"});
  EXPECT_DOUBLE_EQ(open["length"].get<double>(), 6.0);
  // Close the gap below the wall: no way through.
  const nlohmann::json closed =
      planJson({"--map", yaml, "--start", "1,2", "--goal", "7,2", "--block", "5,0,5,2"});
  EXPECT_FALSE(closed["found"].get<bool>());
  // Free the wall's lower part again: (5, 1..3) free, so y = 2 is open again.
  const nlohmann::json reopened = planJson({"--map", yaml, "--start", "1,2", "--goal", "7,2",
                                            "--block", "5,0,5,2", "--free", "5,1,5,3"});
  EXPECT_DOUBLE_EQ(reopened["length"].get<double>(), 6.0);
  // The edited map is what the path is checked against: it avoids the blocked cell (5, 0).
  hvg::Grid edited = hvg::readRosMap(yaml);
  edited.setBlockedRect(5, 0, 5, 2, true);
  edited.setBlockedRect(5, 1, 5, 3, false);
  EXPECT_TRUE(hvg::validatePath(edited, jsonPath(reopened["path"])).valid());
  for (const char* bad : {"5,0,5", "5,0,5,x", "6,0,5,2", "0,0,10,2", "-1,0,2,2"}) {
    const CliRun r =
        hvg({"plan", "--map", yaml, "--start", "1,2", "--goal", "7,2", "--block", bad});
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "--block")) << r.err;
  }
}

TEST_F(CliRobotTest, RadiusPathsKeepTheirClearance) {
  // Cells on a MovingAI map.
  const std::string berlin = HVG_DATA_DIR "/Berlin_0_256.map";
  const hvg::Grid original = hvg::readMovingAiMap(berlin);
  for (const double r : {1.0, 1.5, 3.0}) {
    const nlohmann::json j = planJson(
        {"--map", berlin, "--start", "60,60", "--goal", "200,200", "--radius", std::to_string(r)});
    ASSERT_TRUE(j["found"].get<bool>());
    EXPECT_EQ(j["radius_cells"].get<double>(), r);
    const hvg::test::ClearanceCheck c = hvg::test::checkClearance(original, jsonPath(j["path"]), r);
    EXPECT_TRUE(c.ok) << "radius " << r << ": " << c.why;
  }
  // The point robot's path does pass closer: the check is not vacuous.
  const nlohmann::json point = planJson({"--map", berlin, "--start", "60,60", "--goal", "200,200"});
  EXPECT_FALSE(hvg::test::checkClearance(original, jsonPath(point["path"]), 1.0).ok);
  // Metres on a map.yaml: 0.05 m is one cell at 0.05 m/cell.
  const std::string yaml = writeRoom();
  const nlohmann::json m = planJson(
      {"--map", yaml, "--start", "1,6", "--goal", "9,6", "--radius", "0.05", "--unknown-free"});
  ASSERT_TRUE(m["found"].get<bool>());
  EXPECT_EQ(m["radius_cells"].get<double>(), 1.0);
  hvg::RosMapOptions unknownFree;
  unknownFree.unknownIsFree = true;
  const hvg::test::ClearanceCheck c =
      hvg::test::checkClearance(hvg::readRosMap(yaml, unknownFree), jsonPath(m["path"]), 1.0);
  EXPECT_TRUE(c.ok) << c.why;
  // Too close to the wall for 0.1 m (2 cells): (4, 6) is 1 cell from it.
  const CliRun near =
      hvg({"plan", "--map", yaml, "--start", "4,6", "--goal", "9,6", "--radius", "0.1"});
  EXPECT_EQ(near.code, 2);
  EXPECT_TRUE(contains(near.err, "--start 4,6 is closer than the robot's radius (2 cells)"))
      << near.err;
}

TEST_F(CliRobotTest, ScenSkipsQueriesInsideTheInflation) {
  const std::string berlin = HVG_DATA_DIR "/Berlin_0_256.map";
  const std::string paths = (dir_ / "paths.txt").string();
  const CliRun r = hvg({"scen", "--map", berlin, "--scen", berlin + ".scen", "--radius", "2",
                        "--limit", "120", "--paths", paths});
  ASSERT_EQ(r.code, 0) << r.err;
  const hvg::Grid original = hvg::readMovingAiMap(berlin);
  int blocked = 0;
  int checked = 0;
  for (const std::string& line : lines(readText(paths))) {
    if (line == "blocked") {
      ++blocked;
      continue;
    }
    if (line == "nopath") continue;
    std::istringstream in(line);
    hvg::Path p;
    for (double x, y; in >> x >> y;) p.push_back({x, y});
    const hvg::test::ClearanceCheck c = hvg::test::checkClearance(original, p, 2.0);
    EXPECT_TRUE(c.ok) << line << ": " << c.why;
    ++checked;
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(checked, 50);
  EXPECT_TRUE(contains(
      r.out, "robot     disc of radius 2 cells: " + std::to_string(blocked) + " queries skipped"))
      << r.out;
}

TEST_F(CliRobotTest, DemoTakesARadius) {
  const CliRun r = hvg({"demo", "--radius", "1", "--out", (dir_ / "pics").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "robot    disc of radius 1 cells")) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "pics" / "hvg-demo.png"));
}

TEST_F(CliRobotTest, BadYamlAndYawNameTheFileAndLine) {
  writeRoom();
  write("yaw.yaml",
        "image: room.pgm\nresolution: 0.05\norigin: [0, 0, 1.57]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const CliRun rotated =
      hvg({"plan", "--map", (dir_ / "yaw.yaml").string(), "--start", "1,1", "--goal", "2,2"});
  EXPECT_EQ(rotated.code, 1);
  EXPECT_TRUE(contains(rotated.err, "yaw.yaml:3: origin yaw 1.57 is not supported")) << rotated.err;
  write("bad.yaml", "image: room.pgm\nresolution: -1\n");
  const CliRun bad =
      hvg({"plan", "--map", (dir_ / "bad.yaml").string(), "--start", "1,1", "--goal", "2,2"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_TRUE(contains(bad.err, "bad.yaml:2: resolution: expected a positive number")) << bad.err;
  write("noimage.yaml",
        "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const CliRun gone =
      hvg({"plan", "--map", (dir_ / "noimage.yaml").string(), "--start", "1,1", "--goal", "2,2"});
  EXPECT_EQ(gone.code, 1);
  EXPECT_TRUE(contains(gone.err, "gone.pgm: cannot open file")) << gone.err;
}

}  // namespace
