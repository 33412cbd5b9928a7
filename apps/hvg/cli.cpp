#include "cli.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "hvg/post/post_processor.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"

namespace hvg::cli {

namespace {

bool parseInt(const std::string& text, int32_t* value) {
  size_t b = 0;
  size_t e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  if (b < e && text[b] == '+') ++b;
  if (b == e) return false;
  const char* first = text.data() + b;
  const char* last = text.data() + e;
  auto [ptr, ec] = std::from_chars(first, last, *value);
  return ec == std::errc() && ptr == last;
}

}  // namespace

Vertex parseLatticePoint(const std::string& option, const std::string& text) {
  const size_t comma = text.find(',');
  Vertex v;
  if (comma == std::string::npos || !parseInt(text.substr(0, comma), &v.x) ||
      !parseInt(text.substr(comma + 1), &v.y))
    throw UsageError(option + ": expected a lattice point X,Y (two integers, e.g. 12,34), got '" +
                     text + "'");
  return v;
}

void checkQueryPoint(const Grid& grid, const Vertex& v, const std::string& option) {
  const std::string where = option + " " + std::to_string(v.x) + "," + std::to_string(v.y);
  if (!grid.contains(v))
    throw UsageError(where + " is outside the map: lattice points run from 0,0 to " +
                     std::to_string(grid.width()) + "," + std::to_string(grid.height()));
  if (!grid.inFreeClosure(toPoint(v)))
    throw UsageError(where +
                     " touches no free cell (the cells around it are blocked or outside the map)");
}

std::vector<std::string> plannerNames() { return searchNames(); }

std::vector<std::string> postNames() { return postProcessorNames(); }

void checkPlannerName(const std::string& name) {
  const std::vector<std::string> names = plannerNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw UsageError("--planner: unknown planner '" + name + "'; valid planners: " + join(names));
}

void checkPostName(const std::string& name) {
  const std::vector<std::string> names = postNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw UsageError("--post: unknown post-processor '" + name +
                     "'; valid post-processors: " + join(names));
}

void checkCombination(const std::string& planner, const std::string& post) {
  if (!postProcessorNeedsGridPath(post) || !isAnyAngleSearch(planner)) return;
  std::vector<std::string> gridSearches;
  for (const std::string& name : searchNames())
    if (!isAnyAngleSearch(name)) gridSearches.push_back(name);
  throw UsageError("--post " + post + " takes a grid path (unit and diagonal moves), and " +
                   planner + " returns an any-angle path; use " + join(gridSearches) + " with it");
}

void checkWeight(double w) {
  if (!std::isfinite(w) || w < 1.0)
    throw UsageError("--weight: expected a finite number >= 1, got " + exact(w));
}

void addMethodOptions(CLI::App* sub, MethodArgs* args) {
  sub->add_option("--planner", args->planner,
                  "Grid search: " + join(plannerNames()) + " (default astar)");
  sub->add_option("--post", args->post, "Post-processor: " + join(postNames()) + " (default hvg)");
  sub->add_option("--threads", args->threads, "HVG worker threads (0 = all cores)")
      ->check(CLI::Range(0u, 1024u));
  sub->add_option("--weight", args->weight, "Weight of wastar (default 3)")
      ->check(CLI::Range(1.0, 1e9));
}

void checkMethod(const MethodArgs& m) {
  checkPlannerName(m.planner);
  checkPostName(m.post);
  checkCombination(m.planner, m.post);
  checkWeight(m.weight);
}

std::unique_ptr<GridSearch> makePlanner(const std::string& name, const Grid& grid, double weight) {
  checkPlannerName(name);
  return makeSearch(name, grid, weight);
}

PostStep::PostStep(const std::string& name, unsigned threads, bool recordGraph) {
  checkPostName(name);
  PostOptions options;
  options.hvg.threads = threads;
  timed = makePostProcessor(name, options);
  if (recordGraph && name == "hvg") {  // the picture shows HVG's graph
    options.hvg.recordGraph = true;
    recorder = makePostProcessor(name, options);
  }
}

PostResult PostStep::run(const Grid& grid, const LatticePath& path) {
  PostResult out = timed->run(grid, path);
  if (recorder) out.graph = recorder->run(grid, path).graph;
  return out;
}

std::string exact(double x) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string percentChange(double from, double to, int digits) {
  if (!(from > 0.0)) return "";
  double pct = (to - from) / from * 100.0;
  if (std::fabs(pct) < 0.5 * std::pow(10.0, -digits)) pct = 0.0;
  return (pct > 0 ? "+" : "") + fixed(pct, digits) + "%";
}

std::string micros(double us) {
  char buf[64];
  if (us < 100.0)
    std::snprintf(buf, sizeof buf, "%.1f µs", us);
  else
    std::snprintf(buf, sizeof buf, "%.0f µs", us);
  return buf;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += ", ";
    out += item;
  }
  return out.empty() ? std::string("(none)") : out;
}

}  // namespace hvg::cli
