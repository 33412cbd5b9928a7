// Shared pieces of the hvg command line: argument checks, the planner and post-processor
// registry, number formatting. See docs/cli.md.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hvg/domain/grid.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/grid_search.h"

namespace hvg::cli {

/// Exit codes: 0 success, 1 bad input file (or any failure while running), 2 usage error,
/// 3 a result failed its own check (an invalid final path).
constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;
constexpr int kExitCheck = 3;

/// A command-line argument that is wrong (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "12,34" -> (12, 34). Throws UsageError naming the option if it is not two integers.
Vertex parseLatticePoint(const std::string& option, const std::string& text);
/// Throws UsageError if v is outside the map's closure or touches no free cell.
void checkQueryPoint(const Grid& grid, const Vertex& v, const std::string& option);

/// Planner names accepted by --planner (hvg::searchNames()).
std::vector<std::string> plannerNames();
/// Post-processor names accepted by --post: none, hvg, hvgplus, greedy, stringpull.
std::vector<std::string> postNames();
/// Throw UsageError listing the valid names if name is not one of them.
void checkPlannerName(const std::string& name);
void checkPostName(const std::string& name);
/// Throws UsageError for a pair that cannot work: stringpull takes a grid path (unit and diagonal
/// moves), which the any-angle planners (theta, lazytheta, anya) do not return.
void checkCombination(const std::string& planner, const std::string& post);
/// Throws UsageError unless w is a finite weight >= 1 (--weight).
void checkWeight(double w);
/// The method options that plan and scen share.
struct MethodArgs {
  std::string planner = "astar";
  std::string post = "hvg";
  unsigned threads = 0;
  double weight = 3.0;
};
/// Adds --planner, --post, --threads and --weight to a sub-command.
void addMethodOptions(CLI::App* sub, MethodArgs* args);
/// checkPlannerName, checkPostName, checkCombination and checkWeight on the options.
void checkMethod(const MethodArgs& m);

/// The search named name (checked with checkPlannerName).
std::unique_ptr<GridSearch> makePlanner(const std::string& name, const Grid& grid, double weight);

/// The result of one post-processing call.
struct PostOutcome {
  Path path;
  double micros = 0.0;
  bool isHvg = false;
  HvgStats stats;  ///< filled for hvg
  HvgGraph graph;  ///< filled for hvg when the graph is recorded
};

/// One post-processor, reusable across queries (the HVG engine keeps its thread pool). With
/// recordGraph, HVG runs twice: timed without recording, then again recording the graph (the
/// recording costs more than the algorithm; results are deterministic).
class PostProcessor {
 public:
  PostProcessor(std::string name, unsigned threads, bool recordGraph);
  const std::string& name() const { return name_; }
  PostOutcome run(const Grid& grid, const LatticePath& path);

 private:
  std::string name_;
  std::unique_ptr<HvgEngine> engine_;    // timed, records nothing
  std::unique_ptr<HvgEngine> recorder_;  // when the graph is wanted: a second, untimed run
  std::unique_ptr<HvgPlus> plus_;        // hvgplus (its own HVG engine)
};

/// The shortest decimal text that reads back as exactly x ("nan", "inf" for those).
std::string exact(double x);
/// x with `digits` decimals.
std::string fixed(double x, int digits);
/// The change from `from` to `to` in percent with a sign, e.g. "-4.81%" ("0.00%" when it rounds
/// to zero; "" if from <= 0).
std::string percentChange(double from, double to, int digits);
/// A duration in microseconds, e.g. "1234 µs" or "12.3 ms".
std::string micros(double us);
/// Joined with ", ".
std::string join(const std::vector<std::string>& items);

/// What a parsed subcommand runs; returns the exit code.
using Action = std::function<int()>;

/// The subcommands. Each adds itself to app; once parsed, it sets *action to run it.
void addPlanCommand(CLI::App& app, Action* action);
void addScenCommand(CLI::App& app, Action* action);
void addGenCommand(CLI::App& app, Action* action);
void addDemoCommand(CLI::App& app, Action* action);

}  // namespace hvg::cli
