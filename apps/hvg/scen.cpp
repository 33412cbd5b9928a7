// hvg scen: every query of a MovingAI scenario, with CSV and path output.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "output.h"
#include "query.h"
#include "robot.h"

namespace hvg::cli {

namespace {

struct ScenArgs : MethodArgs {
  std::string map;
  std::string scen;
  long long limit = 0;
  std::string csv;
  std::string paths;
  RobotArgs robot;
};

// A one-line progress bar on stderr, redrawn at most every 100 ms.
class Progress {
 public:
  Progress(size_t total, bool enabled) : total_(total), enabled_(enabled) {}
  void update(size_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done != total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 40;
    const int filled = total_ == 0 ? width : static_cast<int>(done * width / total_);
    std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), ' ').c_str(), done, total_);
    if (done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  size_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

int runScen(const ScenArgs& a) {
  checkMethod(a);
  const RobotMap robot = loadRobotMap(a.map, {}, a.robot);
  const Grid& grid = robot.grid;
  std::vector<ScenarioQuery> queries = readScenario(a.scen);
  checkScenario(queries, robot.original, a.scen);
  const size_t limit = static_cast<size_t>(a.limit);
  const size_t total = limit > 0 && limit < queries.size() ? limit : queries.size();

  OutputFiles files;
  std::ofstream csv;
  std::ofstream paths;
  if (!a.csv.empty()) {
    csv = files.open(a.csv);
    csv << "index,sx,sy,gx,gy,octile,grid_length,final_length,vertices,search_us,post_us\n";
  }
  if (!a.paths.empty()) paths = files.open(a.paths);

  std::unique_ptr<GridSearch> search = makePlanner(a.planner, grid, a.weight);
  PostProcessor post(a.post, a.threads, false);
  Progress progress(total, isatty(STDERR_FILENO) != 0);

  size_t found = 0;
  size_t invalid = 0;
  size_t longer = 0;
  size_t returnedInput = 0;
  size_t rejected = 0;
  size_t firstInvalid = 0;
  size_t tooClose = 0;  // start or goal inside the robot's inflation
  std::string firstInvalidReason;
  double octileSum = 0.0;
  double gridSum = 0.0;
  double finalSum = 0.0;
  double searchMicros = 0.0;
  double postMicros = 0.0;
  for (size_t i = 0; i < total; ++i) {
    const ScenarioQuery& q = queries[i];
    const Vertex start{q.startX, q.startY};
    const Vertex goal{q.goalX, q.goalY};
    if (robot.radiusCells > 0.0 &&
        (!grid.inFreeClosure(toPoint(start)) || !grid.inFreeClosure(toPoint(goal)))) {
      ++tooClose;
      if (csv.is_open())
        csv << i << ',' << q.startX << ',' << q.startY << ',' << q.goalX << ',' << q.goalY << ','
            << exact(q.optimalLength) << ",,,0,,\n";
      if (paths.is_open()) paths << "blocked\n";
      progress.update(i + 1);
      continue;
    }
    const QueryRun run = runQuery(grid, *search, post, start, goal);
    searchMicros += run.searchMicros;
    if (run.search.found) {
      ++found;
      octileSum += q.optimalLength;
      gridSum += run.search.length;
      finalSum += run.finalLength;
      postMicros += run.post.micros;
      if (run.finalLength > run.search.length * (1 + 1e-12)) ++longer;
      returnedInput += run.post.isHvg && run.post.stats.returnedInput;
      rejected += run.post.isHvg && run.post.stats.outputRejected;
      if (!run.check.valid() && invalid++ == 0) {
        firstInvalid = i;
        firstInvalidReason = run.check.message;
      }
    }
    if (csv.is_open()) {
      csv << i << ',' << q.startX << ',' << q.startY << ',' << q.goalX << ',' << q.goalY << ','
          << exact(q.optimalLength) << ',';
      if (run.search.found)
        csv << exact(run.search.length) << ',' << exact(run.finalLength) << ','
            << run.finalPath.size();
      else
        csv << ",,0";
      csv << ',' << fixed(run.searchMicros, 1) << ',' << fixed(run.post.micros, 1) << '\n';
    }
    if (paths.is_open()) {
      if (!run.search.found) {
        paths << "nopath\n";
      } else {
        for (size_t k = 0; k < run.finalPath.size(); ++k)
          paths << (k ? " " : "") << exact(run.finalPath[k].x) << ' ' << exact(run.finalPath[k].y);
        paths << '\n';
      }
    }
    progress.update(i + 1);
  }
  if (csv.is_open()) closeWritten(csv, a.csv);
  if (paths.is_open()) closeWritten(paths, a.paths);
  files.commit();

  std::cout << "scenario  " << a.scen << ": " << total << " of " << queries.size() << " queries on "
            << a.map << " (" << grid.width() << " x " << grid.height() << ")\n";
  std::cout << "methods   " << a.planner << " + " << a.post << "\n";
  if (robot.radiusCells > 0.0)
    std::cout << "robot     disc of radius " << exact(robot.radiusCells) << " cells: " << tooClose
              << " queries skipped (start or goal closer than the radius to an obstacle)\n";
  std::cout << "found     " << found << " of " << total - tooClose << "\n";
  if (found > 0) {
    std::cout << "length    sums: octile optimum " << fixed(octileSum, 3) << ", grid path "
              << fixed(gridSum, 3) << ", final " << fixed(finalSum, 3) << " ("
              << percentChange(gridSum, finalSum, 3) << " vs grid)\n";
    std::cout << "time      search " << fixed(searchMicros / 1e6, 3) << " s (mean "
              << micros(searchMicros / static_cast<double>(total)) << "), post "
              << fixed(postMicros / 1e6, 3) << " s (mean "
              << micros(postMicros / static_cast<double>(found)) << ")\n";
    std::cout << "check     " << found - invalid << " of " << found
              << " final paths valid (validatePath); " << longer
              << " longer than their grid path\n";
    if (a.post == "hvg")
      std::cout << "hvg       " << returnedInput << " returned their input unchanged (" << rejected
                << " because the graph's path failed validatePath)\n";
  }
  if (!a.csv.empty()) std::cout << "csv       " << a.csv << "\n";
  if (!a.paths.empty()) std::cout << "paths     " << a.paths << "\n";
  if (invalid > 0) {
    std::cerr << "hvg scen: error: " << invalid << " final paths are invalid; the first, query "
              << firstInvalid << ": " << firstInvalidReason << "\n";
    return kExitCheck;
  }
  return 0;
}

}  // namespace

void addScenCommand(CLI::App& app, Action* action) {
  auto args = std::make_shared<ScenArgs>();
  CLI::App* sub = app.add_subcommand(
      "scen",
      "Run every query of a MovingAI scenario (start and goal: the top-left corner of "
      "each scenario cell, the lattice vertex (x, y)).");
  sub->add_option("--map", args->map, "MovingAI .map file")->required();
  sub->add_option("--scen", args->scen, "MovingAI .scen file for the map")->required();
  addMethodOptions(sub, args.get());
  sub->add_option("--limit", args->limit, "Only the first K queries (0 = all)")
      ->check(CLI::Range(0LL, 1000000000LL));
  sub->add_option("--csv", args->csv,
                  "Write one CSV row per query: index,sx,sy,gx,gy,octile,grid_length,"
                  "final_length,vertices,search_us,post_us");
  sub->add_option("--paths", args->paths,
                  "Write one line per query: x1 y1 x2 y2 ... of the final path, nopath, or "
                  "blocked (--radius: the start or goal is too close to an obstacle)");
  addRobotOptions(sub, &args->robot, false);
  sub->callback([args, action] { *action = [args] { return runScen(*args); }; });
}

}  // namespace hvg::cli
