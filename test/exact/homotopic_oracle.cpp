// The homotopic oracle. A constrained Delaunay triangulation has every obstacle boundary edge
// (unit lattice edges between a free and a blocked cell, the map border included) as a constraint;
// its vertices all lie on obstacles, so the reduced sequence of triangles a path crosses (its
// sleeve) is canonical for the homotopy class. The path is walked after a symbolic perturbation:
// every path point q becomes q + eps * u(q), with u pointing into the free side at q (see
// docs/testing.md), every orientation is the sign of a polynomial in eps decided exactly, and the
// funnel algorithm over the sleeve's portals gives the shortest path in the class.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "exact.h"
#include "exact_internal.h"
#include "hvg/util/error.h"

namespace hvg::exact {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<char, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using FaceH = Cdt::Face_handle;
using VertH = Cdt::Vertex_handle;
using Q = CGAL::Exact_rational;

constexpr int64_t kBig = int64_t{1} << 20;

struct Dir {
  int64_t x = 0;
  int64_t y = 0;
};

// A perturbed point q + eps * u.
struct PPoint {
  Point q;
  Dir u;
};

int sgn(const Q& v) { return CGAL::sign(v); }

// Sign of orient(a, b, c) for perturbed points, as the first non-zero coefficient in eps.
int orientEps(const PPoint& a, const PPoint& b, const PPoint& c) {
  const int o = static_cast<int>(CGAL::orientation(
      K::Point_2(a.q.x, a.q.y), K::Point_2(b.q.x, b.q.y), K::Point_2(c.q.x, c.q.y)));
  if (o != 0) return o;
  const Q d2x = Q(b.q.x) - Q(a.q.x), d2y = Q(b.q.y) - Q(a.q.y);
  const Q d3x = Q(c.q.x) - Q(a.q.x), d3y = Q(c.q.y) - Q(a.q.y);
  const Q e2x(static_cast<double>(b.u.x - a.u.x)), e2y(static_cast<double>(b.u.y - a.u.y));
  const Q e3x(static_cast<double>(c.u.x - a.u.x)), e3y(static_cast<double>(c.u.y - a.u.y));
  const Q c1 = d2x * e3y - d2y * e3x + e2x * d3y - e2y * d3x;
  if (sgn(c1) != 0) return sgn(c1);
  const Q c2 = e2x * e3y - e2y * e3x;
  return sgn(c2);
}

Point toP(const K::Point_2& p) { return {p.x(), p.y()}; }
PPoint fixedPoint(const VertH& v) { return {toP(v->point()), {0, 0}}; }

bool isInt(double v) { return std::floor(v) == v; }

// The skewed perturbation for a unit base direction (bx, by), each in {-1, 0, 1}.
Dir skew(int bx, int by) { return {kBig * bx + 1, kBig * by + 2}; }
const Dir kGeneric{2 * kBig + 3, kBig + 7};

int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

class Oracle {
 public:
  explicit Oracle(const Grid& grid)
      : grid_(grid), handles_(static_cast<size_t>(grid.width() + 1) * (grid.height() + 1)) {
    build();
  }

  ExactPath run(const Path& input);

 private:
  VertH& handle(int x, int y) { return handles_[static_cast<size_t>(y) * (grid_.width() + 1) + x]; }
  bool isCdtVertex(int x, int y) const {
    const uint8_t m = cellMask(grid_, x, y);
    return m != 0 && m != 15;
  }
  void build();
  Dir perturbation(const Point& q, const Point* towards) const;
  FaceH locateStart(const PPoint& s);
  void walk(FaceH& face, const PPoint& a, const PPoint& b, std::vector<FaceH>& sleeve);
  Path funnel(const Point& s, const Point& g, const std::vector<FaceH>& sleeve) const;

  const Grid& grid_;
  Cdt cdt_;
  std::vector<VertH> handles_;
};

void Oracle::build() {
  const int w = grid_.width(), h = grid_.height();
  FaceH hint;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x)
      if (isCdtVertex(x, y)) {
        handle(x, y) = cdt_.insert(K::Point_2(x, y), hint);
        hint = handle(x, y)->face();
      }
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) {
      if (x < w && grid_.blocked(x, y - 1) != grid_.blocked(x, y))
        cdt_.insert_constraint(handle(x, y), handle(x + 1, y));
      if (y < h && grid_.blocked(x - 1, y) != grid_.blocked(x, y))
        cdt_.insert_constraint(handle(x, y), handle(x, y + 1));
    }
  for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) {
    f->info() = 0;
    if (cdt_.is_infinite(f)) continue;
    int64_t sx = 0, sy = 0;
    for (int i = 0; i < 3; ++i) {
      sx += static_cast<int64_t>(f->vertex(i)->point().x());
      sy += static_cast<int64_t>(f->vertex(i)->point().y());
    }
    // The centroid is inside the triangle, which no boundary crosses: its cell tells the region.
    f->info() =
        grid_.free(static_cast<int>(floorDiv(sx, 3)), static_cast<int>(floorDiv(sy, 3))) ? 1 : 0;
  }
}

