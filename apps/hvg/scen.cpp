// hvg scen: every query of a MovingAI scenario, with CSV and path output.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "cli.h"
#include "hvg/batch/plan_many.h"
#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "output.h"
#include "robot.h"

namespace hvg::cli {

namespace {

struct ScenArgs : MethodArgs {
  std::string map;
  std::string scen;
  long long limit = 0;
  unsigned jobs = 0;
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

// The queries of the scenario that are planned: all of the first `total`, except those whose
// start or goal the robot's inflation blocked (tooClose).
struct Batch {
  std::string scen;                     // the file
  std::vector<ScenarioQuery> scenario;  // its queries
  size_t total = 0;                     // how many of them are run (--limit)
  std::vector<bool> tooClose;           // per query of the first total
  std::vector<PlanQuery> queries;       // the planned ones, in order
};

Batch readBatch(const ScenArgs& a, const RobotMap& robot) {
  Batch b;
  b.scen = a.scen;
  b.scenario = readScenario(a.scen);
  checkScenarioOnMap(b.scenario, robot, a.scen);
  const size_t limit = static_cast<size_t>(a.limit);
  b.total = limit > 0 && limit < b.scenario.size() ? limit : b.scenario.size();
  for (size_t i = 0; i < b.total; ++i) {
    const ScenarioQuery& q = b.scenario[i];
    const Vertex start{q.startX, q.startY};
    const Vertex goal{q.goalX, q.goalY};
    const bool close = robot.radiusCells > 0.0 && (!robot.grid.inFreeClosure(toPoint(start)) ||
                                                   !robot.grid.inFreeClosure(toPoint(goal)));
    b.tooClose.push_back(close);
    if (!close) b.queries.push_back({start, goal});
  }
  return b;
}

// The jobs planMany runs: --jobs (0 = one per core), never more than the queries.
unsigned jobCount(const ScenArgs& a, size_t queries) {
  const unsigned jobs = a.jobs != 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<size_t>(jobs, std::max<size_t>(queries, 1)));
}

// --threads 0: every core for the HVG engine of a single job, else one thread per job's engine
// (the jobs use the cores).
PlanManyOptions planOptions(const ScenArgs& a, unsigned jobs) {
  PlanManyOptions o;
  o.search = a.planner;
  o.weight = a.weight;
  o.post = a.post;
  o.jobs = jobs;
  o.postOptions.hvg.threads = a.threads != 0 || jobs == 1 ? a.threads : 1;
  o.checkPaths = true;
  return o;
}

struct Totals {
  size_t found = 0, invalid = 0, longer = 0, returnedInput = 0, rejected = 0, tooClose = 0;
  size_t firstInvalid = 0;
  std::string firstInvalidReason;
  double octileSum = 0.0, gridSum = 0.0, finalSum = 0.0, searchMicros = 0.0, postMicros = 0.0;
};

void addUp(const PlanResult& r, const ScenarioQuery& q, size_t i, Totals& t) {
  t.searchMicros += r.searchMicros;
  if (!r.search.found) return;
  ++t.found;
  t.octileSum += q.optimalLength;
  t.gridSum += r.search.length;
  t.finalSum += r.post.length;
  t.postMicros += r.post.micros;
  if (r.post.length > r.search.length * (1 + 1e-12)) ++t.longer;
  t.returnedInput += r.post.hasHvgStats && r.post.hvg.returnedInput;
  t.rejected += r.post.hasHvgStats && r.post.hvg.outputRejected;
  if (!r.check.valid() && t.invalid++ == 0) {
    t.firstInvalid = i;
    t.firstInvalidReason = r.check.message;
  }
}

void writeCsvRow(std::ostream& csv, size_t i, const ScenarioQuery& q, const PlanResult* r) {
  csv << i << ',' << q.startX << ',' << q.startY << ',' << q.goalX << ',' << q.goalY << ','
      << exact(q.optimalLength) << ',';
  if (r == nullptr) {  // too close to an obstacle for the robot
    csv << ",,0,,\n";
    return;
  }
  if (r->search.found)
    csv << exact(r->search.length) << ',' << exact(r->post.length) << ',' << r->post.path.size();
  else
    csv << ",,0";
  csv << ',' << fixed(r->searchMicros, 1) << ',' << fixed(r->post.micros, 1) << '\n';
}

void writePathLine(std::ostream& paths, const PlanResult* r) {
  if (r == nullptr) {
    paths << "blocked\n";
  } else if (!r->search.found) {
    paths << "nopath\n";
  } else {
    const Path& p = r->post.path;
    for (size_t k = 0; k < p.size(); ++k)
      paths << (k ? " " : "") << exact(p[k].x) << ' ' << exact(p[k].y);
    paths << '\n';
  }
}

// A query that failed fails the command (exit 1), naming the first (its index in the scenario).
void throwFirstError(const Batch& b, const std::vector<PlanResult>& results) {
  for (size_t i = 0, k = 0; i < b.total; ++i)
    if (!b.tooClose[i] && !results[k++].ok)
      throw Error(b.scen + ": query " + std::to_string(i) + ": " + results[k - 1].error);
}

void printSummary(const ScenArgs& a, const RobotMap& robot, const Batch& b, const Totals& t,
                  double wallSeconds, unsigned jobs) {
  const Grid& grid = robot.grid;
  std::cout << "scenario  " << a.scen << ": " << b.total << " of " << b.scenario.size()
            << " queries on " << a.map << " (" << grid.width() << " x " << grid.height() << ")\n";
  std::cout << "methods   " << a.planner << " + " << a.post << "\n";
  if (robot.radiusCells > 0.0)
    std::cout << "robot     disc of radius " << exact(robot.radiusCells) << " cells: " << t.tooClose
              << " queries skipped (start or goal closer than the radius to an obstacle)\n";
  std::cout << "found     " << t.found << " of " << b.total - t.tooClose << "\n";
  if (t.found > 0) {
    std::cout << "length    sums: octile optimum " << fixed(t.octileSum, 3) << ", grid path "
              << fixed(t.gridSum, 3) << ", final " << fixed(t.finalSum, 3) << " ("
              << percentChange(t.gridSum, t.finalSum, 3) << " vs grid)\n";
    std::cout << "time      search " << fixed(t.searchMicros / 1e6, 3) << " s (mean "
              << micros(t.searchMicros / static_cast<double>(b.total)) << "), post "
              << fixed(t.postMicros / 1e6, 3) << " s (mean "
              << micros(t.postMicros / static_cast<double>(t.found)) << ")\n";
    std::cout << "check     " << t.found - t.invalid << " of " << t.found
              << " final paths valid (validatePath); " << t.longer
              << " longer than their grid path\n";
    if (a.post == "hvg")
      std::cout << "hvg       " << t.returnedInput << " returned their input unchanged ("
                << t.rejected << " because the graph's path failed validatePath)\n";
  }
  std::cout << "wall      " << fixed(wallSeconds, 3) << " s on " << jobs << " job"
            << (jobs == 1 ? "" : "s") << ", "
            << fixed(wallSeconds > 0 ? static_cast<double>(b.queries.size()) / wallSeconds : 0.0, 1)
            << " queries/s\n";
  if (!a.csv.empty()) std::cout << "csv       " << a.csv << "\n";
  if (!a.paths.empty()) std::cout << "paths     " << a.paths << "\n";
}

int runScen(const ScenArgs& a) {
  checkMethod(a);
  const RobotMap robot = loadRobotMap(a.map, {}, a.robot);
  const Batch b = readBatch(a, robot);
  OutputFiles files;
  std::ofstream csv;
  std::ofstream paths;
  if (!a.csv.empty()) {
    csv = files.open(a.csv);
    csv << "index,sx,sy,gx,gy,octile,grid_length,final_length,vertices,search_us,post_us\n";
  }
  if (!a.paths.empty()) paths = files.open(a.paths);

  const unsigned jobs = jobCount(a, b.queries.size());
  PlanManyOptions options = planOptions(a, jobs);
  Progress progress(b.total, isatty(STDERR_FILENO) != 0);
  const size_t skipped = b.total - b.queries.size();
  options.progress = [&progress, skipped](size_t finished) { progress.update(skipped + finished); };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<PlanResult> results = planMany(robot.grid, b.queries, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (b.queries.empty()) progress.update(b.total);
  throwFirstError(b, results);

  Totals t;
  for (size_t i = 0, k = 0; i < b.total; ++i) {
    const PlanResult* r = b.tooClose[i] ? nullptr : &results[k++];
    if (r == nullptr)
      ++t.tooClose;
    else
      addUp(*r, b.scenario[i], i, t);
    if (csv.is_open()) writeCsvRow(csv, i, b.scenario[i], r);
    if (paths.is_open()) writePathLine(paths, r);
  }
  if (csv.is_open()) closeWritten(csv, a.csv);
  if (paths.is_open()) closeWritten(paths, a.paths);
  files.commit();
  printSummary(a, robot, b, t, wall, jobs);
  if (t.invalid > 0) {
    std::cerr << "hvg scen: error: " << t.invalid << " final paths are invalid; the first, query "
              << t.firstInvalid << ": " << t.firstInvalidReason << "\n";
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
  sub->add_option("--map", args->map,
                  "Map file: MovingAI .map or PNG/PGM/PPM image (y down from the top row), or ROS "
                  "map_server map.yaml (y up from the bottom row, as ROS)")
      ->required();
  sub->add_option("--scen", args->scen,
                  "MovingAI .scen file for the map; its cells (x, y) are used as they are, so a "
                  "scenario written for an image (y down) is flipped on the image's map.yaml")
      ->required();
  addMethodOptions(sub, args.get());
  sub->add_option("--jobs", args->jobs,
                  "Queries planned at once, each job with its own search and post-processor "
                  "(0 = one per core; the outputs do not depend on it)")
      ->check(CLI::Range(0u, 1024u));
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
