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

namespace {

// The largest integer n with n < radius^2; 2^44 when radius^2 is above every squared gap of a
// grid (at most 2 (2^20)^2).
int64_t squaredThreshold(double radius) {
  if (radius >= static_cast<double>(int64_t{1} << 22)) return int64_t{1} << 44;
  auto n = static_cast<int64_t>(radius * radius);
  while (lessThanSquare(n + 1, radius)) ++n;
  while (n >= 0 && !lessThanSquare(n, radius)) --n;
  return n;
}

// Row by row, for every column: the distance in rows from the current row to the nearest blocked
// cell of the column (at least 2^29 if it has none), from the last blocked cell at or above
// the row and the first at or below it. A column's first blocked cell below is looked up (with
// the Grid's word scans) only in the row after the previous one, listed for that row: each column
// is scanned once.
constexpr int32_t kNoRow = 1 << 30;  // no blocked cell above (below) the row in the column
class ColumnDistances {
 public:
  explicit ColumnDistances(const Grid& grid)
      : grid_(grid),
        last_(static_cast<size_t>(grid.width()), -kNoRow),
        next_(static_cast<size_t>(grid.width())),
        due_(static_cast<size_t>(grid.height()) + 1, -1),
        link_(static_cast<size_t>(grid.width()), -1) {
    for (int x = 0; x < grid.width(); ++x) find(x, 0);
  }

  /// The distances for row y (rows in increasing order), column x's at out[at + x].
  void row(int y, std::vector<int32_t>& out, size_t at) {
    // The columns whose next blocked cell was in row y - 1.
    for (int32_t x = due_[static_cast<size_t>(y)]; x >= 0;) {
      const int32_t following = link_[static_cast<size_t>(x)];
      last_[static_cast<size_t>(x)] = y - 1;
      find(x, y);
      x = following;
    }
    int32_t* o = out.data() + at;
    for (size_t x = 0; x < next_.size(); ++x) o[x] = std::min(y - last_[x], next_[x] - y);
  }

 private:
  // Column x's first blocked cell in rows y.. and the row after it, where it is looked up again.
  void find(int x, int y) {
    const int first = grid_.firstBlockedInColumn(x, y, grid_.height() - 1);
    const auto ux = static_cast<size_t>(x);
    next_[ux] = first < grid_.height() ? first : kNoRow;
    if (first + 1 >= grid_.height()) return;
    link_[ux] = due_[static_cast<size_t>(first) + 1];
    due_[static_cast<size_t>(first) + 1] = x;
  }

  const Grid& grid_;
  std::vector<int32_t> last_;
  std::vector<int32_t> next_;
  std::vector<int32_t> due_;   // per row, the first column to look up again there (-1: none)
  std::vector<int32_t> link_;  // the next column of the same row's list
};

// The largest a >= 0 with a^2 <= m (0 <= m < 2^62), exactly.
int64_t integerSqrt(int64_t m) {
  auto a = static_cast<int64_t>(std::sqrt(static_cast<double>(m)));
  while (a > 0 && a * a > m) --a;
  while ((a + 1) * (a + 1) <= m) ++a;
  return a;
}

// The row pass of the distance transform, thresholded: the squared gap of cell x of a row is
// d[x] = min over columns i of (x - i)^2 + g_i^2, where g_i = max(0, near[i] - 1) is column i's
// vertical gap, and d[x] <= most exactly when some column i has |x - i| <= reach(g_i) =
// floor(sqrt(most - g_i^2)) (integers, from a table). So a cell is marked when a column at or
// before it reaches right to it, or one at or after it reaches left to it: two linear scans.
class RowReach {
 public:
  RowReach(size_t width, size_t height, int64_t most) : left_(width) {
    // Columns whose gap is more than sqrt(most) reach nothing; reaches beyond the row are cut
    // to its width (as far as the row is concerned, the same).
    const int64_t cap = static_cast<int64_t>(width);
    const int64_t gaps = std::min<int64_t>(integerSqrt(most), static_cast<int64_t>(height));
    reach_.resize(static_cast<size_t>(gaps) + 1);
    int64_t r = std::min(integerSqrt(most), cap);
    for (int64_t g = 0; g <= gaps; ++g) {
      while (r > 0 && r * r > most - g * g) --r;
      reach_[static_cast<size_t>(g)] = r;
    }
  }

