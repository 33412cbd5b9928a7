#include "hvg/post/string_pull.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/post/greedy.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

struct Cell {
  int x = 0;
  int y = 0;
};
bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }

int64_t cross(const Vertex& a, const Vertex& b, const Vertex& c) {
  return static_cast<int64_t>(b.x - a.x) * (c.y - a.y) -
         static_cast<int64_t>(b.y - a.y) * (c.x - a.x);
}

bool edgeAdjacent(const Cell& a, const Cell& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) == 1;
}

// A sequence of distinct, edge-adjacent cells; appending a cell already in it cuts the loop.
class Corridor {
 public:
  void append(const Cell& c) {
    const auto it = at_.find(key(c));
    if (it != at_.end()) {
      for (size_t i = it->second + 1; i < cells_.size(); ++i) at_.erase(key(cells_[i]));
      cells_.resize(it->second + 1);
      return;
    }
    at_[key(c)] = cells_.size();
    cells_.push_back(c);
  }
  bool empty() const { return cells_.empty(); }
  const Cell& back() const { return cells_.back(); }
  const std::vector<Cell>& cells() const { return cells_; }

 private:
  static int64_t key(const Cell& c) {
    return (static_cast<int64_t>(c.y) << 32) ^ static_cast<int64_t>(static_cast<uint32_t>(c.x));
  }
  std::vector<Cell> cells_;
  std::unordered_map<int64_t, size_t> at_;
};

// The quadrant of cell c around vertex v (0 NE, 1 NW, 2 SW, 3 SE, counter-clockwise), or -1.
int quadrant(const Vertex& v, const Cell& c) {
  if (c.x == v.x && c.y == v.y) return 0;
  if (c.x == v.x - 1 && c.y == v.y) return 1;
  if (c.x == v.x - 1 && c.y == v.y - 1) return 2;
  if (c.x == v.x && c.y == v.y - 1) return 3;
  return -1;
}
Cell quadrantCell(const Vertex& v, int q) {
  switch (q & 3) {
    case 0:
      return {v.x, v.y};
    case 1:
      return {v.x - 1, v.y};
    case 2:
      return {v.x - 1, v.y - 1};
    default:
      return {v.x, v.y - 1};
  }
}

// The portal from cell a into the edge-adjacent cell b: its left and right ends seen from a.
void portal(const Cell& a, const Cell& b, Vertex& left, Vertex& right) {
  if (b.x == a.x + 1) {
    left = {b.x, a.y + 1};
    right = {b.x, a.y};
  } else if (b.x == a.x - 1) {
    left = {a.x, a.y};
    right = {a.x, a.y + 1};
  } else if (b.y == a.y + 1) {
    left = {a.x, b.y};
    right = {a.x + 1, b.y};
  } else {
    left = {a.x + 1, a.y};
    right = {a.x, a.y};
  }
}

struct Pulled {
  std::vector<Vertex> points;
  std::vector<size_t> portals;  // per point: the portal whose end it is (0 for s, n for g)
};

// The simple stupid funnel (Lee and Preparata's funnel, in Mononen's formulation), with exact
// integer orientation tests. Portal i (1..n-1) joins cells i-1 and i; portal n is the goal.
Pulled funnel(const Vertex& s, const Vertex& g, const std::vector<Cell>& cells) {
  const size_t n = cells.size();
  auto ends = [&](size_t i, Vertex& l, Vertex& r) {
    if (i >= n) {
      l = r = g;
    } else {
      portal(cells[i - 1], cells[i], l, r);
    }
  };
  Pulled out;
  out.points.push_back(s);
  out.portals.push_back(0);
  Vertex apex = s, left = s, right = s;
  size_t li = 0, ri = 0;
  for (size_t i = 1; i <= n; ++i) {
    Vertex l, r;
    ends(i, l, r);
    if (cross(apex, right, r) >= 0) {
      if (apex == right || cross(apex, left, r) < 0) {
        right = r;
        ri = i;
      } else {
        out.points.push_back(left);
        out.portals.push_back(li);
        apex = right = left;
        ri = li;
        i = li;
        continue;
      }
    }
    if (cross(apex, left, l) <= 0) {
      if (apex == left || cross(apex, right, l) > 0) {
        left = l;
        li = i;
      } else {
        out.points.push_back(right);
        out.portals.push_back(ri);
        apex = left = right;
        li = ri;
        i = ri;
        continue;
      }
    }
  }
  out.points.push_back(g);
  out.portals.push_back(n);
  // Drop repeated and collinear points (the string runs straight through them).
  Pulled clean;
  for (size_t k = 0; k < out.points.size(); ++k) {
    const Vertex& p = out.points[k];
    if (!clean.points.empty() && clean.points.back() == p) continue;
    while (clean.points.size() >= 2) {
      const Vertex& a = clean.points[clean.points.size() - 2];
      const Vertex& b = clean.points.back();
      if (cross(a, b, p) != 0) break;
      const int64_t dot = static_cast<int64_t>(b.x - a.x) * (p.x - b.x) +
                          static_cast<int64_t>(b.y - a.y) * (p.y - b.y);
      if (dot < 0) break;  // turns back: keep
      clean.points.pop_back();
      clean.portals.pop_back();
    }
    clean.points.push_back(p);
    clean.portals.push_back(out.portals[k]);
  }
  return clean;
}

}  // namespace

Path stringPull(const Grid& grid, const Path& path) {
  return post_detail::stringPullUntil(grid, path, StopCondition{});
}

