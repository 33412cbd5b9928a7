#include "hvg/domain/grid.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "hvg/util/error.h"

namespace hvg {

namespace {
constexpr size_t wordsFor(int bits) { return (static_cast<size_t>(bits) + 63) / 64; }
}  // namespace

Grid::Grid(int width, int height) {
  // Limits checked before anything is allocated (docs/limits.md): a side of at most 2^20 cells
  // and at most 2^31 cells in all (the two bit copies then take at most about 512 MiB).
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 0 || height < 0) throw Error("grid size " + size + " must be non-negative");
  constexpr int kMaxSide = 1 << 20;
  constexpr uint64_t kMaxCells = uint64_t{1} << 31;
  if (width > kMaxSide || height > kMaxSide)
    throw Error("grid " + size + " has a side larger than the 2^20 (1048576) cells supported");
  const uint64_t cells = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  if (cells > kMaxCells)
    throw Error("grid " + size + " has " + std::to_string(cells) +
                " cells, more than the 2^31 (2147483648) supported; its occupancy bits alone "
                "would take " +
                std::to_string((2 * cells / 8) >> 20) + " MiB");
  width_ = width;
  height_ = height;
  rowWords_ = wordsFor(width + 2);
  colWords_ = wordsFor(height + 2);
  // Start all blocked (border and padding bits included), then free the map's cells.
  rows_.assign(static_cast<size_t>(height + 2) * rowWords_, ~uint64_t{0});
  cols_.assign(static_cast<size_t>(width + 2) * colWords_, ~uint64_t{0});
  // A map row (or column) is its border bits set and bits 1..n clear; build one and copy it.
  auto pattern = [](int n, size_t words) {
    std::vector<uint64_t> p(words, ~uint64_t{0});
    for (size_t i = 1; i <= static_cast<size_t>(n); ++i) p[i >> 6] &= ~(uint64_t{1} << (i & 63));
    return p;
  };
  const std::vector<uint64_t> row = pattern(width, rowWords_);
  const std::vector<uint64_t> col = pattern(height, colWords_);
  for (int y = 0; y < height; ++y)
    std::copy(row.begin(), row.end(),
              rows_.begin() + static_cast<std::ptrdiff_t>((y + 1) * rowWords_));
  for (int x = 0; x < width; ++x)
    std::copy(col.begin(), col.end(),
              cols_.begin() + static_cast<std::ptrdiff_t>((x + 1) * colWords_));
}

uint64_t Grid::newId() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

Grid::Grid(const Grid& other)
    : width_(other.width_),
      height_(other.height_),
      rowWords_(other.rowWords_),
      colWords_(other.colWords_),
      revision_(other.revision_),
      rows_(other.rows_),
      cols_(other.cols_) {}

