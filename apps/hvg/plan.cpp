// hvg plan: one query on a map.
#include <iostream>
#include <memory>

#include "cli.h"
#include "hvg/io/image.h"
#include "output.h"
#include "query.h"
#include "robot.h"

namespace hvg::cli {

namespace {

struct PlanArgs : MethodArgs {
  std::string map;
  std::string start;
  std::string goal;
  std::string startWorld;
  std::string goalWorld;
  std::string svg;
  std::string png;
  bool json = false;
  int threshold = 128;
  bool invert = false;
  RobotArgs robot;
};

// One end of the query: --start X,Y (a lattice point) or --start-world X,Y (metres); the world
// form is described in *world.
Vertex queryEnd(const RobotMap& robot, const std::string& name, const std::string& lattice,
                const std::string& metres, std::string* world) {
  if (lattice.empty() == metres.empty())
    throw UsageError("give " + name + " X,Y (a lattice point) or " + name +
                     "-world X,Y (metres, for a map.yaml), one of the two");
  Vertex v;
  if (metres.empty()) {
    v = parseLatticePoint(name, lattice);
  } else {
    const WorldQueryPoint p = worldQueryPoint(robot, name + "-world", metres);
    v = p.lattice;
    *world += describeWorldPoint(p, name.substr(2));
  }
  checkRobotQueryPoint(robot, v, metres.empty() ? name : name + "-world " + metres + " ->");
  return v;
}

int runPlan(const PlanArgs& a) {
  checkMethod(a);
  ImageOptions image;
  image.threshold = a.threshold;
  image.darkIsBlocked = !a.invert;
  const RobotMap robot = loadRobotMap(a.map, image, a.robot);
  const Grid& grid = robot.grid;
  std::string world;
  const Vertex start = queryEnd(robot, "--start", a.start, a.startWorld, &world);
  const Vertex goal = queryEnd(robot, "--goal", a.goal, a.goalWorld, &world);

  std::unique_ptr<GridSearch> search = makePlanner(a.planner, grid, a.weight);
  PostStep post(a.post, a.threads, !a.svg.empty() || !a.png.empty());
  const QueryRun run = runQuery(grid, *search, post, start, goal);
  const QueryNames names{
      a.map, a.planner == "wastar" ? "wastar(w=" + exact(a.weight) + ")" : a.planner, a.post};

  PictureGeometry picture;
  OutputFiles files;
  if (!a.svg.empty()) picture = drawQuery(robot, names, run, files.stage(a.svg), true);
  if (!a.png.empty()) picture = drawQuery(robot, names, run, files.stage(a.png), false);
  files.commit();
  if (a.json) {
    nlohmann::ordered_json j = queryJson(grid, names, run);
    if (!a.svg.empty()) j["svg"] = a.svg;
    if (!a.png.empty()) j["png"] = a.png;
    if (!a.svg.empty() || !a.png.empty()) j["picture"] = pictureJson(picture);
    addRobotJson(robot, run.finalPath, run.finalLength, j);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << describeQuery(grid, names, run);
    std::cout << world;
    std::cout << describeRobot(robot, run.finalPath, run.finalLength);
    if (!a.svg.empty()) std::cout << "svg      " << a.svg << "\n";
    if (!a.png.empty()) std::cout << "png      " << a.png << "\n";
  }
  if (run.search.found && !run.check.valid()) {
    std::cerr << "hvg plan: error: the final path is invalid: " << run.check.message << "\n";
    return kExitCheck;
  }
  return 0;
}

}  // namespace

void addPlanCommand(CLI::App& app, Action* action) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand(
      "plan", "Plan one query: search a grid path, post-process it, report lengths and times.");
  sub->add_option("--map", args->map,
                  "Map file: MovingAI .map, ROS map_server map.yaml, or a PNG/PGM/PPM image")
      ->required();
  sub->add_option("--start", args->start, "Start lattice point X,Y (cell corners, 0..W, 0..H)");
  sub->add_option("--goal", args->goal, "Goal lattice point X,Y");
  sub->add_option("--start-world", args->startWorld,
                  "map.yaml: start X,Y in metres in the map's frame, instead of --start (the "
                  "nearest lattice point is planned from)");
  sub->add_option("--goal-world", args->goalWorld,
                  "map.yaml: goal X,Y in metres, instead of --goal");
  addMethodOptions(sub, args.get());
  sub->add_option("--svg", args->svg, "Write a picture as SVG");
  sub->add_option("--png", args->png, "Write a picture as PNG");
  sub->add_flag("--json", args->json, "Print the report and both paths as JSON");
  sub->add_option("--threshold", args->threshold,
                  "Images: grey level (0..255) below which a pixel is dark (default 128)")
      ->check(CLI::Range(0, 255));
  sub->add_flag("--invert", args->invert,
                "Images: light pixels are obstacles instead of dark ones");
  addRobotOptions(sub, &args->robot, true);
  sub->callback([args, action] { *action = [args] { return runPlan(*args); }; });
}

}  // namespace hvg::cli