  /// Marks out[x] = 1 for the cells of the row within reach (near: the row's vertical distances,
  /// the least of each column and its two neighbours).
  void mark(const std::vector<int32_t>& near, uint8_t* out) {
    const auto n = static_cast<int64_t>(near.size());
    const auto gaps = static_cast<int64_t>(reach_.size());
    int64_t right = -1;  // the furthest right any column so far reaches
    for (int64_t x = 0; x < n; ++x) {
      const int64_t gap = std::max(0, near[static_cast<size_t>(x)] - 1);
      int64_t from = n;  // the furthest left column x reaches (n: none)
      if (gap < gaps) {
        const int64_t r = reach_[static_cast<size_t>(gap)];
        right = std::max(right, x + r);
        from = x - r;
      }
      left_[static_cast<size_t>(x)] = from;
      if (right >= x) out[x] = 1;
    }
    int64_t left = n;  // the furthest left any column from here on reaches
    for (int64_t x = n - 1; x >= 0; --x) {
      left = std::min(left, left_[static_cast<size_t>(x)]);
      if (left <= x) out[x] = 1;
    }
  }

 private:
  std::vector<int64_t> reach_;  // by vertical gap
  std::vector<int64_t> left_;
};

// Cells within radius of a blocked cell of the map (gaps between closed squares), row by row.
// The gap from C to a blocked cell B is max(0, |dx| - 1) and max(0, |dy| - 1) cells: C's offset
// to the nearest cell of B's 3 x 3 block. So the squared gap of C is an exact squared Euclidean
// distance transform of the blocked cells grown by one cell, done separably: vertical distances
// per column, the least of three neighbouring columns less one, then the row pass. Linear in the
// cells for every radius.
void markNearObstacles(const Grid& grid, double radius, std::vector<uint8_t>& mask) {
  const int w = grid.width();
  const int h = grid.height();
  const int64_t threshold = squaredThreshold(radius);
  const auto width = static_cast<size_t>(w);
  ColumnDistances columns(grid);
  RowReach reach(width, static_cast<size_t>(h), threshold);
  // vertical[x + 1] is column x's distance; the two ends are columns without blocked cells.
  std::vector<int32_t> vertical(width + 2, kNoRow);
  std::vector<int32_t> near(width);  // the least of columns x - 1, x, x + 1
  for (int y = 0; y < h; ++y) {
    columns.row(y, vertical, 1);
    for (size_t x = 0; x < width; ++x) {
      const int32_t a = vertical[x] < vertical[x + 1] ? vertical[x] : vertical[x + 1];
      near[x] = a < vertical[x + 2] ? a : vertical[x + 2];
    }
    reach.mark(near, mask.data() + static_cast<size_t>(y) * width);
  }
}

// With kOutsideIsObstacle: the gap from cell x to the outside is min(x, W - 1 - x) (and likewise
// in y).
void markNearBorder(int w, int h, double radius, std::vector<uint8_t>& mask) {
  const int limit = std::max(w, h) + 1;
  int strip = 0;
  while (strip < limit && lessThanSquare(static_cast<int64_t>(strip) * strip, radius)) ++strip;
  for (int y = 0; y < h; ++y) {
    uint8_t* row = mask.data() + static_cast<size_t>(y) * static_cast<size_t>(w);
    if (y < strip || h - 1 - y < strip) {
      std::memset(row, 1, static_cast<size_t>(w));
      continue;
    }
    const int s = std::min(strip, w);
    std::memset(row, 1, static_cast<size_t>(s));
    std::memset(row + (w - s), 1, static_cast<size_t>(s));
  }
}

}  // namespace

Grid inflateGrid(const Grid& grid, double radius, InflateBorder border) {
  checkRadius(radius);
  if (border != InflateBorder::kOutsideIsObstacle && border != InflateBorder::kOutsideIgnored)
    throw Error("inflation border rule " + std::to_string(static_cast<int>(border)) +
                " is not an InflateBorder value");
  if (radius == 0.0 || grid.empty()) return grid;
  std::vector<uint8_t> mask(static_cast<size_t>(grid.width()) * static_cast<size_t>(grid.height()));
  markNearObstacles(grid, radius, mask);
  if (border == InflateBorder::kOutsideIsObstacle)
    markNearBorder(grid.width(), grid.height(), radius, mask);
  return Grid(grid.width(), grid.height(), mask);
}

}  // namespace hvg
