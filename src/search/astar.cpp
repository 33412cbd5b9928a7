#include "hvg/search/astar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hvg/util/error.h"

namespace hvg {

using namespace search_detail;

AStar::AStar(const Grid& grid, double weight) : grid_(grid), weight_(weight) {
  if (!std::isfinite(weight) || weight < 1.0)
    throw Error("astar: weight must be a finite number >= 1, got " + std::to_string(weight));
  checkVertexLimit(grid, weight == 1.0 ? "astar" : "wastar", kMaxVerticesLog2);
}

SearchResult AStar::search(const Vertex& start, const Vertex& goal, const StopCondition& stop) {
  const InUseGuard busy(inUse_, name());
  SearchResult result;
  if (beginLatticeQuery(grid_, tables_, nodes_, start, goal, name(), result)) return result;
  LatticeExpansion expansion(tables_);
  const uint32_t goalNode =
      weight_ == 1.0 ? runOctileSearch(expansion, tables_, nodes_, open_, start, goal, result, stop)
                     : runLatticeSearch(expansion, tables_, nodes_, weightedOpen_, start, goal,
                                        weight_, result, stop);
  if (goalNode == kUnreachable) return result;

  result.found = true;
  const uint32_t row = static_cast<uint32_t>(tables_.width + 1);
  for (uint32_t id = goalNode;;) {
    const uint32_t v = tables_.vertexOf(id);
    result.path.push_back(Vertex{static_cast<int32_t>(v % row), static_cast<int32_t>(v / row)});
    const uint8_t tag = nodes_.tag(id);
    if (tag == kStartTag) break;
    id = expansion.parentOf(id, tag);
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace hvg
