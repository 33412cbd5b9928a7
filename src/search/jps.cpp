#include "hvg/search/jps.h"

#include <algorithm>

#include "hvg/domain/lattice_moves.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

using search_detail::turnAllowed;

// The cell a diagonal direction points into, as a VertexCell bit.
constexpr uint8_t kDiagCell[8] = {0, kCellNE, 0, kCellNW, 0, kCellSW, 0, kCellSE};

inline bool cellBlocked(uint8_t mask, int diagDir) { return (mask & kDiagCell[diagDir & 7]) != 0; }

// Forced neighbours of a vertex entered by the straight move d (docs/search.md): on each side,
// the cell behind is blocked and the cell ahead is free.
inline uint8_t forcedDirs(uint8_t mask, int d) {
  uint8_t f = 0;
  if (cellBlocked(mask, d + 3) && !cellBlocked(mask, d + 1))
    f = static_cast<uint8_t>(f | (1U << ((d + 2) & 7)) | (1U << ((d + 1) & 7)));
  if (cellBlocked(mask, d + 5) && !cellBlocked(mask, d + 7))
    f = static_cast<uint8_t>(f | (1U << ((d + 6) & 7)) | (1U << ((d + 7) & 7)));
  return f;
}

// Bit k of A and B is the cell beside the lattice line before vertex k, bit k + 1 the cell after
// it (A on one side, B on the other). Moving up, vertex v stops the scan if a side turns from
// blocked to free (a forced neighbour) or both cells ahead are blocked (no move on). Returns the
// first such v >= from; the blocked border guarantees one.
int scanUp(const uint64_t* a, const uint64_t* b, size_t words, int from) {
  size_t w = static_cast<size_t>(from) >> 6;
  uint64_t keep = ~uint64_t{0} << (from & 63);
  for (;; ++w, keep = ~uint64_t{0}) {
    const uint64_t aw = a[w];
    const uint64_t bw = b[w];
    const uint64_t an = w + 1 < words ? a[w + 1] : ~uint64_t{0};
    const uint64_t bn = w + 1 < words ? b[w + 1] : ~uint64_t{0};
    const uint64_t a1 = (aw >> 1) | (an << 63);  // bit k: cell after vertex k
    const uint64_t b1 = (bw >> 1) | (bn << 63);
    const uint64_t stop = ((aw & ~a1) | (bw & ~b1) | (a1 & b1)) & keep;
    if (stop) return static_cast<int>((w << 6) + static_cast<size_t>(__builtin_ctzll(stop)));
  }
}

// Moving down: the cell behind vertex k is bit k + 1, the cell ahead bit k. Returns the last
// stopping v <= from.
int scanDown(const uint64_t* a, const uint64_t* b, size_t words, int from) {
  size_t w = static_cast<size_t>(from) >> 6;
  uint64_t keep = ~uint64_t{0} >> (63 - (from & 63));
  for (;; --w, keep = ~uint64_t{0}) {
    const uint64_t aw = a[w];
    const uint64_t bw = b[w];
    const uint64_t an = w + 1 < words ? a[w + 1] : ~uint64_t{0};
    const uint64_t bn = w + 1 < words ? b[w + 1] : ~uint64_t{0};
    const uint64_t a1 = (aw >> 1) | (an << 63);
    const uint64_t b1 = (bw >> 1) | (bn << 63);
    const uint64_t stop = ((a1 & ~aw) | (b1 & ~bw) | (aw & bw)) & keep;
    if (stop) return static_cast<int>((w << 6) + 63 - static_cast<size_t>(__builtin_clzll(stop)));
  }
}

inline int sign(int v) { return (v > 0) - (v < 0); }

int directionOf(int dx, int dy) {
  for (int d = 0; d < 8; ++d)
    if (kDirX[d] == dx && kDirY[d] == dy) return d;
  return -1;
}

}  // namespace

JumpPointSearch::JumpPointSearch(const Grid& grid) : grid_(grid), tables_(grid) {
  nodes_.resize(static_cast<size_t>(tables_.vertexCount()) + 1);
}

void JumpPointSearch::nextGeneration() {
  if (generation_ >= 0x7FFFFFFEU) {
    for (Node& n : nodes_) n.stamp = 0;
    generation_ = 0;
  }
  ++generation_;
}

