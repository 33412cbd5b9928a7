// The occupancy grid. Cell (x, y) is the square [x, x+1] x [y, y+1]; everything outside the
// W x H map is blocked. Occupancy is bit-packed twice (row-major and column-major, each with a
// one-cell blocked border) so that a run of cells in a row or a column is tested a word at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hvg/geometry/point.h"

namespace hvg {

/// Bits of Grid::vertexMask: which of the four cells around a lattice vertex are blocked.
enum VertexCell : uint8_t { kCellSW = 1, kCellSE = 2, kCellNW = 4, kCellNE = 8 };

/// A vertex mask with exactly one blocked cell (a convex corner).
inline bool isConvexCornerMask(uint8_t m) { return m != 0 && (m & (m - 1)) == 0; }
/// A vertex mask with exactly two blocked cells touching diagonally (a pinch).
inline bool isPinchMask(uint8_t m) { return m == (kCellSW | kCellNE) || m == (kCellSE | kCellNW); }

/// An occupancy grid, bit-packed by rows and by columns; cells outside the map are blocked. The
/// Grid owns every word-level read of the map.
class Grid {
 public:
  Grid() = default;
  /// A width x height grid with every cell free.
  Grid(int width, int height);
  /// blocked[y * width + x] != 0 marks cell (x, y) blocked. Throws hvg::Error on a size mismatch.
  Grid(int width, int height, const std::vector<uint8_t>& blocked);

  /// Cells per row.
  int width() const { return width_; }
  /// Rows.
  int height() const { return height_; }
  /// True for a grid without cells.
  bool empty() const { return width_ == 0 || height_ == 0; }

  /// Cell (x, y) is blocked; cells outside the map are blocked.
  bool blocked(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return true;
    const size_t i = static_cast<size_t>(x) + 1;
    return (rows_[static_cast<size_t>(y + 1) * rowWords_ + (i >> 6)] >> (i & 63)) & 1U;
  }
  /// Not blocked (cells outside the map are blocked).
  bool free(int x, int y) const { return !blocked(x, y); }

  /// Edits the map in place: blocks (value true) or frees cell (x, y), keeping the row-major and
  /// column-major bits consistent, and bumps revision() if the cell changed. Throws hvg::Error
  /// for a cell outside the map. Not safe while another thread reads the grid.
  void setBlocked(int x, int y, bool value);
  /// setBlocked on every cell of the rectangle [x0, x1] x [y0, y1] (inclusive, x0 <= x1,
  /// y0 <= y1, all inside the map; else hvg::Error and no change).
  void setBlockedRect(int x0, int y0, int x1, int y1, bool value);
  /// Counts the edits that changed a cell since construction. Objects that cache facts derived
  /// from the grid (the searches' lattice tables) compare it to rebuild them.
  uint64_t revision() const { return revision_; }
  /// A number no other Grid object of the process has had: a new one at construction, copy,
  /// assignment and move (edits keep it and bump revision()). (id(), revision()) names the cells'
  /// content, for caches not bound to one grid object (the HVG engine's scan tables).
  uint64_t id() const { return id_; }

  /// Copies the cells; the copy has an id() of its own.
  Grid(const Grid& other);
  /// Copies the cells; this grid gets a new id().
  Grid& operator=(const Grid& other);
  /// Takes the cells; both grids get a new id().
  Grid(Grid&& other) noexcept;
  /// Takes the cells; both grids get a new id().
  Grid& operator=(Grid&& other) noexcept;
  ~Grid() = default;

  /// Number of free cells.
  size_t freeCount() const;

  /// Which of the four cells around lattice vertex (x, y) are blocked (VertexCell bits).
  uint8_t vertexMask(int x, int y) const {
    if (x < 0 || y < 0 || x > width_ || y > height_)
      return static_cast<uint8_t>(
          (blocked(x - 1, y - 1) ? kCellSW : 0) | (blocked(x, y - 1) ? kCellSE : 0) |
          (blocked(x - 1, y) ? kCellNW : 0) | (blocked(x, y) ? kCellNE : 0));
    // Inside the lattice, cells x - 1 and x are bits x and x + 1 of the bordered rows y - 1, y.
    return static_cast<uint8_t>(cellPair(rowBits(y - 1), x) | cellPair(rowBits(y), x) << 2);
  }
  /// A lattice vertex with exactly one blocked cell among its four.
  bool isConvexCorner(int x, int y) const { return isConvexCornerMask(vertexMask(x, y)); }
  /// A lattice vertex where exactly two blocked cells touch diagonally.
  bool isPinch(int x, int y) const { return isPinchMask(vertexMask(x, y)); }
  /// The point lies in the closure of at least one free cell.
  bool inFreeClosure(const Point& p) const;
  /// A lattice vertex inside the map's closure [0, W] x [0, H].
  bool contains(const Vertex& v) const {
    return v.x >= 0 && v.y >= 0 && v.x <= width_ && v.y <= height_;
  }

