// Exact length comparison. Lattice segments have length g*s*sqrt(f) with f square-free;
// square roots of distinct square-free integers are linearly independent over Q, so two
// lattice paths have equal lengths exactly when their coefficients per f agree, and a nonzero
// difference has a sign that interval arithmetic finds at some finite precision.
#include "hvg/geometry/length.h"

#include <mpfr.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>

namespace hvg {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr double kLatticeLimit = 1073741824.0;  // 2^30

bool isLatticePath(const Path& p) {
  for (const Point& q : p)
    if (!(std::fabs(q.x) <= kLatticeLimit && std::fabs(q.y) <= kLatticeLimit) ||
        q.x != std::floor(q.x) || q.y != std::floor(q.y))
      return false;
  return true;
}

// m = s^2 * f with f square-free; returns f and multiplies `root` by s.
uint64_t squareFreePart(uint64_t m, uint64_t& root) {
  uint64_t f = 1;
  for (uint64_t d = 2; d * d * d <= m; d += (d == 2 ? 1 : 2)) {
    while (m % (d * d) == 0) {
      m /= d * d;
      root *= d;
    }
    if (m % d == 0) {
      m /= d;
      f *= d;
    }
  }
  // m has no prime factor below the last d and m < d^3: it is 1, p, p*q or p^2.
  const auto r = static_cast<uint64_t>(std::llround(std::sqrt(static_cast<double>(m))));
  for (uint64_t c = (r > 1 ? r - 1 : 1); c <= r + 1; ++c)
    if (c * c == m) {
      root *= c;
      return f;
    }
  return f * m;
}

// Adds sign * |path| to `terms` as coefficients of sqrt(f).
void addLattice(const Path& path, int64_t sign, std::map<uint64_t, int64_t>& terms) {
  for (size_t i = 1; i < path.size(); ++i) {
    const int64_t dx = std::llabs(static_cast<int64_t>(path[i].x - path[i - 1].x));
    const int64_t dy = std::llabs(static_cast<int64_t>(path[i].y - path[i - 1].y));
    if (dx == 0 && dy == 0) continue;
    const int64_t g = std::gcd(dx, dy);
    const auto px = static_cast<uint64_t>(dx / g);
    const auto py = static_cast<uint64_t>(dy / g);
    uint64_t root = static_cast<uint64_t>(g);
    const uint64_t f = squareFreePart(px * px + py * py, root);
    terms[f] += sign * static_cast<int64_t>(root);
  }
}

// Sign of sum c * sqrt(f), known to be nonzero unless every c is 0.
int signOfRootSum(const std::map<uint64_t, int64_t>& terms) {
  bool any = false;
  for (const auto& t : terms) any = any || t.second != 0;
  if (!any) return 0;
  for (mpfr_prec_t prec = 64;; prec *= 2) {
    mpfr_t lo, hi, term;
    mpfr_inits2(prec, lo, hi, term, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_zero(lo, 1);
    mpfr_set_zero(hi, 1);
    for (const auto& [f, c] : terms) {
      if (c == 0) continue;
      // c * sqrt(f) rounded down into lo's sum and up into hi's.
      const mpfr_rnd_t down = c > 0 ? MPFR_RNDD : MPFR_RNDU;
      const mpfr_rnd_t up = c > 0 ? MPFR_RNDU : MPFR_RNDD;
      mpfr_set_ui(term, f, MPFR_RNDN);  // exact: f < 2^63 <= 2^prec
      mpfr_sqrt(term, term, down);
      mpfr_mul_si(term, term, c, MPFR_RNDD);
      mpfr_add(lo, lo, term, MPFR_RNDD);
      mpfr_set_ui(term, f, MPFR_RNDN);
      mpfr_sqrt(term, term, up);
      mpfr_mul_si(term, term, c, MPFR_RNDU);
      mpfr_add(hi, hi, term, MPFR_RNDU);
    }
    const int sign = mpfr_sgn(lo) > 0 ? 1 : (mpfr_sgn(hi) < 0 ? -1 : 0);
    mpfr_clears(lo, hi, term, static_cast<mpfr_ptr>(nullptr));
    if (sign != 0) return sign;
  }
}

}  // namespace

Path dropStraightPoints(const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Point& p : path) {
    if (!out.empty() && out.back() == p) continue;
    while (out.size() >= 2) {
      const Kernel::Point_2 a(out[out.size() - 2].x, out[out.size() - 2].y);
      const Kernel::Point_2 b(out.back().x, out.back().y);
      const Kernel::Point_2 c(p.x, p.y);
      if (!CGAL::collinear(a, b, c) || !CGAL::collinear_are_strictly_ordered_along_line(a, b, c))
        break;
      out.pop_back();
    }
    out.push_back(p);
  }
  return out;
}

bool isNotLonger(const Path& a, const Path& b) {
  // Each segment's double length is within 4u of the truth and summing n terms adds n u more
  // (u = 2^-53); twice that, to spare.
  const double la = pathLength(a);
  const double lb = pathLength(b);
  const double u = std::numeric_limits<double>::epsilon() / 2;
  const double err = 2.0 * u * static_cast<double>(a.size() + b.size() + 8) * (la + lb);
  if (la + err < lb) return true;
  if (la > lb + err) return false;
  if (isLatticePath(a) && isLatticePath(b)) {
    std::map<uint64_t, int64_t> terms;
    addLattice(a, 1, terms);
    addLattice(b, -1, terms);
    return signOfRootSum(terms) <= 0;
  }
  return dropStraightPoints(a) == dropStraightPoints(b);
}

}  // namespace hvg
