#include "hvg/search/theta_star.h"

#include "hvg/search/astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/geometry/line_of_sight.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {
constexpr double kSqrt2 = 1.41421356237309504880;
}  // namespace

AnyAngleLatticeSearch::AnyAngleLatticeSearch(const Grid& grid, bool lazy)
    : grid_(grid), lazy_(lazy) {
  const uint64_t v =
      static_cast<uint64_t>(grid.width() + 1) * static_cast<uint64_t>(grid.height() + 1);
  if (v * 2 >= std::numeric_limits<uint32_t>::max())
    throw Error("the grid is too large for Theta* (more than 2^31 lattice states)");
  vertexCount_ = static_cast<uint32_t>(v);
  states_.assign(static_cast<size_t>(v) * 2, State{});
}

uint32_t AnyAngleLatticeSearch::stateOf(int x, int y, int wedge) const {
  const uint32_t i = static_cast<uint32_t>(y) * static_cast<uint32_t>(grid_.width() + 1) +
                     static_cast<uint32_t>(x);
  return wedge == 1 ? vertexCount_ + i : i;
}

Vertex AnyAngleLatticeSearch::vertexOf(uint32_t state) const {
  const uint32_t i = state >= vertexCount_ ? state - vertexCount_ : state;
  const uint32_t w = static_cast<uint32_t>(grid_.width() + 1);
  return {static_cast<int32_t>(i % w), static_cast<int32_t>(i / w)};
}

int AnyAngleLatticeSearch::wedgeEntered(const Vertex& v, int64_t fromX, int64_t fromY) const {
  if (!grid_.isPinch(v.x, v.y)) return 0;
  const int w = pinchWedge(grid_.vertexMask(v.x, v.y), static_cast<double>(fromX),
                           static_cast<double>(fromY));
  return w < 0 ? 0 : w;
}

bool AnyAngleLatticeSearch::mayLeave(uint32_t s, int dx, int dy) const {
  if (s == start_) return true;
  const Vertex v = vertexOf(s);
  if (!grid_.isPinch(v.x, v.y)) return true;
  return pinchWedge(grid_.vertexMask(v.x, v.y), dx, dy) == wedgeOf(s);
}

bool AnyAngleLatticeSearch::before(const Entry& a, const Entry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.state < b.state;
}

void AnyAngleLatticeSearch::push(uint32_t state, double f, double g) {
  heap_.push_back({f, g, state});
  std::push_heap(heap_.begin(), heap_.end(),
                 [](const Entry& a, const Entry& b) { return before(b, a); });
}

AnyAngleLatticeSearch::Entry AnyAngleLatticeSearch::pop() {
  std::pop_heap(heap_.begin(), heap_.end(),
                [](const Entry& a, const Entry& b) { return before(b, a); });
  const Entry e = heap_.back();
  heap_.pop_back();
  return e;
}

SearchResult AnyAngleLatticeSearch::search(const Vertex& start, const Vertex& goal) {
  search_detail::checkEndpoint(grid_, start, "start", name());
  search_detail::checkEndpoint(grid_, goal, "goal", name());
  SearchResult result;
  if (start == goal) {
    result.found = true;
    result.path = {start};
    return result;
  }
  if (generation_ >= (std::numeric_limits<uint32_t>::max() >> 1) - 1) {
    for (State& s : states_) s.stamp = 0;
    generation_ = 0;
  }
  ++generation_;
  const uint32_t open = 2 * generation_;
  const uint32_t closed = open + 1;
  heap_.clear();

  auto h = [&](const Vertex& v) { return distance(v, goal); };
  start_ = stateOf(start.x, start.y, 0);
  states_[start_] = {0.0, start_, open};
  push(start_, h(start), 0.0);
  ++result.generated;

  uint32_t reached = 0;
  bool found = false;
  while (!heap_.empty()) {
    const Entry e = pop();
    State& cur = states_[e.state];
    if (cur.stamp == closed || e.g != cur.g) continue;
    const Vertex v = vertexOf(e.state);
    if (lazy_ && cur.parent != e.state) {
      // Check the assumed shortcut; fall back to the best expanded neighbour.
      const Vertex pv = vertexOf(cur.parent);
      if (!lineOfSight(grid_, pv, v) || !mayLeave(cur.parent, v.x - pv.x, v.y - pv.y)) {
        double best = std::numeric_limits<double>::infinity();
        uint32_t bestState = e.state;
        for (int d = 0; d < 8; ++d) {
          const Vertex n{v.x + kDirX[d], v.y + kDirY[d]};
          if (!grid_.contains(n) || !canMove(grid_, n, opposite(d))) continue;
          if (wedgeEntered(v, kDirX[d], kDirY[d]) != wedgeOf(e.state)) continue;
          for (int w = 0; w < (grid_.isPinch(n.x, n.y) ? 2 : 1); ++w) {
            const uint32_t ns = stateOf(n.x, n.y, w);
            if (states_[ns].stamp != closed || !mayLeave(ns, -kDirX[d], -kDirY[d])) continue;
            const double g = states_[ns].g + (isDiagonal(d) ? kSqrt2 : 1.0);
            if (g < best) {
              best = g;
              bestState = ns;
            }
          }
        }
        if (bestState == e.state) continue;  // unreachable by construction; never a bad path
        cur.parent = bestState;
        cur.g = best;
      }
    }
    cur.stamp = closed;
    ++result.expanded;
    if (v == goal) {
      reached = e.state;
      found = true;
      break;
    }
    const uint32_t pp = cur.parent;
    const Vertex pv = vertexOf(pp);
    for (int d = 0; d < 8; ++d) {
      if (!canMove(grid_, v, d) || !mayLeave(e.state, kDirX[d], kDirY[d])) continue;
      const Vertex n{v.x + kDirX[d], v.y + kDirY[d]};
      const int w = wedgeEntered(n, -kDirX[d], -kDirY[d]);
      const uint32_t ns = stateOf(n.x, n.y, w);
      State& next = states_[ns];
      if (next.stamp == closed) continue;
      double g = cur.g + (isDiagonal(d) ? kSqrt2 : 1.0);
      uint32_t parent = e.state;
      if (pp != e.state) {
        const double viaParent = states_[pp].g + distance(pv, n);
        // Neither choice can beat a state already this short (g(pp) + |pp n| is a lower bound
        // of both), so skip the line-of-sight test.
        if (next.stamp == open && !(viaParent < next.g)) continue;
        if (wedgeEntered(n, pv.x - n.x, pv.y - n.y) == w && mayLeave(pp, n.x - pv.x, n.y - pv.y) &&
            (lazy_ || lineOfSight(grid_, pv, n))) {
          g = viaParent;
          parent = pp;
        }
      }
      if (next.stamp == open && !(g < next.g)) continue;
      next = {g, parent, open};
      push(ns, g + h(n), g);
      ++result.generated;
    }
  }
  if (!found) return result;
  result.found = true;
  for (uint32_t s = reached;; s = states_[s].parent) {
    result.path.push_back(vertexOf(s));
    if (s == start_) break;
  }
  std::reverse(result.path.begin(), result.path.end());
  result.length = pathLength(result.path);
  return result;
}

}  // namespace hvg
