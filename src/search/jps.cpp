#include "hvg/search/jps.h"

#include <algorithm>

#include "hvg/domain/lattice_moves.h"
#include "hvg/search/lattice_search.h"
#include "hvg/util/error.h"

namespace hvg {

using namespace search_detail;

namespace {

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

// A straight ray along a lattice line, between two lines of cells A and B (a row or column of
// cells each side). Vertex k has
// cell k - 1 behind it and cell k ahead (moving up). Moving up, vertex k stops the ray if a side
// turns from blocked to free (a forced neighbour) or both cells ahead are blocked (no move on).
// Returns the first such k >= from; the blocked outside guarantees one. One read of cells
// base - 1 .. base + 62 per line decides vertices base .. base + 62.
constexpr uint64_t kLow63 = ~uint64_t{0} >> 1;

int scanUp(const Grid::LineView& a, const Grid::LineView& b, int from) {
  for (int base = from;; base += 63) {
    const uint64_t a0 = a.word(base - 1);  // bit k: the cell behind vertex base + k
    const uint64_t b0 = b.word(base - 1);
    const uint64_t a1 = a0 >> 1;  // bit k: the cell ahead of it (k < 63)
    const uint64_t b1 = b0 >> 1;
    const uint64_t stop = ((a0 & ~a1) | (b0 & ~b1) | (a1 & b1)) & kLow63;
    if (stop) return base + __builtin_ctzll(stop);
  }
}

// Moving down: the cell behind vertex k is cell k, the cell ahead cell k - 1. Returns the last
// stopping k <= from.
int scanDown(const Grid::LineView& a, const Grid::LineView& b, int from) {
  for (int base = from - 62;; base -= 63) {
    const uint64_t a0 = a.word(base - 1);  // bit k: the cell ahead of vertex base + k
    const uint64_t b0 = b.word(base - 1);
    const uint64_t a1 = a0 >> 1;  // bit k: the cell behind it (k < 63)
    const uint64_t b1 = b0 >> 1;
    const uint64_t stop = ((a1 & ~a0) | (b1 & ~b0) | (a0 & b0)) & kLow63;
    if (stop) return base + 63 - __builtin_clzll(stop);
  }
}

// v(k) = g(k) | (p(k) & v(k + 1)) for the 64 bits of a word, with v(64) = carry: a
// parallel prefix (Kogge-Stone) over the word; positions past the word propagate the carry.
uint64_t fillDown(uint64_t g, uint64_t p, bool carry) {
  for (int s = 1; s < 64; s *= 2) {
    g |= p & (g >> s);
    p &= (p >> s) | (~uint64_t{0} << (64 - s));
  }
  return g | (carry ? p : 0);
}

// v(k) = g(k) | (p(k) & v(k - 1)), with v(-1) = carry.
uint64_t fillUp(uint64_t g, uint64_t p, bool carry) {
  for (int s = 1; s < 64; s *= 2) {
    g |= p & (g << s);
    p &= (p << s) | ((uint64_t{1} << s) - 1);
  }
  return g | (carry ? p : 0);
}

// The rays of one lattice line between the lines of cells a and b (as scanUp / scanDown see
// them) with vertices 0 .. n: up[k] (moving up) and down[k] (moving down) for vertex k. Moving
// up, vertex x's ray hits a jump point iff its move is allowed (cells x of a and b not both
// blocked) and its first stop k > x is a forced vertex that is no pinch; v(x), "the first stop
// above x is a jump point", is g(x) = [x + 1 is a jump point] if x + 1 stops the ray, else
// v(x + 1). Moving down mirrors it.
void lineRays(const Grid::LineView& a, const Grid::LineView& b, int n, uint64_t* up,
              uint64_t* down) {
  const int words = n / 64 + 1;
  bool carry = false;
  for (int w = words - 1; w >= 0; --w) {
    const int base = w * 64;  // bit k: vertex base + k, ahead of it vertex base + k + 1
    const uint64_t a0 = a.word(base), a1 = a.word(base + 1);  // cells x, x + 1
    const uint64_t b0 = b.word(base), b1 = b.word(base + 1);
    const uint64_t forced = (a0 & ~a1) | (b0 & ~b1);
    const uint64_t stops = forced | (a1 & b1);
    const uint64_t pinch = (a0 & b1 & ~a1 & ~b0) | (a1 & b0 & ~a0 & ~b1);
    const uint64_t v = fillDown(forced & ~pinch, ~stops, carry);
    carry = (v & 1U) != 0;
    up[w] = v & ~(a0 & b0);
  }
  carry = false;
  for (int w = 0; w < words; ++w) {
    const int base = w * 64;  // bit k: vertex base + k, ahead of it vertex base + k - 1
    const uint64_t a1 = a.word(base - 1), a2 = a.word(base - 2);  // cells x - 1, x - 2
    const uint64_t b1 = b.word(base - 1), b2 = b.word(base - 2);
    const uint64_t forced = (a1 & ~a2) | (b1 & ~b2);
    const uint64_t stops = forced | (a2 & b2);
    const uint64_t pinch = (a2 & b1 & ~a1 & ~b2) | (a1 & b2 & ~a2 & ~b1);
    const uint64_t v = fillUp(forced & ~pinch, ~stops, carry);
    carry = (v >> 63) != 0;
    down[w] = v & ~(a1 & b1);
  }
}

inline int sign(int v) { return (v > 0) - (v < 0); }

int directionOf(int dx, int dy) {
  for (int d = 0; d < 8; ++d)
    if (kDirX[d] == dx && kDirY[d] == dy) return d;
  return -1;
}

constexpr uint8_t kStartAll = kStartTag;
constexpr uint8_t kStartWedge0 = kStartTag + 1;
constexpr uint8_t kStartWedge1 = kStartTag + 2;

// JPS's successors (warthog's jps_expansion_policy): the jump points reached from a node by
// the pruned set of moves; docs/search.md derives the rules for the corner lattice.
class JpsExpansion {
 public:
  JpsExpansion(const Grid& grid, const LatticeTables& tables, const JumpRays& rays,
               const Vertex& goal)
      : grid_(grid), tables_(tables), rays_(rays), goal_(goal) {}

