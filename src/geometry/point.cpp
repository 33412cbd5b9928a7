#include "hvg/geometry/point.h"

namespace hvg {

double pathLength(const Path& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += distance(path[i - 1], path[i]);
  return len;
}

double pathLength(const LatticePath& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += distance(path[i - 1], path[i]);
  return len;
}

Path toPath(const LatticePath& path) {
  Path out;
  out.reserve(path.size());
  for (const Vertex& v : path) out.push_back(toPoint(v));
  return out;
}

}  // namespace hvg
