#include "hvg/search/theta_star.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/search/lattice_search.h"
#include "hvg/util/error.h"

namespace hvg {

using namespace search_detail;

namespace {

// |a b| for lattice vertices: the square root of the exact integer sum, correctly rounded (as
// accurate as std::hypot, which is several times slower and the search's largest cost after
// the line of sight on open maps).
inline double latticeDistance(const Vertex& a, const Vertex& b) {
  const int64_t dx = static_cast<int64_t>(b.x) - a.x;
  const int64_t dy = static_cast<int64_t>(b.y) - a.y;
  return std::sqrt(static_cast<double>(dx * dx + dy * dy));
}

}  // namespace

AnyAngleLatticeSearch::AnyAngleLatticeSearch(const Grid& grid, bool lazy)
    : grid_(grid), lazy_(lazy) {
  checkVertexLimit(grid, lazy ? "lazytheta" : "theta", kMaxVerticesLog2);
}

Vertex AnyAngleLatticeSearch::vertexOf(uint32_t state) const {
  const uint32_t i = tables_.vertexOf(state);
  const uint32_t w = static_cast<uint32_t>(tables_.width + 1);
  return {static_cast<int32_t>(i % w), static_cast<int32_t>(i / w)};
}

int AnyAngleLatticeSearch::wedgeEntered(uint32_t v, int fromX, int fromY) const {
  const uint8_t m = tables_.mask[v];
  if (!isPinchMask(m)) return 0;
  const int w = pinchWedge(m, fromX, fromY);
  return w < 0 ? 0 : w;
}

bool AnyAngleLatticeSearch::mayLeave(uint32_t s, int dx, int dy) const {
  if (s == start_) return true;
  const uint8_t m = tables_.mask[tables_.vertexOf(s)];
  if (!isPinchMask(m)) return true;
  return pinchWedge(m, dx, dy) == tables_.wedgeOf(s);
}

SearchResult AnyAngleLatticeSearch::search(const Vertex& start, const Vertex& goal,
                                           const StopCondition& stop) {
  const InUseGuard busy(inUse_, name());
  SearchResult result;
  if (beginLatticeQuery(grid_, tables_, states_, start, goal, name(), result)) return result;
  states_.nextQuery();
  open_.clear();
  const int64_t row = tables_.width + 1;
  int64_t offset[8];
  for (int d = 0; d < 8; ++d) offset[d] = kDirX[d] + kDirY[d] * row;

  auto h = [&](const Vertex& v) { return latticeDistance(v, goal); };
  start_ = stateOf(tables_.index(start.x, start.y), 0);
  states_[start_] = {0.0, start_, 0};
  states_.setOpen(start_, 0);
  open_.push({h(start), 0.0, start_}, states_);
  ++result.generated;

  uint32_t reached = 0;
  bool found = false;
  while (!open_.empty()) {
    if (stop.poll(64)) {
      result.stopped = true;
      return result;
    }
    const RealEntry e = open_.pop(states_);
    State& cur = states_[e.node];
    const uint32_t vi = tables_.vertexOf(e.node);
    const Vertex v = vertexOf(e.node);
    if (lazy_ && cur.parent != e.node) {
      // Check the assumed shortcut; fall back to the best expanded neighbour.
      const Vertex pv = vertexOf(cur.parent);
      ++result.lineOfSightTests;
      if (!lineOfSight(grid_, pv, v) || !mayLeave(cur.parent, v.x - pv.x, v.y - pv.y)) {
        ++result.lineOfSightFailures;
        double best = std::numeric_limits<double>::infinity();
        uint32_t bestState = e.node;
        // The neighbours n = v + d with the move n -> v allowed: moves are symmetric (the same
        // cells decide both ways), so they are v's own moves, and none leaves the map.
        const bool pinch = isPinchMask(tables_.mask[vi]);
        const int wedge = tables_.wedgeOf(e.node);
        const uint8_t in = tables_.moves(vi);
        for (int d = 0; d < 8; ++d) {
          if (!((in >> d) & 1U)) continue;
          if (pinch && wedgeEntered(vi, kDirX[d], kDirY[d]) != wedge) continue;
          const uint32_t ni = vi + static_cast<uint32_t>(offset[d]);
          const bool pinchN = isPinchMask(tables_.mask[ni]);
          for (int w = 0; w < (pinchN ? 2 : 1); ++w) {
            const uint32_t ns = pinchN ? stateOf(ni, w) : ni;
            if (!states_.isClosed(ns) || (pinchN && !mayLeave(ns, -kDirX[d], -kDirY[d]))) continue;
            const double g = states_[ns].g + (isDiagonal(d) ? kSqrt2 : 1.0);
            if (g < best) {
              best = g;
              bestState = ns;
            }
          }
        }
        if (bestState == e.node) continue;  // unreachable by construction; never a bad path
        cur.parent = bestState;
        cur.g = best;
      }
    }
    states_.setClosed(e.node);
    ++result.expanded;
    if (v == goal) {
      reached = e.node;
      found = true;
      break;
    }
    const uint32_t pp = cur.parent;
    const Vertex pv = vertexOf(pp);
    const double ppg = states_[pp].g;
    const uint8_t moves = tables_.moves(vi);
    for (int d = 0; d < 8; ++d) {
      if (!((moves >> d) & 1U) || !mayLeave(e.node, kDirX[d], kDirY[d])) continue;
      const Vertex n{v.x + kDirX[d], v.y + kDirY[d]};
      const uint32_t ni = vi + static_cast<uint32_t>(offset[d]);
      const int w = wedgeEntered(ni, -kDirX[d], -kDirY[d]);
      const uint32_t ns = stateOf(ni, w);
      if (states_.isClosed(ns)) continue;
      const bool isOpen = states_.isOpen(ns);
      State& next = states_[ns];
      double g = cur.g + (isDiagonal(d) ? kSqrt2 : 1.0);
      uint32_t parent = e.node;
      if (pp != e.node) {
        const double viaParent = ppg + latticeDistance(pv, n);
        // Neither choice can beat a state already this short (g(pp) + |pp n| is a lower bound
        // of both), so skip the line-of-sight test.
        if (isOpen && !(viaParent < next.g)) continue;
        if (wedgeEntered(ni, pv.x - n.x, pv.y - n.y) == w && mayLeave(pp, n.x - pv.x, n.y - pv.y)) {
          bool visible = lazy_;
          if (!lazy_) {
            ++result.lineOfSightTests;
            visible = lineOfSight(grid_, pv, n);
            result.lineOfSightFailures += !visible;
          }
          if (visible) {
            g = viaParent;
            parent = pp;
          }
        }
      }
      if (isOpen && !(g < next.g)) continue;
      next.g = g;
      next.parent = parent;
      states_.setOpen(ns, 0);
      if (isOpen)
        open_.update({g + h(n), g, ns}, states_);
      else
        open_.push({g + h(n), g, ns}, states_);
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
