// Exact clearance of a path for a disc robot (tests and benches of inflation; needs CGAL::CGAL):
// the squared distance from every segment to every blocked cell's closed square, and to the outside
// of [0, W] x [0, H], compared with R^2 in CGAL's exact kernel. Independent of hvg::inflateGrid.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"

namespace hvg::test {

struct ClearanceCheck {
  bool ok = true;
  std::string why;  ///< the first violation
};

/// True if every point of `path` (cell units) is at distance >= radius from every blocked cell of
/// `original` and, with outsideIsObstacle, from the outside of the map.
inline ClearanceCheck checkClearance(const Grid& original, const Path& path, double radius,
                                     bool outsideIsObstacle = true) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using FT = K::FT;
  ClearanceCheck out;
  const FT r2 = FT(radius) * FT(radius);
  const auto fail = [&](const std::string& what) {
    if (out.ok) {
      out.ok = false;
      out.why = what;
    }
  };
  if (path.empty()) return out;
  if (outsideIsObstacle) {
    // The distance from a point of the map's rectangle to its outside is min(x, y, W - x, H - y);
    // along a segment it is smallest at an endpoint.
    for (const Point& p : path) {
      const FT d[4] = {FT(p.x), FT(p.y), FT(original.width()) - FT(p.x),
                       FT(original.height()) - FT(p.y)};
      for (const FT& g : d)
        if (g < FT(0) || g * g < r2) {
          std::ostringstream s;
          s << "point (" << p.x << ", " << p.y << ") is closer than " << radius
            << " to the map's edge";
          fail(s.str());
        }
    }
  }
  for (size_t i = 0; i < path.size(); ++i) {
    // Segment i (a single point when the path has one, or a repeated point).
    const Point& a = path[i];
    const Point& b = path[std::min(i + 1, path.size() - 1)];
    if (i + 1 == path.size() && path.size() > 1) break;
    const K::Point_2 pa(a.x, a.y);
    const K::Point_2 pb(b.x, b.y);
    const bool point = pa == pb;
    const K::Segment_2 seg(pa, pb);
    // Cells farther than radius in x or in y alone cannot be closer; the +-1 absorbs rounding.
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - radius)) - 1);
    const int x1 = std::min(original.width() - 1,
                            static_cast<int>(std::floor(std::max(a.x, b.x) + radius)) + 1);
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - radius)) - 1);
    const int y1 = std::min(original.height() - 1,
                            static_cast<int>(std::floor(std::max(a.y, b.y) + radius)) + 1);
    // A cheap lower bound skips the far cells: the distance to the square is at least the
    // distance to its centre minus half its diagonal (doubles, with a wide margin).
    const double vx = b.x - a.x;
    const double vy = b.y - a.y;
    const double vv = vx * vx + vy * vy;
    const auto farFrom = [&](int x, int y) {
      const double cx = x + 0.5 - a.x;
      const double cy = y + 0.5 - a.y;
      const double t = vv > 0 ? std::clamp((cx * vx + cy * vy) / vv, 0.0, 1.0) : 0.0;
      const double d = std::hypot(cx - t * vx, cy - t * vy);
      return d - 0.7072 > radius * (1 + 1e-9) + 1e-6;
    };
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (!original.blocked(x, y) || farFrom(x, y)) continue;
        const K::Iso_rectangle_2 cell(K::Point_2(x, y), K::Point_2(x + 1, y + 1));
        FT d2;
        const K::Point_2 c[4] = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
        if (point ? !cell.has_on_unbounded_side(pa) : CGAL::do_intersect(seg, cell)) {
          d2 = 0;
        } else if (point) {
          d2 = CGAL::squared_distance(pa, K::Segment_2(c[0], c[1]));
          for (int e = 1; e < 4; ++e)
            d2 = std::min(d2, CGAL::squared_distance(pa, K::Segment_2(c[e], c[(e + 1) % 4])));
        } else {
          d2 = CGAL::squared_distance(seg, K::Segment_2(c[0], c[1]));
          for (int e = 1; e < 4; ++e)
            d2 = std::min(d2, CGAL::squared_distance(seg, K::Segment_2(c[e], c[(e + 1) % 4])));
        }
        if (d2 < r2) {
          std::ostringstream s;
          s << "segment " << i << " (" << a.x << ", " << a.y << ") - (" << b.x << ", " << b.y
            << ") passes at squared distance " << CGAL::to_double(d2) << " < " << radius
            << "^2 of blocked cell (" << x << ", " << y << ")";
          fail(s.str());
          return out;
        }
      }
  }
  return out;
}

}  // namespace hvg::test
