// Exact comparison of polyline lengths. See docs/geometry.md ("Comparing lengths").
#pragma once

#include "hvg/geometry/point.h"

namespace hvg {

/// Whether |a| <= |b| (Euclidean lengths) is certain.
///
/// Exact when every point of both paths is a lattice point with |coordinate| <= 2^30: lengths
/// are sums of c * sqrt(f) over square-free f, compared term by term and, when they differ, by
/// interval arithmetic of rising precision (MPFR). On other paths it is true when a rounding-
/// error bound on the double lengths proves it, or when a and b are the same polyline once
/// repeated points and points on a straight run are dropped; otherwise false (it never says
/// true wrongly, but may miss a tie or a difference below about 1e-13 of the length).
bool isNotLonger(const Path& a, const Path& b);

/// The same polyline with repeated points and points inside a straight run removed (exact
/// CGAL orientation and order predicates). Its length equals the input's.
Path dropStraightPoints(const Path& path);

}  // namespace hvg