  /// True if any cell (x, y0..y1) of column x is blocked (inclusive; rows outside count blocked).
  bool anyBlockedInColumn(int x, int y0, int y1) const;
  /// True if any cell (x0..x1, y) of row y is blocked (inclusive; columns outside count blocked).
  bool anyBlockedInRow(int y, int x0, int x1) const;
  /// First blocked cell x' >= x0 in row y (x' <= x1), or x1 + 1 if none.
  int firstBlockedInRow(int y, int x0, int x1) const;
  /// First blocked cell y' >= y0 in column x (y' <= y1), or y1 + 1 if none.
  int firstBlockedInColumn(int x, int y0, int y1) const;

  /// The word view of one line of cells (a row or a column): word(c) holds cells c .. c + 63 of
  /// the line, bit k = cell c + k, 1 = blocked; cells outside the map (any c, or a line outside)
  /// read blocked. Searches use it; the scans and segment tests read rowBits()/columnBits().
  class LineView {
   public:
    /// Cells c .. c + 63 of the line, bit k = cell c + k (1 = blocked).
    uint64_t word(int c) const {
      return bits_ ? wordAt(bits_, words_, static_cast<int64_t>(c) + 1) : ~uint64_t{0};
    }

   private:
    friend class Grid;
    LineView(const uint64_t* bits, size_t words) : bits_(bits), words_(words) {}
    const uint64_t* bits_;  // nullptr: a line outside the map
    size_t words_;
  };
  /// Row y of cells (cells (c, y)).
  LineView row(int y) const { return {y < 0 || y >= height_ ? nullptr : rowBits(y), rowWords_}; }
  /// Column x of cells (cells (x, c)).
  LineView column(int x) const {
    return {x < 0 || x >= width_ ? nullptr : columnBits(x), colWords_};
  }
  /// Cells (x .. x + 63, y) as one word: row(y).word(x).
  uint64_t rowWord(int y, int x) const { return row(y).word(x); }
  /// Cells (x, y .. y + 63) as one word: column(x).word(y).
  uint64_t columnWord(int x, int y) const { return column(x).word(y); }
  /// Last blocked cell x' <= x1 in row y with x' >= x0, or x0 - 1 if none (outside is blocked).
  int lastBlockedInRow(int y, int x0, int x1) const;
  /// Last blocked cell y' <= y1 in column x with y' >= y0, or y0 - 1 if none.
  int lastBlockedInColumn(int x, int y0, int y1) const;
  /// First free cell x' >= x0 in row y with x' <= x1, or x1 + 1 if none.
  int firstFreeInRow(int y, int x0, int x1) const;
  /// First free cell y' >= y0 in column x with y' <= y1, or y1 + 1 if none.
  int firstFreeInColumn(int x, int y0, int y1) const;

  /// Row-major bits: row y (-1..H) is rowWords() words; bit (x + 1) is cell (x, y).
  const uint64_t* rowBits(int y) const { return &rows_[static_cast<size_t>(y + 1) * rowWords_]; }
  /// Words per row of rowBits().
  size_t rowWords() const { return rowWords_; }
  /// Column-major bits: column x (-1..W) is columnWords() words; bit (y + 1) is cell (x, y).
  const uint64_t* columnBits(int x) const { return &cols_[static_cast<size_t>(x + 1) * colWords_]; }
  /// Words per column of columnBits().
  size_t columnWords() const { return colWords_; }

  /// The map as text, one row a line, '.' free and '@' blocked, row y = 0 first.
  std::string toString() const;

 private:
  // Bits i .. i + 63 of a bit row of `words` words; bits before 0 or past the end read 1.
  static uint64_t wordAt(const uint64_t* bits, size_t words, int64_t i) {
    const size_t w = static_cast<size_t>(i) >> 6;
    const unsigned s = static_cast<unsigned>(i & 63);
    if (i >= 0 && w + 1 < words) return (bits[w] >> s) | ((bits[w + 1] << (63 - s)) << 1);
    return wordAtEdge(bits, words, i);
  }
  static uint64_t wordAtEdge(const uint64_t* bits, size_t words, int64_t i);
  // Bits i and i + 1 of a bit row (both inside it).
  static unsigned cellPair(const uint64_t* bits, int i) {
    const size_t w = static_cast<size_t>(i) >> 6;
    const unsigned s = static_cast<unsigned>(i) & 63U;
    if (s < 63) return static_cast<unsigned>(bits[w] >> s) & 3U;
    return static_cast<unsigned>(bits[w] >> 63) | static_cast<unsigned>(bits[w + 1] & 1U) << 1;
  }
  template <class WordOf>
  static int lastSet(WordOf word, int lo, int hi);
  template <class WordOf>
  static int firstClear(WordOf word, int lo, int hi);
  static bool anyInRange(const uint64_t* bits, size_t lo, size_t hi);
  static size_t firstInRange(const uint64_t* bits, size_t lo, size_t hi);

  int width_ = 0;
  int height_ = 0;
  size_t rowWords_ = 0;
  size_t colWords_ = 0;
  uint64_t revision_ = 0;
  uint64_t id_ = newId();
  static uint64_t newId();
  std::vector<uint64_t> rows_;  // (H + 2) rows, border included
  std::vector<uint64_t> cols_;  // (W + 2) columns, border included
};

/// A grid from text rows ('.' free, anything else blocked), row y = 0 first. For tests and demos.
Grid gridFromRows(const std::vector<std::string>& rows);

}  // namespace hvg