  template <class Relax>
  void start(uint32_t s, Relax& relax) {
    const int x = static_cast<int>(s % static_cast<uint32_t>(tables_.width + 1));
    const int y = static_cast<int>(s / static_cast<uint32_t>(tables_.width + 1));
    if (isPinchMask(tables_.mask[s])) {
      relax(s, 0, 0, kStartWedge0, x, y, s);
      const uint32_t second = tables_.node(s, 1);
      relax(second, 0, 0, kStartWedge1, x, y, second);
    } else {
      relax(s, 0, 0, kStartAll, x, y, s);
    }
  }

  template <class Relax>
  void expand(uint32_t node, uint32_t v, int x, int y, OctileCost g, uint8_t dir, Relax& relax) {
    const uint8_t m = tables_.mask[v];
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
    dirs &= tables_.moves(v);
    for (int d = 0; d < 8; ++d) {
      if (!((dirs >> d) & 1U)) continue;
      if (dir < kStartAll && isPinchMask(m) && !turnAllowed(m, dir, d)) continue;
      if (!isDiagonal(d) && !straightFinds(x, y, d, 0xFF)) continue;
      const Jump j = isDiagonal(d) ? jumpDiagonal(x, y, d) : jumpStraight(x, y, d);
      if (!j.found) continue;
      relax(tables_.index(j.x, j.y), g.gs + (isDiagonal(d) ? 0 : j.steps),
            g.gd + (isDiagonal(d) ? j.steps : 0), static_cast<uint8_t>(d), j.x, j.y, node);
    }
  }

 private:
  // A jump from a vertex: where it stopped (a jump point or the goal) and after how many moves.
  struct Jump {
    bool found = false;
    int x = 0;
    int y = 0;
    int steps = 0;
  };