Path post_detail::stringPullUntil(const Grid& grid, const Path& path, const StopCondition& stop) {
  using namespace post_detail;
  requireValid(grid, path, "stringPull");
  Path input = withoutRepeats(path);  // not const: may be returned, by move
  if (input.size() <= 2) return input;

  // The corridor of the cells the path visits.
  Corridor corridor;
  auto add = [&](const Vertex& v, const Cell& c) {
    if (corridor.empty()) {
      corridor.append(c);
      return;
    }
    const Cell last = corridor.back();
    if (last == c) return;
    if (!edgeAdjacent(last, c)) {  // diagonal around v: go through a free side cell
      const Cell a{last.x, c.y}, b{c.x, last.y};
      if (grid.free(a.x, a.y))
        corridor.append(a);
      else if (grid.free(b.x, b.y))
        corridor.append(b);
      else
        throw Error("stringPull: the path squeezes through the pinch (" + std::to_string(v.x) +
                    ", " + std::to_string(v.y) + ")");
    }
    corridor.append(c);
  };
  for (size_t i = 0; i + 1 < input.size(); ++i) {
    const Point& a = input[i];
    const Point& b = input[i + 1];
    if (!isLattice(a) || !isLattice(b))
      throw Error("stringPull: segment " + std::to_string(i) +
                  " does not join lattice points; string pulling takes a grid path");
    const Vertex va = toVertex(a), vb = toVertex(b);
    const int dx = vb.x - va.x, dy = vb.y - va.y;
    if (dx != 0 && dy != 0 && std::abs(dx) != std::abs(dy))
      throw Error("stringPull: segment " + std::to_string(i) +
                  " is not horizontal, vertical or diagonal; string pulling takes a grid path");
    const int steps = std::max(std::abs(dx), std::abs(dy));
    const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
    for (int k = 0; k < steps; ++k) {
      const Vertex v{va.x + k * sx, va.y + k * sy};
      Cell c;
      if (sx != 0 && sy != 0) {
        c = {sx > 0 ? v.x : v.x - 1, sy > 0 ? v.y : v.y - 1};
      } else {
        Cell one, two;  // the two cells beside the unit edge
        if (sy == 0) {
          one = {sx > 0 ? v.x : v.x - 1, v.y};
          two = {one.x, v.y - 1};
        } else {
          one = {v.x - 1, sy > 0 ? v.y : v.y - 1};
          two = {v.x, one.y};
        }
        const bool f1 = grid.free(one.x, one.y), f2 = grid.free(two.x, two.y);
        if (f1 && f2 && !corridor.empty()) {
          const Cell last = corridor.back();
          c = (last == two ||
               (edgeAdjacent(last, two) && !(last == one || edgeAdjacent(last, one))))
                  ? two
                  : one;
        } else {
          c = f1 ? one : two;
        }
      }
      add(v, c);
    }
  }

  const Vertex s = toVertex(input.front()), g = toVertex(input.back());
  std::vector<Cell> cells = corridor.cells();
  Pulled pulled = funnel(s, g, cells);
  const size_t maxRounds = 4 * cells.size() + 64;
  for (size_t round = 0; round < maxRounds && !stop(); ++round) {
    // Re-route the corridor around vertices with four free cells where the string turns, from
    // the goal back so the indices before each change stay put.
    std::vector<Cell> next = cells;
    size_t limit = cells.size();
    bool changed = false;
    for (size_t j = pulled.points.size() - 1; j-- > 1;) {
      const Vertex& v = pulled.points[j];
      if (cross(pulled.points[j - 1], v, pulled.points[j + 1]) == 0) continue;
      const size_t k = pulled.portals[j];
      if (k == 0 || k >= cells.size()) continue;
      size_t i0 = k - 1, j0 = k;
      if (quadrant(v, cells[i0]) < 0 || quadrant(v, cells[j0]) < 0) continue;
      while (i0 > 0 && quadrant(v, cells[i0 - 1]) >= 0) --i0;
      while (j0 + 1 < cells.size() && quadrant(v, cells[j0 + 1]) >= 0) ++j0;
      if (j0 >= limit) continue;  // overlaps a change made this round
      const int q0 = quadrant(v, cells[i0]);
      const int qEnd = quadrant(v, cells[j0]);
      const int step = ((quadrant(v, cells[i0 + 1]) - q0) & 3) == 1 ? 1 : -1;
      std::vector<Cell> around;
      bool free = true;
      for (int q = q0 - step; ((q - qEnd) & 3) != 0; q -= step) {
        const Cell c = quadrantCell(v, q);
        if (grid.blocked(c.x, c.y)) {
          free = false;
          break;
        }
        around.push_back(c);
      }
      if (!free) continue;  // the string wraps an obstacle corner here: a real turn
      std::vector<Cell> rerouted(next.begin(), next.begin() + static_cast<std::ptrdiff_t>(i0) + 1);
      rerouted.insert(rerouted.end(), around.begin(), around.end());
      rerouted.insert(rerouted.end(), next.begin() + static_cast<std::ptrdiff_t>(j0), next.end());
      next.swap(rerouted);
      limit = i0;
      changed = true;
    }
    if (!changed) break;
    Corridor c2;
    for (const Cell& c : next) c2.append(c);
    cells = c2.cells();
    pulled = funnel(s, g, cells);
  }

  Path out;
  out.reserve(pulled.points.size());
  for (const Vertex& v : pulled.points) out.push_back(toPoint(v));
  if (!validatePath(grid, out).valid() || !isNotLonger(out, input)) return input;
  return out;
}

}  // namespace hvg
