#include "hvg/search/astar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {
constexpr double kSqrt2 = 1.41421356237309504880;
}  // namespace

double OctileLength::value() const {
  return static_cast<double>(straight) + static_cast<double>(diagonal) * kSqrt2;
}

int compareOctile(const OctileLength& a, const OctileLength& b) {
  const int64_t ds = a.straight - b.straight;
  const int64_t dd = a.diagonal - b.diagonal;
  // The sign of ds + dd * sqrt2; sqrt2 is irrational, so it is zero only if both are.
  if (dd == 0) return (ds > 0) - (ds < 0);
  if (ds == 0) return (dd > 0) - (dd < 0);
  if ((ds > 0) == (dd > 0)) return ds > 0 ? 1 : -1;
  const uint64_t s2 =
      static_cast<uint64_t>(ds < 0 ? -ds : ds) * static_cast<uint64_t>(ds < 0 ? -ds : ds);
  const uint64_t d = static_cast<uint64_t>(dd < 0 ? -dd : dd);
  const uint64_t d2 = 2 * d * d;
  // ds and dd have opposite signs: the one with the larger square decides.
  if (ds > 0) return s2 > d2 ? 1 : -1;
  return d2 > s2 ? 1 : -1;
}

OctileLength octileDistance(const Vertex& a, const Vertex& b) {
  const int64_t dx = std::abs(static_cast<int64_t>(b.x) - a.x);
  const int64_t dy = std::abs(static_cast<int64_t>(b.y) - a.y);
  const int64_t lo = std::min(dx, dy);
  return {std::max(dx, dy) - lo, lo};
}

namespace search_detail {

LatticeTables::LatticeTables(const Grid& grid) : width(grid.width()), height(grid.height()) {
  // Two nodes per vertex and move counts below 2^31 keep every index and exact comparison safe.
  const uint64_t vertices = static_cast<uint64_t>(width + 1) * static_cast<uint64_t>(height + 1);
  if (vertices > (uint64_t{1} << 29))
    throw Error("grid search: the " + std::to_string(width) + " x " + std::to_string(height) +
                " grid has more than 2^29 lattice vertices");
  mask.resize(vertices);
  moves.resize(vertices);
  for (int y = 0; y <= height; ++y)
    for (int x = 0; x <= width; ++x) {
      const uint32_t i = index(x, y);
      mask[i] = grid.vertexMask(x, y);
      uint8_t m = 0;
      for (int d = 0; d < 8; ++d)
        if (canMove(grid, Vertex{x, y}, d)) m = static_cast<uint8_t>(m | (1U << d));
      moves[i] = m;
    }
}

bool turnAllowed(uint8_t mask, int arrived, int leave) {
  if (!isPinchMask(mask)) return true;
  const int back = opposite(arrived);
  return pinchWedge(mask, kDirX[back], kDirY[back]) == pinchWedge(mask, kDirX[leave], kDirY[leave]);
}

int arrivalWedge(uint8_t mask, int arrived) {
  const int back = opposite(arrived);
  return pinchWedge(mask, kDirX[back], kDirY[back]);
}

void checkEndpoint(const Grid& grid, const Vertex& v, const char* which, const char* searchName) {
  const std::string where = "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ")";
  if (!grid.contains(v))
    throw Error(std::string(searchName) + ": " + which + " " + where + " is outside the map's " +
                "lattice [0, " + std::to_string(grid.width()) + "] x [0, " +
                std::to_string(grid.height()) + "]");
  if (grid.vertexMask(v.x, v.y) == (kCellSW | kCellSE | kCellNW | kCellNE))
    throw Error(std::string(searchName) + ": " + which + " " + where + " touches no free cell");
}

}  // namespace search_detail

using search_detail::arrivalWedge;
using search_detail::turnAllowed;

AStar::AStar(const Grid& grid, double weight) : grid_(grid), weight_(weight), tables_(grid) {
  if (!std::isfinite(weight) || weight < 1.0)
    throw Error("astar: weight must be a finite number >= 1, got " + std::to_string(weight));
  nodes_.resize(2 * static_cast<size_t>(tables_.vertexCount()));
}

void AStar::nextGeneration() {
  if (generation_ >= 0x7FFFFFFEU) {
    for (Node& n : nodes_) n.stamp = 0;
    generation_ = 0;
  }
  ++generation_;
}

bool AStar::before(const Entry& a, const Entry& b) const {
  if (weight_ == 1.0) {
    const int c = compareOctileFiltered(a.f, b.f, {a.fs, a.fd}, {b.fs, b.fd});
    if (c != 0) return c < 0;
  } else if (a.f != b.f) {
    return a.f < b.f;
  }
  const int c = compareOctileFiltered(a.g, b.g, {a.gs, a.gd}, {b.gs, b.gd});
  if (c != 0) return c > 0;  // larger g first
  return a.node < b.node;
}

