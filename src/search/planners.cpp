#include "hvg/search/planners.h"

#include "hvg/search/anya.h"
#include "hvg/search/astar.h"
#include "hvg/search/jps.h"
#include "hvg/search/theta_star.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

struct SearchEntry {
  const char* name;
  std::unique_ptr<GridSearch> (*make)(const Grid& grid, double weight);
  bool anyAngle;  // returns turning points joined by any-angle segments, not a grid path
};

// The registry: one line per search, in the order searchNames() lists them.
const std::vector<SearchEntry>& registry() {
  static const std::vector<SearchEntry> entries = {
      {"astar",
       [](const Grid& g, double) -> std::unique_ptr<GridSearch> {
         return std::make_unique<AStar>(g, 1.0);
       },
       false},
      {"wastar",
       [](const Grid& g, double w) -> std::unique_ptr<GridSearch> {
         return std::make_unique<AStar>(g, w);
       },
       false},
      {"jps",
       [](const Grid& g, double) -> std::unique_ptr<GridSearch> {
         return std::make_unique<JumpPointSearch>(g);
       },
       false},
      {"theta",
       [](const Grid& g, double) -> std::unique_ptr<GridSearch> {
         return std::make_unique<ThetaStar>(g);
       },
       true},
      {"lazytheta",
       [](const Grid& g, double) -> std::unique_ptr<GridSearch> {
         return std::make_unique<LazyThetaStar>(g);
       },
       true},
      {"anya",
       [](const Grid& g, double) -> std::unique_ptr<GridSearch> {
         return std::make_unique<Anya>(g);
       },
       true},
  };
  return entries;
}

const SearchEntry& entry(const std::string& name) {
  for (const SearchEntry& e : registry())
    if (name == e.name) return e;
  std::string valid;
  for (const SearchEntry& e : registry())
    valid += (valid.empty() ? "" : ", ") + std::string(e.name);
  throw Error("unknown search \"" + name + "\"; valid searches: " + valid);
}

}  // namespace

std::unique_ptr<GridSearch> makeSearch(const std::string& name, const Grid& grid, double weight) {
  return entry(name).make(grid, weight);
}

bool isAnyAngleSearch(const std::string& name) { return entry(name).anyAngle; }

std::vector<std::string> searchNames() {
  std::vector<std::string> names;
  for (const SearchEntry& e : registry()) names.emplace_back(e.name);
  return names;
}

}  // namespace hvg
