// How planMany scales with its workers (docs/benchmarks.md, "Batches"): a whole MovingAI
// scenario planned with jobs = 1, 2, 4, ... up to the cores, for each method, the settings
// alternated within each repetition so that a change of load hits all of them alike. Each run is
// a forked child process, so that its peak RSS is its own: the rows give wall time, queries per
// second, the child's CPU time, its peak RSS, its RSS before planning (process, map and
// scenario), and a hash of every final path, which must be the same for every job count.
// Usage: batch_bench [--map FILE.map] [--methods jps+hvg,astar+hvg] [--jobs 1,2,4]
//                    [--reps N] [--limit N] [--csv FILE]
//   default: street/512/Berlin_0_512 of HVG_SHARED_MAPS_DIR, jps+hvg and astar+hvg, jobs 1, 2,
//   4, ... up to the cores (at least 1 and 2), 3 repetitions, every query.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hvg/batch/plan_many.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"
#include "support/bench_support.h"

namespace {

struct Args {
  std::string map = std::string(HVG_SHARED_MAPS_DIR) + "/street/512/Berlin_0_512.map";
  std::vector<std::string> methods{"jps+hvg", "astar+hvg"};
  std::vector<unsigned> jobs;
  int reps = 3;
  size_t limit = 0;
  std::string csv;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<unsigned> defaultJobs() {
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  std::vector<unsigned> jobs;
  for (unsigned j = 1; j <= cores; j *= 2) jobs.push_back(j);
  if (jobs.back() != cores) jobs.push_back(cores);
  return jobs;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw hvg::Error("batch_bench: " + arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--map") {
      a.map = value;
    } else if (arg == "--methods") {
      a.methods = splitList(value);
    } else if (arg == "--jobs") {
      for (const std::string& j : splitList(value))
        a.jobs.push_back(static_cast<unsigned>(std::stoul(j)));
    } else if (arg == "--reps") {
      a.reps = std::stoi(value);
    } else if (arg == "--limit") {
      a.limit = std::stoul(value);
    } else if (arg == "--csv") {
      a.csv = value;
    } else {
      throw hvg::Error("batch_bench: unknown option " + arg);
    }
  }
  if (a.jobs.empty()) a.jobs = defaultJobs();
  return a;
}

// What a child reports through its pipe.
struct ChildReport {
  double wallSeconds = 0.0;
  long rssBeforeKb = 0;  // resident set before planning
  uint64_t pathHash = 0;
  size_t found = 0;
  size_t failed = 0;
};

long residentKb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  long resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// FNV-1a over every final path's coordinates and every found flag, in query order.
uint64_t hashResults(const std::vector<hvg::PlanResult>& results) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const hvg::PlanResult& r : results) {
    const unsigned char found = r.search.found;
    mix(&found, 1);
    for (const hvg::Point& p : r.post.path) {
      mix(&p.x, sizeof p.x);
      mix(&p.y, sizeof p.y);
    }
  }
  return h;
}

ChildReport planInChild(const hvg::Grid& grid, const std::vector<hvg::PlanQuery>& queries,
                        const hvg::PlanManyOptions& options) {
  ChildReport r;
  r.rssBeforeKb = residentKb();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<hvg::PlanResult> results = hvg::planMany(grid, queries, options);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.pathHash = hashResults(results);
  for (const hvg::PlanResult& x : results) {
    r.found += x.search.found;
    r.failed += !x.ok;
  }
  return r;
}

struct Measured {
  ChildReport report;
  double cpuSeconds = 0.0;
  long peakRssKb = 0;
};