JumpPointSearch::Jump JumpPointSearch::jumpStraight(int x, int y, int dir) const {
  // The move from (x, y) in dir is allowed (checked by the caller).
  Jump j;
  int stop = 0;
  switch (dir) {
    case kE:
      stop = scanUp(grid_.rowBits(y), grid_.rowBits(y - 1), grid_.rowWords(), x + 1);
      if (goal_.y == y && goal_.x > x && goal_.x <= stop) stop = goal_.x;
      j.x = stop;
      j.y = y;
      j.steps = stop - x;
      break;
    case kW:
      stop = scanDown(grid_.rowBits(y), grid_.rowBits(y - 1), grid_.rowWords(), x - 1);
      if (goal_.y == y && goal_.x < x && goal_.x >= stop) stop = goal_.x;
      j.x = stop;
      j.y = y;
      j.steps = x - stop;
      break;
    case kN:
      stop = scanUp(grid_.columnBits(x - 1), grid_.columnBits(x), grid_.columnWords(), y + 1);
      if (goal_.x == x && goal_.y > y && goal_.y <= stop) stop = goal_.y;
      j.x = x;
      j.y = stop;
      j.steps = stop - y;
      break;
    case kS:
      stop = scanDown(grid_.columnBits(x - 1), grid_.columnBits(x), grid_.columnWords(), y - 1);
      if (goal_.x == x && goal_.y < y && goal_.y >= stop) stop = goal_.y;
      j.x = x;
      j.y = stop;
      j.steps = y - stop;
      break;
    default:
      return j;
  }
  if (j.x == goal_.x && j.y == goal_.y) {
    j.found = true;
    return j;
  }
  // A stop with a forced neighbour is a jump point, unless it is a pinch: a straight line
  // entering a pinch can leave it only backwards (docs/search.md), a dead end.
  const uint8_t m = tables_.mask[tables_.index(j.x, j.y)];
  j.found = !isPinchMask(m) && forcedDirs(m, dir) != 0;
  return j;
}

JumpPointSearch::Jump JumpPointSearch::jumpDiagonal(int x, int y, int dir) const {
  // The move from (x, y) in dir is allowed (checked by the caller).
  const int dx = kDirX[dir];
  const int dy = kDirY[dir];
  const int horizontal = dx > 0 ? kE : kW;
  const int vertical = dy > 0 ? kN : kS;
  Jump j;
  for (int steps = 1;; ++steps) {
    x += dx;
    y += dy;
    if (x == goal_.x && y == goal_.y) return Jump{true, x, y, steps};
    const uint32_t v = tables_.index(x, y);
    const uint8_t m = tables_.mask[v];
    // A diagonal entering a pinch can leave it only backwards: a dead end.
    if (isPinchMask(m)) return j;
    const uint8_t mv = tables_.moves[v];
    if (((mv >> horizontal) & 1U) && jumpStraight(x, y, horizontal).found)
      return Jump{true, x, y, steps};
    if (((mv >> vertical) & 1U) && jumpStraight(x, y, vertical).found)
      return Jump{true, x, y, steps};
    if (!((mv >> dir) & 1U)) return j;
  }
}