  Jump jumpStraight(int x, int y, int dir) const {
    // The move from (x, y) in dir is allowed (checked by the caller). Along a vertex row the
    // lines of cells beside the ray are rows y (A) and y - 1 (B); along a column, columns x - 1
    // (A) and x (B).
    Jump j;
    int stop = 0;
    switch (dir) {
      case kE:
        stop = scanUp(grid_.row(y), grid_.row(y - 1), x + 1);
        if (goal_.y == y && goal_.x > x && goal_.x <= stop) stop = goal_.x;
        j = Jump{false, stop, y, stop - x};
        break;
      case kW:
        stop = scanDown(grid_.row(y), grid_.row(y - 1), x - 1);
        if (goal_.y == y && goal_.x < x && goal_.x >= stop) stop = goal_.x;
        j = Jump{false, stop, y, x - stop};
        break;
      case kN:
        stop = scanUp(grid_.column(x - 1), grid_.column(x), y + 1);
        if (goal_.x == x && goal_.y > y && goal_.y <= stop) stop = goal_.y;
        j = Jump{false, x, stop, stop - y};
        break;
      case kS:
        stop = scanDown(grid_.column(x - 1), grid_.column(x), y - 1);
        if (goal_.x == x && goal_.y < y && goal_.y >= stop) stop = goal_.y;
        j = Jump{false, x, stop, y - stop};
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

  // Whether the straight jump from (x, y) in dir (moves mv) finds a jump point or the goal: the
  // ray's bit, unless the goal is on the line (then the jump itself).
  bool straightFinds(int x, int y, int dir, uint8_t mv) const {
    const bool goalOnLine = dir == kE || dir == kW ? goal_.y == y : goal_.x == x;
    if (!goalOnLine) return rays_.hits(dir, x, y);
    return ((mv >> dir) & 1U) && jumpStraight(x, y, dir).found;
  }

  Jump jumpDiagonal(int x, int y, int dir) const {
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
      const uint8_t mv = tables_.moves(v);
      if (straightFinds(x, y, horizontal, mv) || straightFinds(x, y, vertical, mv))
        return Jump{true, x, y, steps};
      if (!((mv >> dir) & 1U)) return j;
    }
  }

  const Grid& grid_;
  const LatticeTables& tables_;
  const JumpRays& rays_;
  Vertex goal_;
};

}  // namespace

void JumpRays::build(const Grid& grid) {
  const int w = grid.width();
  const int h = grid.height();
  rowWords = static_cast<size_t>(w) / 64 + 1;
  columnWords = static_cast<size_t>(h) / 64 + 1;
  for (int d = 0; d < 4; ++d)
    rays[d].assign(d % 2 == 0 ? static_cast<size_t>(h + 1) * rowWords
                              : static_cast<size_t>(w + 1) * columnWords,
                   0);
  for (int y = 0; y <= h; ++y) {
    const size_t at = static_cast<size_t>(y) * rowWords;
    lineRays(grid.row(y), grid.row(y - 1), w, &rays[0][at], &rays[2][at]);
  }
  for (int x = 0; x <= w; ++x) {
    const size_t at = static_cast<size_t>(x) * columnWords;
    lineRays(grid.column(x - 1), grid.column(x), h, &rays[1][at], &rays[3][at]);
  }
}

JumpPointSearch::JumpPointSearch(const Grid& grid) : grid_(grid) {
  checkVertexLimit(grid, "jps", kMaxVerticesLog2);
}

SearchResult JumpPointSearch::search(const Vertex& start, const Vertex& goal,
                                     const StopCondition& stop) {
  const InUseGuard busy(inUse_, name());
  SearchResult result;
  if (beginLatticeQuery(grid_, tables_, nodes_, start, goal, name(), result,
                        [&] { rays_.build(grid_); }))
    return result;
  JpsExpansion expansion(grid_, tables_, rays_, goal);
  const uint32_t goalNode =
      runOctileSearch(expansion, tables_, nodes_, open_, start, goal, result, stop);
  if (goalNode == kUnreachable) return result;

  // Jump points, goal to start (a closed node's slot holds its parent), then every vertex
  // between them.
  const uint32_t row = static_cast<uint32_t>(tables_.width + 1);
  std::vector<Vertex> jumps;
  for (uint32_t id = goalNode;; id = nodes_[id].heap) {
    const uint32_t v = tables_.vertexOf(id);
    jumps.push_back(Vertex{static_cast<int32_t>(v % row), static_cast<int32_t>(v / row)});
    if (nodes_[id].heap == id) break;
  }
  std::reverse(jumps.begin(), jumps.end());
  result.found = true;
  size_t vertices = 1;
  for (size_t i = 1; i < jumps.size(); ++i)
    vertices += static_cast<size_t>(
        std::max(std::abs(jumps[i].x - jumps[i - 1].x), std::abs(jumps[i].y - jumps[i - 1].y)));
  result.path.reserve(vertices);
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
  return result;
}

}  // namespace hvg
