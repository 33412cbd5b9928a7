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
#include "hvg/post/post_processor.h"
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
/// Post-processor names accepted by --post (hvg::postProcessorNames()).
std::vector<std::string> postNames();
/// Throw UsageError listing the valid names if name is not one of them.
void checkPlannerName(const std::string& name);
void checkPostName(const std::string& name);
/// Throws UsageError for a pair that cannot work: a post-processor that takes grid paths only
/// (stringpull) after an any-angle planner (theta, lazytheta, anya).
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

/// The --post step, reusable across queries (the HVG engine keeps its thread pool). With
/// recordGraph and --post hvg, HVG runs twice: timed without recording, then again recording the
/// graph for the picture (the recording costs more than the algorithm; results are
/// deterministic).
struct PostStep {
  /// makePostProcessor(name) with HVG on `threads` threads (checkPostName first).
  PostStep(const std::string& name, unsigned threads, bool recordGraph);
  /// The timed run, with the recorder's graph when there is one.
  PostResult run(const Grid& grid, const LatticePath& path);

  std::unique_ptr<PostProcessor> timed;     ///< records nothing
  std::unique_ptr<PostProcessor> recorder;  ///< hvg with recordGraph, when the graph is wanted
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
