#include "hvg/domain/inflate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "hvg/util/error.h"

namespace hvg {

bool lessThanSquare(int64_t n, double r) {
  // r * r = hi + lo exactly (fma); n and hi are doubles, so n != hi settles it, and n == hi
  // leaves the sign of the rounding error lo.
  if (n < 0) return true;
  if (n == 0) return r != 0.0;
  const double hi = r * r;
  const double dn = static_cast<double>(n);
  if (dn != hi) return dn < hi;
  return std::fma(r, r, -hi) > 0.0;
}

namespace {

void checkRadius(double radius) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw Error("inflation radius must be a finite number >= 0 (cells), got " +
                std::to_string(radius));
}

/// inflationHalfWidths with rows and widths capped at limit (the map's size makes more moot).
std::vector<int> halfWidths(double radius, int limit) {
  std::vector<int> table;
  if (radius == 0.0) return table;
  // Row k: the vertical gap to cell (0, 0) is gy = max(0, k - 1); column dx has gap max(0,
  // |dx| - 1), so the widest |dx| is 1 + the largest g with g^2 + gy^2 < radius^2.
  int64_t g = std::min<int64_t>(static_cast<int64_t>(radius) + 1, limit);
  for (int64_t k = 0; k <= limit; ++k) {
    const int64_t gy = std::max<int64_t>(0, k - 1);
    if (!lessThanSquare(gy * gy, radius)) break;
    while (g > 0 && !lessThanSquare(g * g + gy * gy, radius)) --g;
    table.push_back(static_cast<int>(std::min<int64_t>(g + 1, limit)));
  }
  return table;
}

}  // namespace

double radiusInCells(double radius, double resolution) {
  if (!std::isfinite(resolution) || !(resolution > 0.0))
    throw Error("resolution must be a positive finite number of metres per cell, got " +
                std::to_string(resolution));
  if (!std::isfinite(radius) || radius < 0.0)
    throw Error("inflation radius must be a finite number >= 0 (metres), got " +
                std::to_string(radius));
  const double cells = radius / resolution;
  const double up = std::ceil(cells);
  return up - cells <= 1e-9 ? up : cells;
}

std::vector<int> inflationHalfWidths(double radius) {
  checkRadius(radius);
  return halfWidths(radius, 1 << 22);
}

Grid inflateGrid(const Grid& grid, double radius, InflateBorder border) {
  checkRadius(radius);
  if (radius == 0.0 || grid.empty()) return grid;
  const int w = grid.width();
  const int h = grid.height();
  const int limit = std::max(w, h) + 1;
  const std::vector<int> table = halfWidths(radius, limit);
  const int rows = static_cast<int>(table.size());

  std::vector<uint8_t> mask(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  const auto row = [&](int y) { return mask.data() + static_cast<size_t>(y) * w; };

  // Free cells padded by a blocked ring, so the 8 neighbours of any cell can be read unchecked.
  const size_t pw = static_cast<size_t>(w) + 2;
  std::vector<uint8_t> open(pw * (static_cast<size_t>(h) + 2), 0);
  for (int y = 0; y < h; ++y) {
    uint8_t* o = open.data() + (static_cast<size_t>(y) + 1) * pw + 1;
    for (int x = 0; x < w; ++x) o[x] = grid.free(x, y) ? 1 : 0;
  }

  // Only blocked cells with a free 8-neighbour can be the nearest obstacle of a free cell: the
  // neighbour of any other blocked cell towards the free cell is blocked and strictly closer.
  std::vector<int> sources;
  for (int y = 0; y < h; ++y) {
    sources.clear();
    const uint8_t* up = open.data() + static_cast<size_t>(y) * pw + 1;
    const uint8_t* mid = up + pw;
    const uint8_t* down = mid + pw;
    uint8_t* out = row(y);
    for (int x = 0; x < w; ++x) {
      if (mid[x]) continue;
      out[x] = 1;
      if (up[x - 1] | up[x] | up[x + 1] | mid[x - 1] | mid[x + 1] | down[x - 1] | down[x] |
          down[x + 1])
        sources.push_back(x);
    }
    if (sources.empty()) continue;
    // Stamp the disc, row by row, as merged runs of the sources' intervals.
    for (int k = 0; k < rows; ++k) {
      const int a = table[static_cast<size_t>(k)];
      for (int side = 0; side < (k == 0 ? 1 : 2); ++side) {
        const int ty = side == 0 ? y - k : y + k;
        if (ty < 0 || ty >= h) continue;
        uint8_t* dst = row(ty);
        size_t i = 0;
        while (i < sources.size()) {
          const int lo = std::max(0, sources[i] - a);
          int hi = std::min(w - 1, sources[i] + a);
          for (++i; i < sources.size() && sources[i] - a <= hi + 1; ++i)
            hi = std::min(w - 1, sources[i] + a);
          std::memset(dst + lo, 1, static_cast<size_t>(hi - lo) + 1);
        }
      }
    }
  }

  if (border == InflateBorder::kOutsideIsObstacle) {
    // The gap from cell x to the outside is min(x, W - 1 - x) (and likewise in y).
    int strip = 0;
    while (strip < limit && lessThanSquare(static_cast<int64_t>(strip) * strip, radius)) ++strip;
    for (int y = 0; y < h; ++y) {
      if (y < strip || h - 1 - y < strip) {
        std::memset(row(y), 1, static_cast<size_t>(w));
        continue;
      }
      const int s = std::min(strip, w);
      std::memset(row(y), 1, static_cast<size_t>(s));
      std::memset(row(y) + (w - s), 1, static_cast<size_t>(s));
    }
  }
  return Grid(w, h, mask);
}

}  // namespace hvg