// u(q): into the free side at q. At a boundary vertex, the (skewed) sum of the diagonals of its
// free cells (at a pinch, of the wedge the path uses there, found from the neighbouring point); on
// a boundary edge, its free normal; elsewhere a fixed generic direction.
Dir Oracle::perturbation(const Point& q, const Point* towards) const {
  if (isInt(q.x) && isInt(q.y)) {
    const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
    const uint8_t m = cellMask(grid_, x, y);
    if (m == 0) return kGeneric;
    int bx = 0, by = 0;
    int only = -1;
    if (isPinchMask(m)) {
      if (!towards) throw Error("homotopicShortestPath: a point at a pinch with no direction");
      only = freeQuadrantOf(m, towards->x - q.x, towards->y - q.y);
      if (only < 0)
        throw Error("homotopicShortestPath: the path leaves a pinch into a blocked cell");
    }
    for (int k = 0; k < 4; ++k)
      if (!(m & (1 << k)) && (only < 0 || only == k)) {
        bx += (k & 1) ? 1 : -1;
        by += (k & 2) ? 1 : -1;
      }
    return skew((bx > 0) - (bx < 0), (by > 0) - (by < 0));
  }
  if (isInt(q.x)) {
    const int x = static_cast<int>(q.x), r = static_cast<int>(std::floor(q.y));
    const bool left = grid_.blocked(x - 1, r), right = grid_.blocked(x, r);
    if (left != right) return skew(left ? 1 : -1, 0);
  } else if (isInt(q.y)) {
    const int y = static_cast<int>(q.y), c = static_cast<int>(std::floor(q.x));
    const bool below = grid_.blocked(c, y - 1), above = grid_.blocked(c, y);
    if (below != above) return skew(0, below ? 1 : -1);
  }
  return kGeneric;
}

FaceH Oracle::locateStart(const PPoint& s) {
  FaceH found;
  if (isInt(s.q.x) && isInt(s.q.y) && grid_.contains(toVertex(s.q)) &&
      isCdtVertex(static_cast<int>(s.q.x), static_cast<int>(s.q.y))) {
    const VertH v = handle(static_cast<int>(s.q.x), static_cast<int>(s.q.y));
    auto fc = cdt_.incident_faces(v), done = fc;
    do {
      const FaceH f = fc;
      if (cdt_.is_infinite(f)) continue;
      const int i = f->index(v);
      const PPoint c{s.q, {0, 0}}, su{s.q, s.u};
      // su lies inside the angle (p, v, q) of the counter-clockwise face (v, p, q).
      if (orientEps(c, fixedPoint(f->vertex(f->ccw(i))), su) > 0 &&
          orientEps(c, fixedPoint(f->vertex(f->cw(i))), su) < 0) {
        found = f;
        break;
      }
    } while (++fc != done);
  } else {
    Cdt::Locate_type lt;
    int li = 0;
    const FaceH f = cdt_.locate(K::Point_2(s.q.x, s.q.y), lt, li);
    if (lt == Cdt::FACE) {
      found = f;
    } else if (lt == Cdt::EDGE) {
      const int o =
          orientEps(fixedPoint(f->vertex(f->ccw(li))), fixedPoint(f->vertex(f->cw(li))), s);
      found = o > 0 ? f : f->neighbor(li);
    }
  }
  if (found == FaceH() || cdt_.is_infinite(found) || !found->info())
    throw Error("homotopicShortestPath: the start is not inside a free triangle");
  return found;
}

void Oracle::walk(FaceH& face, const PPoint& a, const PPoint& b, std::vector<FaceH>& sleeve) {
  for (size_t guard = 0;; ++guard) {
    if (guard > 100000000) throw Error("homotopicShortestPath: the walk does not end");
    PPoint v[3];
    for (int i = 0; i < 3; ++i) v[i] = fixedPoint(face->vertex(i));
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      const int o = orientEps(v[i], v[(i + 1) % 3], b);
      if (o == 0) throw Error("homotopicShortestPath: degenerate perturbation (point on an edge)");
      inside = inside && o > 0;
    }
    if (inside) return;
    int exit = -1;
    for (int i = 0; i < 3 && exit < 0; ++i) {
      const int op = orientEps(a, b, v[(i + 1) % 3]);
      const int oq = orientEps(a, b, v[(i + 2) % 3]);
      if (op == 0 || oq == 0)
        throw Error("homotopicShortestPath: degenerate perturbation (segment through a vertex)");
      if (op < 0 && oq > 0) exit = i;
    }
    if (exit < 0) throw Error("homotopicShortestPath: the walk lost its way");
    if (face->is_constrained(exit))
      throw Error("homotopicShortestPath: the path crosses an obstacle boundary");
    const FaceH next = face->neighbor(exit);
    if (cdt_.is_infinite(next) || !next->info())
      throw Error("homotopicShortestPath: the path enters an obstacle");
    if (sleeve.size() >= 2 && sleeve[sleeve.size() - 2] == next)
      sleeve.pop_back();
    else
      sleeve.push_back(next);
    face = next;
  }
}