SearchResult JumpPointSearch::search(const Vertex& start, const Vertex& goal) {
  search_detail::checkEndpoint(grid_, start, "start", name());
  search_detail::checkEndpoint(grid_, goal, "goal", name());
  SearchResult result;
  if (start == goal) {
    result.found = true;
    result.path = {start};
    return result;
  }
  goal_ = goal;
  nextGeneration();
  const uint32_t open = 2 * generation_;
  const uint32_t closed = open + 1;
  const uint32_t vcount = tables_.vertexCount();
  const uint32_t row = static_cast<uint32_t>(tables_.width + 1);
  const auto before = [](const Entry& a, const Entry& b) {
    const int c = compareOctileFiltered(a.f, b.f, {a.fs, a.fd}, {b.fs, b.fd});
    if (c != 0) return c < 0;
    const int cg = compareOctileFiltered(a.g, b.g, {a.gs, a.gd}, {b.gs, b.gd});
    if (cg != 0) return cg > 0;
    return a.node < b.node;
  };
  const auto cmp = [&before](const Entry& a, const Entry& b) { return before(b, a); };
  heap_.clear();
  const auto push = [&](uint32_t node, int32_t gs, int32_t gd, int x, int y) {
    const OctileLength h = octileDistance(Vertex{x, y}, goal);
    const int32_t fs = gs + static_cast<int32_t>(h.straight);
    const int32_t fd = gd + static_cast<int32_t>(h.diagonal);
    heap_.push_back(Entry{fs + fd * kSqrt2, gs + gd * kSqrt2, fs, fd, gs, gd, node});
    std::push_heap(heap_.begin(), heap_.end(), cmp);
    ++result.generated;
  };

  const uint32_t s = tables_.index(start.x, start.y);
  if (isPinchMask(tables_.mask[s])) {
    nodes_[s] = Node{0, 0, s, open, kStartWedge0};
    nodes_[vcount] = Node{0, 0, vcount, open, kStartWedge1};
    push(s, 0, 0, start.x, start.y);
    push(vcount, 0, 0, start.x, start.y);
  } else {
    nodes_[s] = Node{0, 0, s, open, kStartAll};
    push(s, 0, 0, start.x, start.y);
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
    const uint32_t v = top.node == vcount ? s : top.node;
    const int x = static_cast<int>(v % row);
    const int y = static_cast<int>(v / row);
    if (x == goal.x && y == goal.y) {
      goalNode = top.node;
      break;
    }
    const uint8_t m = tables_.mask[v];
    const uint8_t dir = n.dir;
    uint8_t dirs = 0;
    if (dir >= kStartAll) {
      dirs = 0xFF;
      if (dir != kStartAll)
        for (int d = 0; d < 8; ++d)
          if (pinchWedge(m, kDirX[d], kDirY[d]) != dir - kStartWedge0)
            dirs = static_cast<uint8_t>(dirs & ~(1U << d));
    } else if (isDiagonal(dir)) {
      dirs = static_cast<uint8_t>((1U << dir) | (1U << ((dir + 1) & 7)) | (1U << ((dir + 7) & 7)));
    } else {
      dirs = static_cast<uint8_t>((1U << dir) | forcedDirs(m, dir));
    }
    dirs &= tables_.moves[v];
    for (int d = 0; d < 8; ++d) {
      if (!((dirs >> d) & 1U)) continue;
      if (dir < kStartAll && !turnAllowed(m, dir, d)) continue;
      const Jump j = isDiagonal(d) ? jumpDiagonal(x, y, d) : jumpStraight(x, y, d);
      if (!j.found) continue;
      const uint32_t id = tables_.index(j.x, j.y);
      Node& nb = nodes_[id];
      const int32_t gs = top.gs + (isDiagonal(d) ? 0 : j.steps);
      const int32_t gd = top.gd + (isDiagonal(d) ? j.steps : 0);
      if (nb.stamp == closed) continue;
      if (nb.stamp == open && compareOctile({gs, gd}, {nb.gs, nb.gd}) >= 0) continue;
      nb = Node{gs, gd, top.node, open, static_cast<uint8_t>(d)};
      push(id, gs, gd, j.x, j.y);
    }
  }
  if (goalNode == UINT32_MAX) return result;

  // Jump points, goal to start, then every vertex between them.
  std::vector<Vertex> jumps;
  for (uint32_t id = goalNode;; id = nodes_[id].parent) {
    const uint32_t v = id == vcount ? s : id;
    jumps.push_back(Vertex{static_cast<int32_t>(v % row), static_cast<int32_t>(v / row)});
    if (nodes_[id].parent == id) break;
  }
  std::reverse(jumps.begin(), jumps.end());
  result.found = true;
  result.path.push_back(jumps.front());
  for (size_t i = 1; i < jumps.size(); ++i) {
    const Vertex a = jumps[i - 1];
    const Vertex b = jumps[i];
    const int dx = sign(b.x - a.x);
    const int dy = sign(b.y - a.y);
    const int steps = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    if (directionOf(dx, dy) < 0 ||
        (dx != 0 && dy != 0 && std::abs(b.x - a.x) != std::abs(b.y - a.y)))
      throw Error("jps: internal error: jump points are not on one lattice line");
    for (int k = 1; k <= steps; ++k) result.path.push_back(Vertex{a.x + k * dx, a.y + k * dy});
  }
  const Node& g = nodes_[goalNode];
  result.length = OctileLength{g.gs, g.gd}.value();
  return result;
}

}  // namespace hvg