Grid& Grid::operator=(const Grid& other) {
  if (this != &other) {
    Grid copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Grid::Grid(Grid&& other) noexcept
    : width_(other.width_),
      height_(other.height_),
      rowWords_(other.rowWords_),
      colWords_(other.colWords_),
      revision_(other.revision_),
      rows_(std::move(other.rows_)),
      cols_(std::move(other.cols_)) {
  other = Grid();
}

Grid& Grid::operator=(Grid&& other) noexcept {
  if (this != &other) {
    width_ = other.width_;
    height_ = other.height_;
    rowWords_ = other.rowWords_;
    colWords_ = other.colWords_;
    revision_ = other.revision_;
    rows_ = std::move(other.rows_);
    cols_ = std::move(other.cols_);
    id_ = newId();
    other.width_ = other.height_ = 0;
    other.rowWords_ = other.colWords_ = 0;
    other.revision_ = 0;
    other.rows_.clear();
    other.cols_.clear();
    other.id_ = newId();
  }
  return *this;
}

Grid::Grid(int width, int height, const std::vector<uint8_t>& blocked) : Grid(width, height) {
  if (blocked.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    throw Error("grid occupancy has " + std::to_string(blocked.size()) + " cells, expected " +
                std::to_string(static_cast<size_t>(width) * static_cast<size_t>(height)));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (blocked[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)])
        setBlocked(x, y, true);
}

void Grid::setBlocked(int x, int y, bool value) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw Error("cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                std::to_string(width_) + " x " + std::to_string(height_) + " grid");
  const size_t rx = static_cast<size_t>(x) + 1;
  const size_t cy = static_cast<size_t>(y) + 1;
  uint64_t& rw = rows_[cy * rowWords_ + (rx >> 6)];
  uint64_t& cw = cols_[rx * colWords_ + (cy >> 6)];
  const uint64_t rbit = uint64_t{1} << (rx & 63);
  const uint64_t cbit = uint64_t{1} << (cy & 63);
  if (((rw & rbit) != 0) == value) return;
  if (value) {
    rw |= rbit;
    cw |= cbit;
  } else {
    rw &= ~rbit;
    cw &= ~cbit;
  }
  ++revision_;
}

void Grid::setBlockedRect(int x0, int y0, int x1, int y1, bool value) {
  if (x0 > x1 || y0 > y1 || x0 < 0 || y0 < 0 || x1 >= width_ || y1 >= height_)
    throw Error("rectangle [" + std::to_string(x0) + ", " + std::to_string(x1) + "] x [" +
                std::to_string(y0) + ", " + std::to_string(y1) + "] is not inside the " +
                std::to_string(width_) + " x " + std::to_string(height_) + " grid");
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) setBlocked(x, y, value);
}

size_t Grid::freeCount() const {
  size_t blockedBits = 0;  // map cells only: count a row's set bits, minus its two border bits
  for (int y = 0; y < height_; ++y) {
    const uint64_t* r = rowBits(y);
    size_t n = 0;
    for (size_t w = 0; w < rowWords_; ++w) n += static_cast<size_t>(__builtin_popcountll(r[w]));
    blockedBits += n - (rowWords_ * 64 - static_cast<size_t>(width_));
  }
  return static_cast<size_t>(width_) * static_cast<size_t>(height_) - blockedBits;
}

bool Grid::inFreeClosure(const Point& p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  if (p.x < 0 || p.y < 0 || p.x > width_ || p.y > height_) return false;
  const int fx = static_cast<int>(std::floor(p.x));
  const int fy = static_cast<int>(std::floor(p.y));
  // Candidate cells: the one containing p, and its neighbours when p is on a cell boundary.
  const bool onX = std::floor(p.x) == p.x;
  const bool onY = std::floor(p.y) == p.y;
  for (int dx = onX ? -1 : 0; dx <= 0; ++dx)
    for (int dy = onY ? -1 : 0; dy <= 0; ++dy)
      if (free(fx + dx, fy + dy)) return true;
  return false;
}

bool Grid::anyInRange(const uint64_t* bits, size_t lo, size_t hi) {
  // Bits lo..hi inclusive.
  size_t wlo = lo >> 6;
  const size_t whi = hi >> 6;
  const uint64_t loMask = ~uint64_t{0} << (lo & 63);
  const uint64_t hiMask = ~uint64_t{0} >> (63 - (hi & 63));
  if (wlo == whi) return (bits[wlo] & loMask & hiMask) != 0;
  if (bits[wlo] & loMask) return true;
  for (++wlo; wlo < whi; ++wlo)
    if (bits[wlo]) return true;
  return (bits[whi] & hiMask) != 0;
}

size_t Grid::firstInRange(const uint64_t* bits, size_t lo, size_t hi) {
  size_t w = lo >> 6;
  const size_t whi = hi >> 6;
  uint64_t word = bits[w] & (~uint64_t{0} << (lo & 63));
  while (true) {
    if (w == whi) word &= ~uint64_t{0} >> (63 - (hi & 63));
    if (word) return (w << 6) + static_cast<size_t>(__builtin_ctzll(word));
    if (w == whi) return hi + 1;
    word = bits[++w];
  }
}

bool Grid::anyBlockedInColumn(int x, int y0, int y1) const {
  if (y0 > y1) return false;
  if (x < 0 || x >= width_ || y0 < 0 || y1 >= height_) return true;
  return anyInRange(columnBits(x), static_cast<size_t>(y0) + 1, static_cast<size_t>(y1) + 1);
}

bool Grid::anyBlockedInRow(int y, int x0, int x1) const {
  if (x0 > x1) return false;
  if (y < 0 || y >= height_ || x0 < 0 || x1 >= width_) return true;
  return anyInRange(rowBits(y), static_cast<size_t>(x0) + 1, static_cast<size_t>(x1) + 1);
}

int Grid::firstBlockedInRow(int y, int x0, int x1) const {
  if (x0 > x1) return x1 + 1;
  if (y < 0 || y >= height_ || x0 < 0 || x0 >= width_) return x0;
  const int hi = x1 < width_ ? x1 : width_;  // column width_ is the blocked border
  const int found = static_cast<int>(firstInRange(rowBits(y), static_cast<size_t>(x0) + 1,
                                                  static_cast<size_t>(hi) + 1)) -
                    1;
  return found <= x1 ? found : x1 + 1;
}

int Grid::firstBlockedInColumn(int x, int y0, int y1) const {
  if (y0 > y1) return y1 + 1;
  if (x < 0 || x >= width_ || y0 < 0 || y0 >= height_) return y0;
  const int hi = y1 < height_ ? y1 : height_;  // row height_ is the blocked border
  const int found = static_cast<int>(firstInRange(columnBits(x), static_cast<size_t>(y0) + 1,
                                                  static_cast<size_t>(hi) + 1)) -
                    1;
  return found <= y1 ? found : y1 + 1;
}

uint64_t Grid::wordAtEdge(const uint64_t* bits, size_t words, int64_t i) {
  if (i < 0) {
    if (i <= -64) return ~uint64_t{0};
    return (wordAt(bits, words, 0) << -i) | (~uint64_t{0} >> (64 + i));
  }
  const size_t w = static_cast<size_t>(i) >> 6;
  const unsigned s = static_cast<unsigned>(i & 63);
  const uint64_t lo = w < words ? bits[w] : ~uint64_t{0};
  const uint64_t hi = w + 1 < words ? bits[w + 1] : ~uint64_t{0};
  return (lo >> s) | ((hi << (63 - s)) << 1);
}

// The last k in [lo, hi] whose bit is set, or lo - 1; word(b) gives bits b .. b + 63.
template <class WordOf>
int Grid::lastSet(WordOf word, int lo, int hi) {
  for (int64_t top = hi; top >= lo; top -= 64) {
    const int64_t base = top - 63;
    uint64_t w = word(static_cast<int>(base));
    if (base < lo) w &= ~uint64_t{0} << (lo - base);
    if (w) return static_cast<int>(base + 63 - __builtin_clzll(w));
  }
  return lo - 1;
}

// The first k in [lo, hi] whose bit is clear, or hi + 1.
template <class WordOf>
int Grid::firstClear(WordOf word, int lo, int hi) {
  for (int64_t base = lo; base <= hi; base += 64) {
    uint64_t w = ~word(static_cast<int>(base));
    if (hi - base < 63) w &= ~uint64_t{0} >> (63 - (hi - base));
    if (w) return static_cast<int>(base + __builtin_ctzll(w));
  }
  return hi + 1;
}

int Grid::lastBlockedInRow(int y, int x0, int x1) const {
  return lastSet([&](int x) { return rowWord(y, x); }, x0, x1);
}

int Grid::lastBlockedInColumn(int x, int y0, int y1) const {
  return lastSet([&](int y) { return columnWord(x, y); }, y0, y1);
}

int Grid::firstFreeInRow(int y, int x0, int x1) const {
  return firstClear([&](int x) { return rowWord(y, x); }, x0, x1);
}

int Grid::firstFreeInColumn(int x, int y0, int y1) const {
  return firstClear([&](int y) { return columnWord(x, y); }, y0, y1);
}

std::string Grid::toString() const {
  std::string s;
  s.reserve(static_cast<size_t>(width_ + 1) * static_cast<size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) s += blocked(x, y) ? '@' : '.';
    s += '\n';
  }
  return s;
}

Grid gridFromRows(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = h > 0 ? static_cast<int>(rows[0].size()) : 0;
  Grid g(w, h);
  for (int y = 0; y < h; ++y) {
    if (static_cast<int>(rows[static_cast<size_t>(y)].size()) != w)
      throw Error("row " + std::to_string(y) + " has " +
                  std::to_string(rows[static_cast<size_t>(y)].size()) + " cells, expected " +
                  std::to_string(w));
    for (int x = 0; x < w; ++x)
      if (rows[static_cast<size_t>(y)][static_cast<size_t>(x)] != '.') g.setBlocked(x, y, true);
  }
  return g;
}

}  // namespace hvg