SearchResult AStar::search(const Vertex& start, const Vertex& goal) {
  search_detail::checkEndpoint(grid_, start, "start", name());
  search_detail::checkEndpoint(grid_, goal, "goal", name());
  SearchResult result;
  if (start == goal) {
    result.found = true;
    result.path = {start};
    return result;
  }
  nextGeneration();
  const uint32_t open = 2 * generation_;
  const uint32_t closed = open + 1;
  const uint32_t vcount = tables_.vertexCount();
  const uint32_t row = static_cast<uint32_t>(tables_.width + 1);
  const auto heuristic = [&](int x, int y) { return octileDistance(Vertex{x, y}, goal); };
  int64_t offset[8];
  for (int d = 0; d < 8; ++d) offset[d] = kDirX[d] + static_cast<int64_t>(kDirY[d]) * row;
  const auto cmp = [this](const Entry& a, const Entry& b) { return before(b, a); };
  heap_.clear();

  const auto push = [&](uint32_t node, int32_t gs, int32_t gd, int x, int y) {
    const OctileLength h = heuristic(x, y);
    Entry e;
    e.fs = gs + static_cast<int32_t>(h.straight);
    e.fd = gd + static_cast<int32_t>(h.diagonal);
    e.g = gs + gd * kSqrt2;
    e.f = weight_ == 1.0 ? e.fs + e.fd * kSqrt2 : e.g + weight_ * h.value();
    e.gs = gs;
    e.gd = gd;
    e.node = node;
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), cmp);
    ++result.generated;
  };

  const uint32_t s = tables_.index(start.x, start.y);
  const uint8_t smask = tables_.mask[s];
  const int startNodes = isPinchMask(smask) ? 2 : 1;
  for (int w = 0; w < startNodes; ++w) {
    const uint32_t id = s + static_cast<uint32_t>(w) * vcount;
    nodes_[id] = Node{0, 0, id, open};
    push(id, 0, 0, start.x, start.y);
  }

  uint32_t goalNode = UINT32_MAX;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Entry top = heap_.back();
    heap_.pop_back();
    Node& n = nodes_[top.node];
    if (n.stamp == closed || n.gs != top.gs || n.gd != top.gd) continue;  // stale entry
    n.stamp = closed;
    ++result.expanded;
    const uint32_t v = top.node >= vcount ? top.node - vcount : top.node;
    const int x = static_cast<int>(v % row);
    const int y = static_cast<int>(v / row);
    if (x == goal.x && y == goal.y) {
      goalNode = top.node;
      break;
    }
    const uint8_t m = tables_.mask[v];
    const bool pinch = isPinchMask(m);
    // The wedge this node stands for, and the direction it was entered by.
    const int wedge = top.node >= vcount ? 1 : 0;
    const uint32_t parent = n.parent;
    const uint32_t pv = parent >= vcount ? parent - vcount : parent;
    const bool isStart = parent == top.node;
    int arrived = -1;
    if (pinch && !isStart) {
      const int px = static_cast<int>(pv % row);
      const int py = static_cast<int>(pv / row);
      for (int d = 0; d < 8; ++d)
        if (px + kDirX[d] == x && py + kDirY[d] == y) arrived = d;
    }
    const uint8_t moves = tables_.moves[v];
    for (int d = 0; d < 8; ++d) {
      if (!(moves & (1U << d))) continue;
      if (pinch) {
        const int wd = pinchWedge(m, kDirX[d], kDirY[d]);
        if (wd != wedge) continue;
        if (!isStart && !turnAllowed(m, arrived, d)) continue;
      }
      const int nx = x + kDirX[d];
      const int ny = y + kDirY[d];
      const uint32_t u = v + static_cast<uint32_t>(offset[d]);
      const uint8_t um = tables_.mask[u];
      uint32_t id = u;
      if (isPinchMask(um) && arrivalWedge(um, d) == 1) id += vcount;
      Node& nb = nodes_[id];
      const int32_t gs = top.gs + (isDiagonal(d) ? 0 : 1);
      const int32_t gd = top.gd + (isDiagonal(d) ? 1 : 0);
      if (nb.stamp == closed) continue;
      if (nb.stamp == open && compareOctile({gs, gd}, {nb.gs, nb.gd}) >= 0) continue;
      nb = Node{gs, gd, top.node, open};
      push(id, gs, gd, nx, ny);
    }
  }
  if (goalNode == UINT32_MAX) return result;

  result.found = true;
  for (uint32_t id = goalNode;; id = nodes_[id].parent) {
    const uint32_t v = id >= vcount ? id - vcount : id;
    result.path.push_back(Vertex{static_cast<int32_t>(v % row), static_cast<int32_t>(v / row)});
    if (nodes_[id].parent == id) break;
  }
  std::reverse(result.path.begin(), result.path.end());
  const Node& g = nodes_[goalNode];
  result.length = OctileLength{g.gs, g.gd}.value();
  return result;
}

}  // namespace hvg
