// The ray-crossing word of a path (see exact.h). Decided with exact orientations on doubles: the
// rays' ends are dyadic, so exactly representable.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <vector>

#include "exact.h"

namespace hvg::exact {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int orient(const Point& a, const Point& b, const Point& c) {
  return static_cast<int>(
      CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)));
}

}  // namespace

HomotopyWord::HomotopyWord(const Grid& grid) {
  const int w = grid.width(), h = grid.height();
  std::vector<int> label(static_cast<size_t>(w) * h, -1);
  std::vector<int> stack;
  const double slope = 1048576.0;  // 2^20
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (!grid.blocked(x, y) || label[i] >= 0) continue;
      // A group touching the border is part of the outside: it needs no ray.
      bool outside = false;
      const int id = static_cast<int>(rays_.size());
      label[i] = id;
      stack.assign(1, static_cast<int>(i));
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        const int cx = c % w, cy = c / w;
        if (cx == 0 || cy == 0 || cx == w - 1 || cy == h - 1) outside = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || !grid.blocked(nx, ny)) continue;
            const size_t j = static_cast<size_t>(ny) * w + nx;
            if (label[j] >= 0) continue;
            label[j] = id;
            stack.push_back(static_cast<int>(j));
          }
      }
      const double top = h + 2.0 - (y + 0.5);
      if (!outside)
        rays_.push_back({{x + 0.5, y + 0.5}, {x + 0.5 + top / slope, y + 0.5 + top}});
      else
        rays_.push_back({{-1, -1}, {-1, -1}});  // placeholder keeps ids dense; never crossed
    }
}

bool HomotopyWord::word(const Path& path, std::vector<int>& out) const {
  out.clear();
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const Point& p = path[k];
    const Point& q = path[k + 1];
    if (p == q) continue;
    std::vector<std::pair<double, int>> hits;  // (position along the segment, signed id)
    for (size_t r = 0; r < rays_.size(); ++r) {
      const Ray& ray = rays_[r];
      if (ray.from.x < 0) continue;
      if (std::max(p.x, q.x) < ray.from.x || std::min(p.x, q.x) > ray.to.x) continue;
      if (std::max(p.y, q.y) < ray.from.y) continue;
      const int op = orient(ray.from, ray.to, p), oq = orient(ray.from, ray.to, q);
      const int orr = orient(p, q, ray.from), oe = orient(p, q, ray.to);
      if ((op == 0 || oq == 0) && orr != oe) return false;  // a path point on the ray
      if (op == 0 || oq == 0 || op == oq) continue;
      if (orr == 0) return false;
      if (orr == oe) continue;
      // Order crossings along the segment by the parameter of the crossing (doubles suffice:
      // crossings of distinct rays are at least ~1e-7 apart along a segment inside the map).
      const double dx = ray.to.x - ray.from.x, dy = ray.to.y - ray.from.y;
      const double t = ((ray.from.x - p.x) * dy - (ray.from.y - p.y) * dx) /
                       ((q.x - p.x) * dy - (q.y - p.y) * dx);
      hits.push_back({t, (op < 0 ? 1 : -1) * static_cast<int>(r + 1)});
    }
    std::sort(hits.begin(), hits.end());
    for (const auto& hit : hits) {
      if (!out.empty() && out.back() == -hit.second)
        out.pop_back();
      else
        out.push_back(hit.second);
    }
  }
  return true;
}

}  // namespace hvg::exact
