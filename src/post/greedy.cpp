#include "hvg/post/greedy.h"

#include <string>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/util/error.h"

namespace hvg {

namespace post_detail {

bool bendAllowed(const Grid& grid, const Point& a, const Point& p, const Point& b) {
  if (!isLattice(p)) return true;
  const Vertex v = toVertex(p);
  if (!grid.isPinch(v.x, v.y)) return true;
  const uint8_t m = grid.vertexMask(v.x, v.y);
  return pinchWedge(m, a.x - p.x, a.y - p.y) == pinchWedge(m, b.x - p.x, b.y - p.y);
}

void requireValid(const Grid& grid, const Path& path, const char* caller) {
  const PathCheck c = validatePath(grid, path);
  if (!c.valid()) throw Error(std::string(caller) + ": invalid input path: " + c.message);
}

Path withoutRepeats(const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Point& p : path)
    if (out.empty() || out.back() != p) out.push_back(p);
  return out;
}

}  // namespace post_detail

Path greedySmooth(const Grid& grid, const Path& path) {
  return post_detail::greedySmoothUntil(grid, path, StopCondition{});
}

Path post_detail::greedySmoothUntil(const Grid& grid, const Path& path, const StopCondition& stop) {
  using namespace post_detail;
  requireValid(grid, path, "greedySmooth");
  Path input = withoutRepeats(path);  // not const: may be returned, by move
  Path cur = input;
  bool changed = true;
  while (changed && cur.size() > 2 && !stop()) {
    changed = false;
    Path out{cur[0]};
    for (size_t i = 1; i + 1 < cur.size(); ++i) {
      const Point& a = out.back();
      const Point& b = cur[i + 1];
      const bool drop = lineOfSight(grid, a, b) &&
                        (out.size() < 2 || bendAllowed(grid, out[out.size() - 2], a, b)) &&
                        (i + 2 >= cur.size() || bendAllowed(grid, a, b, cur[i + 2]));
      if (drop)
        changed = true;
      else
        out.push_back(cur[i]);
    }
    out.push_back(cur.back());
    cur.swap(out);
  }
  if (!validatePath(grid, cur).valid() || !isNotLonger(cur, input)) return input;
  return cur;
}

}  // namespace hvg