int orient(const Point& a, const Point& b, const Point& c) {
  return static_cast<int>(
      CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)));
}

// The funnel algorithm over the portals (left, right) as seen travelling from s to g. A side equal
// to the apex is "open": the sleeve's boundary passes through the apex there.
Path Oracle::funnel(const Point& s, const Point& g, const std::vector<FaceH>& sleeve) const {
  std::vector<Point> lefts{s}, rights{s};
  for (size_t k = 0; k + 1 < sleeve.size(); ++k) {
    const int i = sleeve[k]->index(sleeve[k + 1]);
    rights.push_back(toP(sleeve[k]->vertex(sleeve[k]->ccw(i))->point()));
    lefts.push_back(toP(sleeve[k]->vertex(sleeve[k]->cw(i))->point()));
  }
  lefts.push_back(g);
  rights.push_back(g);
  const size_t n = lefts.size();
  Path path{s};
  Point apex = s, left = s, right = s;
  size_t li = 0, ri = 0;
  // p is not on the same ray from the apex as q, nor clockwise (side < 0) / counter-clockwise
  // (side > 0) of it. Exactly opposite rays (the start on the first portal) do not cross.
  auto clear = [&](const Point& q, const Point& p, int side) {
    const int o = orient(apex, q, p);
    if (o != 0) return o == side;
    // Collinear (exact comparisons): opposite rays do not cross; on the same ray, p strictly
    // nearer than q (the goal on the portal edge from the apex) does not either.
    auto sg = [](double v) { return (v > 0) - (v < 0); };
    const bool sameRay =
        sg(q.x - apex.x) == sg(p.x - apex.x) && sg(q.y - apex.y) == sg(p.y - apex.y);
    if (!sameRay) return true;
    return q.x != apex.x ? (q.x > apex.x ? p.x < q.x : p.x > q.x)
                         : (q.y > apex.y ? p.y < q.y : p.y > q.y);
  };
  auto newApex = [&](const Point& p, size_t at, size_t& i) {
    path.push_back(p);
    apex = left = right = p;
    li = ri = at;
    i = at;
  };
  for (size_t i = 1; i < n; ++i) {
    const Point& L = lefts[i];
    const Point& R = rights[i];
    // Right side.
    if (R == apex) {
      right = apex;
      ri = i;
    } else if (right == apex || orient(apex, right, R) >= 0) {
      if (left == apex || clear(left, R, -1)) {
        right = R;
        ri = i;
      } else {
        newApex(left, li, i);
        continue;
      }
    }
    // Left side.
    if (L == apex) {
      left = apex;
      li = i;
    } else if (left == apex || orient(apex, left, L) <= 0) {
      if (right == apex || clear(right, L, 1)) {
        left = L;
        li = i;
      } else {
        newApex(right, ri, i);
        continue;
      }
    }
  }
  if (path.back() != g) path.push_back(g);
  return path;
}

ExactPath Oracle::run(const Path& input) {
  std::string why;
  if (!pathValid(grid_, input, &why)) throw Error("homotopicShortestPath: invalid path: " + why);
  std::vector<Point> pts;
  for (const Point& q : input)
    if (pts.empty() || q != pts.back()) pts.push_back(q);
  ExactPath out;
  out.found = true;
  if (pts.size() == 1) {
    out.path = pts;
    return out;
  }
  // Split at every boundary vertex a segment passes through, so each gets its own perturbation.
  std::vector<Point> q{pts.front()};
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    for (const Vertex& v : latticePointsInside(pts[i], pts[i + 1]))
      if (isCdtVertex(v.x, v.y)) q.push_back(toPoint(v));
    q.push_back(pts[i + 1]);
  }
  std::vector<PPoint> pp(q.size());
  for (size_t i = 0; i < q.size(); ++i)
    pp[i] = {q[i], perturbation(q[i], i + 1 < q.size() ? &q[i + 1] : &q[i - 1])};
  FaceH face = locateStart(pp.front());
  std::vector<FaceH> sleeve{face};
  for (size_t i = 0; i + 1 < pp.size(); ++i) walk(face, pp[i], pp[i + 1], sleeve);
  out.path = funnel(q.front(), q.back(), sleeve);
  out.length = pathLength(out.path);
  return out;
}

}  // namespace

class HomotopicOracle::Impl : public Oracle {
 public:
  using Oracle::Oracle;
};

HomotopicOracle::HomotopicOracle(const Grid& grid) : impl_(std::make_unique<Impl>(grid)) {}
HomotopicOracle::~HomotopicOracle() = default;
ExactPath HomotopicOracle::shortest(const Path& path) { return impl_->run(path); }

ExactPath homotopicShortestPath(const Grid& grid, const Path& path) {
  Oracle oracle(grid);
  return oracle.run(path);
}

}  // namespace hvg::exact
