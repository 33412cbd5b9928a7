#include "path_gen.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

#include "exact.h"
#include "exact_internal.h"

namespace hvg::test {

namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

uint8_t maskAt(const Grid& g, int x, int y) {
  return static_cast<uint8_t>((g.blocked(x - 1, y - 1) ? 1 : 0) | (g.blocked(x, y - 1) ? 2 : 0) |
                              (g.blocked(x - 1, y) ? 4 : 0) | (g.blocked(x, y) ? 8 : 0));
}
bool pinch(uint8_t m) { return m == 9 || m == 6; }

// Free quadrant (0 SW, 1 SE, 2 NW, 3 NE) of direction d at a pinch.
int quadrant(uint8_t m, int dx, int dy) { return hvg::exact::freeQuadrantOf(m, dx, dy); }

// A move from (x, y) in direction d is allowed by the cells beside it.
bool moveOk(const Grid& g, int x, int y, int d) {
  switch (d) {
    case 0:
      return g.free(x, y) || g.free(x, y - 1);
    case 2:
      return g.free(x - 1, y) || g.free(x, y);
    case 4:
      return g.free(x - 1, y) || g.free(x - 1, y - 1);
    case 6:
      return g.free(x - 1, y - 1) || g.free(x, y - 1);
    case 1:
      return g.free(x, y);
    case 3:
      return g.free(x - 1, y);
    case 5:
      return g.free(x - 1, y - 1);
    default:
      return g.free(x, y - 1);
  }
}

double octile(int dx, int dy) {
  const int a = std::abs(dx), b = std::abs(dy);
  return std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b);
}

}  // namespace

std::optional<Path> latticeAStar(const Grid& grid, const Vertex& s, const Vertex& g,
                                 double weight) {
  const int W = grid.width() + 1, H = grid.height() + 1;
  auto touchesFree = [&](const Vertex& v) {
    return grid.contains(v) && maskAt(grid, v.x, v.y) != 15;
  };
  if (!touchesFree(s) || !touchesFree(g)) return std::nullopt;
  // State = vertex * 4 + quadrant slot (slot 0 for non-pinch vertices, the wedge's quadrant else).
  const size_t n = static_cast<size_t>(W) * H * 4;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<size_t> parent(n, n);
  std::vector<char> closed(n, 0);
  auto id = [&](int x, int y, int q) { return (static_cast<size_t>(y) * W + x) * 4 + q; };
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const size_t start = id(s.x, s.y, 0);
  dist[start] = 0;
  open.push({weight * octile(g.x - s.x, g.y - s.y), start});
  size_t goal = n;
  while (!open.empty()) {
    const size_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    const int q = static_cast<int>(u % 4);
    const int x = static_cast<int>((u / 4) % W), y = static_cast<int>((u / 4) / W);
    if (x == g.x && y == g.y) {
      goal = u;
      break;
    }
    const uint8_t m = maskAt(grid, x, y);
    const bool pin = pinch(m) && u != start;
    for (int d = 0; d < 8; ++d) {
      if (!moveOk(grid, x, y, d)) continue;
      if (pin && quadrant(m, kDx[d], kDy[d]) != q) continue;
      const int nx = x + kDx[d], ny = y + kDy[d];
      if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
      const uint8_t nm = maskAt(grid, nx, ny);
      int nq = 0;
      if (pinch(nm)) nq = quadrant(nm, -kDx[d], -kDy[d]);
      if (nq < 0) continue;
      const size_t v = id(nx, ny, nq);
      const double nd = dist[u] + ((d & 1) ? std::sqrt(2.0) : 1.0);
      if (closed[v] || !(nd < dist[v])) continue;
      dist[v] = nd;
      parent[v] = u;
      open.push({nd + weight * octile(g.x - nx, g.y - ny), v});
    }
  }
  if (goal == n) return std::nullopt;
  Path p;
  for (size_t v = goal; v != n; v = parent[v]) {
    const size_t c = v / 4;
    p.push_back({static_cast<double>(c % W), static_cast<double>(c / W)});
    if (v == start) break;
  }
  std::reverse(p.begin(), p.end());
  return p;
}