// One run in a forked child; its rusage from wait4.
Measured measure(const hvg::Grid& grid, const std::vector<hvg::PlanQuery>& queries,
                 const hvg::PlanManyOptions& options) {
  int fds[2];
  if (pipe(fds) != 0) throw hvg::Error("batch_bench: pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw hvg::Error("batch_bench: fork failed");
  if (pid == 0) {
    close(fds[0]);
    const ChildReport r = planInChild(grid, queries, options);
    const bool ok = write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    _exit(ok ? 0 : 1);
  }
  close(fds[1]);
  Measured m;
  const bool got =
      read(fds[0], &m.report, sizeof m.report) == static_cast<ssize_t>(sizeof m.report);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw hvg::Error("batch_bench: a planning child failed");
  m.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  m.peakRssKb = usage.ru_maxrss;
  return m;
}

hvg::PlanManyOptions methodOptions(const std::string& method, unsigned jobs) {
  const size_t plus = method.find('+');
  if (plus == std::string::npos)
    throw hvg::Error("batch_bench: a method is SEARCH+POST, got " + method);
  hvg::PlanManyOptions o;
  o.search = method.substr(0, plus);
  o.post = method.substr(plus + 1);
  o.jobs = jobs;
  o.keepSearchPath = false;
  return o;
}

}  // namespace

int main(int argc, char** argv) try {
  const Args a = parseArgs(argc, argv);
  const hvg::Grid grid = hvg::readMovingAiMap(a.map);
  std::vector<hvg::PlanQuery> queries;
  for (const hvg::ScenarioQuery& q : hvg::readScenario(a.map + ".scen"))
    queries.push_back({{q.startX, q.startY}, {q.goalX, q.goalY}});
  if (a.limit > 0 && a.limit < queries.size()) queries.resize(a.limit);
  const std::string mapName = a.map.substr(a.map.find_last_of('/') + 1);

  std::unique_ptr<hvg::bench::CsvWriter> csv;
  if (!a.csv.empty())
    csv = std::make_unique<hvg::bench::CsvWriter>(
        a.csv,
        std::vector<std::string>{"map", "method", "jobs", "rep", "queries", "found", "wall_s",
                                 "queries_per_s", "cpu_s", "peak_rss_kb", "rss_before_kb",
                                 "path_hash"},
        "planMany on a whole scenario, one forked child per row (bench/batch_bench.cpp)");
  for (const auto& [key, value] : hvg::bench::machineDescription())
    std::printf("# %s: %s\n", key.c_str(), value.c_str());
  std::printf("%-10s %4s %4s %9s %10s %8s %10s %10s\n", "method", "jobs", "rep", "wall s",
              "queries/s", "cpu s", "peak MB", "before MB");

  std::map<std::string, uint64_t> hashOfMethod;  // every job count must give the same paths
  for (int rep = 0; rep < a.reps; ++rep)
    for (const std::string& method : a.methods)
      for (unsigned jobs : a.jobs) {
        const Measured m = measure(grid, queries, methodOptions(method, jobs));
        const ChildReport& r = m.report;
        const double qps = static_cast<double>(queries.size()) / r.wallSeconds;
        std::printf("%-10s %4u %4d %9.3f %10.1f %8.3f %10.1f %10.1f\n", method.c_str(), jobs, rep,
                    r.wallSeconds, qps, m.cpuSeconds, static_cast<double>(m.peakRssKb) / 1024,
                    static_cast<double>(r.rssBeforeKb) / 1024);
        std::fflush(stdout);
        if (r.failed > 0)
          throw hvg::Error("batch_bench: " + std::to_string(r.failed) + " queries failed");
        const auto [it, first] = hashOfMethod.emplace(method, r.pathHash);
        if (!first && it->second != r.pathHash)
          throw hvg::Error("batch_bench: " + method + " with " + std::to_string(jobs) +
                           " jobs gave other paths than before");
        if (csv)
          csv->row({mapName, method, std::to_string(jobs), std::to_string(rep),
                    std::to_string(queries.size()), std::to_string(r.found),
                    hvg::bench::CsvWriter::num(r.wallSeconds), hvg::bench::CsvWriter::num(qps),
                    hvg::bench::CsvWriter::num(m.cpuSeconds), std::to_string(m.peakRssKb),
                    std::to_string(r.rssBeforeKb), std::to_string(r.pathHash)});
      }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
