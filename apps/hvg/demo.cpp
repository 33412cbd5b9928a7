// hvg demo: A* + HVG on the bundled Berlin street map, with pictures.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli.h"
#include "hvg/io/image.h"
#include "hvg/util/error.h"
#include "output.h"
#include "query.h"
#include "robot.h"

namespace hvg::cli {

namespace {

// The bundled data: <prefix>/share/hvg beside an installed bin/hvg, else the source tree's data/.
std::string bundledDataDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        (exe.parent_path() / HVG_DATA_FROM_BIN).lexically_normal();
    if (std::filesystem::exists(installed / "Berlin_0_256.map", ec)) return installed.string();
  }
  return HVG_DATA_DIR;
}

struct DemoArgs {
  std::string map = bundledDataDir() + "/Berlin_0_256.map";
  // Query 856 of Berlin_0_256.map.scen (bucket 85): across the city, 22 turns after HVG.
  std::string start = "41,156";
  std::string goal = "252,233";
  std::string out = ".";
  unsigned threads = 0;
  RobotArgs robot;
};

int runDemo(const DemoArgs& a) {
  const Vertex start = parseLatticePoint("--start", a.start);
  const Vertex goal = parseLatticePoint("--goal", a.goal);
  if (!std::filesystem::exists(a.map))
    throw Error(a.map + ": the demo map is missing (the bundled data folder is " +
                bundledDataDir() + "; give another with --map)");
  const RobotMap robot = loadRobotMap(a.map, {}, a.robot);
  const Grid& grid = robot.grid;
  checkRobotQueryPoint(robot, start, "--start");
  checkRobotQueryPoint(robot, goal, "--goal");

  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (!std::filesystem::is_directory(a.out))
    throw Error(a.out + ": cannot create the output folder");

  std::unique_ptr<GridSearch> astar = makePlanner("astar", grid, 1.0);
  PostStep hvg("hvg", a.threads, true);
  const QueryRun run = runQuery(grid, *astar, hvg, start, goal);
  const QueryNames names{a.map, "astar", "hvg"};
  const std::string mapName = std::filesystem::path(a.map).filename().string();
  std::cout << "hvg demo: " << mapName << " (" << grid.width() << " x " << grid.height()
            << "), A* + HVG from " << a.start << " to " << a.goal << "\n";
  if (!run.search.found) {
    std::cout << "A* found no path\n";
    return 0;
  }
  std::cout << describeQuery(grid, names, run);
  std::cout << describeRobot(robot, run.finalPath, run.finalLength);

  // The same grid path through the other post-processors, for comparison.
  for (const std::string& other : postNames()) {
    if (other == "none" || other == "hvg") continue;
    PostStep p(other, a.threads, false);
    const PostResult o = p.run(grid, run.search.path);
    const bool valid = validatePath(grid, o.path).valid();
    std::cout << "compare  " << other << ": length " << fixed(pathLength(o.path), 6) << ", "
              << o.path.size() << " vertices, " << micros(o.micros)
              << (valid ? "" : " (INVALID path)") << "\n";
  }

  const std::string png = (std::filesystem::path(a.out) / "hvg-demo.png").string();
  const std::string svg = (std::filesystem::path(a.out) / "hvg-demo.svg").string();
  OutputFiles files;
  drawQuery(robot, names, run, files.stage(png), false);
  drawQuery(robot, names, run, files.stage(svg), true);
  files.commit();
  std::cout << "A* " << fixed(run.search.length, 3) << " -> HVG " << fixed(run.finalLength, 3)
            << "\npicture  " << png << "\npicture  " << svg << "\n";
  return run.check.valid() ? 0 : kExitCheck;
}

}  // namespace

void addDemoCommand(CLI::App& app, Action* action) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* sub = app.add_subcommand(
      "demo", "A* + HVG on the bundled Berlin street map; writes hvg-demo.png and hvg-demo.svg.");
  sub->add_option("--out", args->out, "Folder for the pictures (default: the current folder)");
  sub->add_option("--map", args->map, "Another map (default: the bundled " + args->map + ")");
  sub->add_option("--start", args->start, "Start lattice point X,Y (default 41,156)");
  sub->add_option("--goal", args->goal, "Goal lattice point X,Y (default 252,233)");
  sub->add_option("--threads", args->threads, "HVG worker threads (0 = all cores)")
      ->check(CLI::Range(0u, 1024u));
  addRobotOptions(sub, &args->robot, false);
  sub->callback([args, action] { *action = [args] { return runDemo(*args); }; });
}

}  // namespace hvg::cli