Path turningPoints(const Path& path) {
  Path out;
  for (const Point& p : path) {
    if (!out.empty() && out.back() == p) continue;
    if (out.size() >= 2) {
      const Point& a = out[out.size() - 2];
      const Point& b = out.back();
      // Exactly collinear and going on in the same direction (lattice values: exact in doubles).
      const double cr = (b.x - a.x) * (p.y - b.y) - (b.y - a.y) * (p.x - b.x);
      const double dt = (b.x - a.x) * (p.x - b.x) + (b.y - a.y) * (p.y - b.y);
      if (cr == 0 && dt > 0 && isLattice(a) && isLattice(b) && isLattice(p))
        out.back() = p;
      else
        out.push_back(p);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

Vertex randomFreeVertex(const Grid& grid, std::mt19937_64& rng) {
  for (;;) {
    const Vertex v{static_cast<int32_t>(rng() % static_cast<uint64_t>(grid.width() + 1)),
                   static_cast<int32_t>(rng() % static_cast<uint64_t>(grid.height() + 1))};
    const uint8_t m = maskAt(grid, v.x, v.y);
    if (m != 15 && !pinch(m)) return v;
  }
}

Point randomFreeInterior(const Grid& grid, std::mt19937_64& rng) {
  for (;;) {
    const int x = static_cast<int>(rng() % static_cast<uint64_t>(grid.width()));
    const int y = static_cast<int>(rng() % static_cast<uint64_t>(grid.height()));
    if (grid.blocked(x, y)) continue;
    const double fx = static_cast<double>((rng() >> 11) % 1000 + 1) / 1002.0;
    const double fy = static_cast<double>((rng() >> 11) % 1000 + 1) / 1002.0;
    return {x + fx, y + fy};
  }
}

std::optional<Path> randomDetour(const Grid& grid, const Vertex& s, const Vertex& g, int waypoints,
                                 std::mt19937_64& rng) {
  std::vector<Vertex> stops{s};
  for (int i = 0; i < waypoints; ++i) stops.push_back(randomFreeVertex(grid, rng));
  stops.push_back(g);
  Path out;
  for (size_t i = 0; i + 1 < stops.size(); ++i) {
    const auto leg = latticeAStar(grid, stops[i], stops[i + 1]);
    if (!leg) return std::nullopt;
    out.insert(out.end(), leg->begin() + (out.empty() ? 0 : 1), leg->end());
  }
  std::string why;
  if (!exact::pathValid(grid, out, &why)) return std::nullopt;  // e.g. a U-turn at a pinch
  return out;
}

Path cutCorners(const Grid& grid, const Path& path, std::mt19937_64& rng) {
  const Path p = turningPoints(path);
  if (p.size() < 3) return p;
  Path out{p.front()};
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const double t1 = static_cast<double>(rng() % 89 + 1) / 100.0 * 0.5;
    const double t2 = static_cast<double>(rng() % 89 + 1) / 100.0 * 0.5;
    const Point a{p[i].x + t1 * (p[i - 1].x - p[i].x), p[i].y + t1 * (p[i - 1].y - p[i].y)};
    const Point b{p[i].x + t2 * (p[i + 1].x - p[i].x), p[i].y + t2 * (p[i + 1].y - p[i].y)};
    if (exact::segmentValid(grid, out.back(), a) && exact::segmentValid(grid, a, b) &&
        exact::segmentValid(grid, b, p[i + 1])) {
      out.push_back(a);
      out.push_back(b);
    } else {
      out.push_back(p[i]);
    }
  }
  out.push_back(p.back());
  return out;
}

std::optional<Path> nonLatticeDetour(const Grid& grid, const Vertex& s, const Vertex& g,
                                     int waypoints, std::mt19937_64& rng) {
  Path out{toPoint(s)};
  Vertex at = s;
  for (int i = 0; i <= waypoints; ++i) {
    Vertex corner = g, leave = g;
    Point w{};
    if (i < waypoints) {
      w = randomFreeInterior(grid, rng);
      const int cx = static_cast<int>(std::floor(w.x)), cy = static_cast<int>(std::floor(w.y));
      corner = {cx + static_cast<int32_t>(rng() % 2), cy + static_cast<int32_t>(rng() % 2)};
      leave = {cx + static_cast<int32_t>(rng() % 2), cy + static_cast<int32_t>(rng() % 2)};
      if (pinch(maskAt(grid, corner.x, corner.y)) || pinch(maskAt(grid, leave.x, leave.y)))
        return std::nullopt;
    }
    const auto leg = latticeAStar(grid, at, corner);
    if (!leg) return std::nullopt;
    out.insert(out.end(), leg->begin() + 1, leg->end());
    if (i < waypoints) {
      out.push_back(w);
      out.push_back(toPoint(leave));
    }
    at = leave;
  }
  if (out.size() == 1) out.push_back(toPoint(g));
  if (!exact::pathValid(grid, out)) return std::nullopt;
  return out;
}

Point nearbyPoint(const Grid& grid, const Vertex& v, std::mt19937_64& rng) {
  const double t = static_cast<double>(rng() % 999 + 1) / 1000.0;
  const double u = static_cast<double>(rng() % 999 + 1) / 1000.0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const int d = static_cast<int>(rng() % 8);
    if (d % 2 == 0) {  // on the unit edge in direction d
      if (!moveOk(grid, v.x, v.y, d)) continue;
      return {v.x + t * kDx[d], v.y + t * kDy[d]};
    }
    if (!moveOk(grid, v.x, v.y, d)) continue;  // inside the cell crossed by diagonal d
    return {v.x + t * kDx[d], v.y + u * kDy[d]};
  }
  return toPoint(v);
}

std::string pathText(const Path& path) {
  std::ostringstream os;
  os.precision(17);
  os << "{";
  for (size_t i = 0; i < path.size(); ++i)
    os << (i ? ", " : "") << "{" << path[i].x << ", " << path[i].y << "}";
  os << "}";
  return os.str();
}

std::string gridText(const Grid& grid) {
  std::ostringstream os;
  os << "{";
  for (int y = 0; y < grid.height(); ++y) {
    os << (y ? ",\n " : "") << "\"";
    for (int x = 0; x < grid.width(); ++x) os << (grid.blocked(x, y) ? '@' : '.');
    os << "\"";
  }
  os << "}";
  return os.str();
}

}  // namespace hvg::test
