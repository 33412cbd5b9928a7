// The occupancy grid: every bit-level query against a naive loop over blocked(), on random grids
// of awkward sizes (not multiples of 64, 1 x N, N x 1, 0 x 0), and the vertex classifications.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// The naive reference: cell by cell through blocked(), which is itself checked against the
// occupancy the grid was built from.
bool naiveAnyInRow(const Grid& g, int y, int x0, int x1) {
  for (int x = x0; x <= x1; ++x)
    if (g.blocked(x, y)) return true;
  return false;
}
bool naiveAnyInColumn(const Grid& g, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y)
    if (g.blocked(x, y)) return true;
  return false;
}
int naiveFirstInRow(const Grid& g, int y, int x0, int x1) {
  for (int x = x0; x <= x1; ++x)
    if (g.blocked(x, y)) return x;
  return x1 + 1;
}
int naiveFirstInColumn(const Grid& g, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y)
    if (g.blocked(x, y)) return y;
  return y1 + 1;
}

struct Size {
  int w;
  int h;
};

TEST(Grid, BitQueriesMatchNaiveLoops) {
  const Size sizes[] = {{1, 1},   {1, 70},  {70, 1},   {63, 5},  {64, 3},  {65, 4},
                        {127, 2}, {128, 2}, {130, 67}, {5, 130}, {200, 9}, {13, 13}};
  std::mt19937 rng(5);
  long long queries = 0;
  for (const Size& s : sizes) {
    for (const double density : {0.0, 0.03, 0.3, 0.97, 1.0}) {
      std::vector<uint8_t> occ(static_cast<size_t>(s.w) * static_cast<size_t>(s.h));
      for (auto& c : occ) c = (rng() % 1000) < density * 1000 ? 1 : 0;
      const Grid g(s.w, s.h, occ);
      ASSERT_EQ(g.width(), s.w);
      ASSERT_EQ(g.height(), s.h);
      size_t free = 0;
      for (int y = -2; y <= s.h + 1; ++y)
        for (int x = -2; x <= s.w + 1; ++x) {
          const bool inside = x >= 0 && y >= 0 && x < s.w && y < s.h;
          const bool expected =
              !inside ||
              occ[static_cast<size_t>(y) * static_cast<size_t>(s.w) + static_cast<size_t>(x)] != 0;
          ASSERT_EQ(g.blocked(x, y), expected) << x << "," << y;
          ASSERT_EQ(g.free(x, y), !expected);
          free += !expected;
          // The raw bit arrays (border rows/columns -1..H, -1..W included).
          if (x >= -1 && y >= -1 && x <= s.w && y <= s.h) {
            const size_t bx = static_cast<size_t>(x + 1);
            const size_t by = static_cast<size_t>(y + 1);
            ASSERT_EQ((g.rowBits(y)[bx >> 6] >> (bx & 63)) & 1U, expected ? 1U : 0U);
            ASSERT_EQ((g.columnBits(x)[by >> 6] >> (by & 63)) & 1U, expected ? 1U : 0U);
          }
        }
      EXPECT_EQ(g.freeCount(), free);
      // Ranges, including ones reaching outside and empty ones.
      for (int q = 0; q < 400; ++q) {
        const int y = static_cast<int>(rng() % static_cast<unsigned>(s.h + 4)) - 2;
        const int x = static_cast<int>(rng() % static_cast<unsigned>(s.w + 4)) - 2;
        const int a0 = static_cast<int>(rng() % static_cast<unsigned>(s.w + 4)) - 2;
        const int a1 = a0 + static_cast<int>(rng() % static_cast<unsigned>(s.w + 3)) - 1;
        const int b0 = static_cast<int>(rng() % static_cast<unsigned>(s.h + 4)) - 2;
        const int b1 = b0 + static_cast<int>(rng() % static_cast<unsigned>(s.h + 3)) - 1;
        ASSERT_EQ(g.anyBlockedInRow(y, a0, a1), naiveAnyInRow(g, y, a0, a1))
            << s.w << "x" << s.h << " row " << y << " [" << a0 << "," << a1 << "]";
        ASSERT_EQ(g.firstBlockedInRow(y, a0, a1), naiveFirstInRow(g, y, a0, a1))
            << s.w << "x" << s.h << " row " << y << " [" << a0 << "," << a1 << "]";
        ASSERT_EQ(g.anyBlockedInColumn(x, b0, b1), naiveAnyInColumn(g, x, b0, b1))
            << s.w << "x" << s.h << " column " << x << " [" << b0 << "," << b1 << "]";
        ASSERT_EQ(g.firstBlockedInColumn(x, b0, b1), naiveFirstInColumn(g, x, b0, b1))
            << s.w << "x" << s.h << " column " << x << " [" << b0 << "," << b1 << "]";
        queries += 4;
      }
    }
  }
  EXPECT_GT(queries, 50000);
}

TEST(Grid, SetBlockedKeepsBothLayoutsInStep) {
  Grid g(70, 66);
  std::mt19937 rng(9);
  for (int i = 0; i < 5000; ++i) {
    const int x = static_cast<int>(rng() % 70);
    const int y = static_cast<int>(rng() % 66);
    const bool v = rng() % 2;
    g.setBlocked(x, y, v);
    ASSERT_EQ(g.blocked(x, y), v);
    ASSERT_EQ(g.anyBlockedInColumn(x, y, y), v);
    ASSERT_EQ(g.anyBlockedInRow(y, x, x), v);
  }
  EXPECT_THROW(g.setBlocked(70, 0, true), Error);
  EXPECT_THROW(g.setBlocked(0, -1, true), Error);
}

TEST(Grid, VertexMaskCornersAndPinches) {
  const Grid g = test::randomGrid(17, 11, 0.4, 3);
  for (int y = -1; y <= 12; ++y)
    for (int x = -1; x <= 18; ++x) {
      const bool sw = g.blocked(x - 1, y - 1);
      const bool se = g.blocked(x, y - 1);
      const bool nw = g.blocked(x - 1, y);
      const bool ne = g.blocked(x, y);
      const uint8_t m = g.vertexMask(x, y);
      EXPECT_EQ((m & kCellSW) != 0, sw);
      EXPECT_EQ((m & kCellSE) != 0, se);
      EXPECT_EQ((m & kCellNW) != 0, nw);
      EXPECT_EQ((m & kCellNE) != 0, ne);
      const int count = sw + se + nw + ne;
      EXPECT_EQ(g.isConvexCorner(x, y), count == 1) << x << "," << y;
      EXPECT_EQ(g.isPinch(x, y), count == 2 && sw == ne) << x << "," << y;
      EXPECT_EQ(g.contains(Vertex{x, y}), x >= 0 && y >= 0 && x <= 17 && y <= 11);
    }
  // Hand cases, rows y = 0 first.
  const Grid h = gridFromRows({"@..", ".@.", "..."});
  EXPECT_TRUE(h.isPinch(1, 1));  // (0, 0) and (1, 1) touch diagonally
  EXPECT_FALSE(h.isConvexCorner(1, 1));
  EXPECT_TRUE(h.isConvexCorner(2, 2));  // only (1, 1) around it
  EXPECT_FALSE(h.isPinch(0, 0));        // all four blocked: three are outside
  EXPECT_EQ(h.vertexMask(0, 0), kCellSW | kCellSE | kCellNW | kCellNE);
  EXPECT_EQ(h.vertexMask(3, 3), kCellSE | kCellNW | kCellNE);
  EXPECT_EQ(h.vertexMask(2, 1), kCellNW);  // (1, 1) is its NW cell
  EXPECT_TRUE(h.isConvexCorner(2, 1));
}

TEST(Grid, InFreeClosure) {
  const Grid g = gridFromRows({"@.", ".@"});  // (0,0) and (1,1) blocked: pinch at (1, 1)
  EXPECT_TRUE(g.inFreeClosure({1, 1}));       // corner of the free cells
  EXPECT_TRUE(g.inFreeClosure({1.5, 0.5}));
  EXPECT_FALSE(g.inFreeClosure({0.5, 0.5}));
  EXPECT_TRUE(g.inFreeClosure({1, 0.5}));  // edge between (0,0) blocked and (1,0) free
  EXPECT_FALSE(g.inFreeClosure({0, 0}));   // only blocked and outside cells there
  EXPECT_TRUE(g.inFreeClosure({2, 0}));    // corner of free (1, 0)
  EXPECT_FALSE(g.inFreeClosure({2, 2}));
  EXPECT_FALSE(g.inFreeClosure({2.5, 0.5}));  // outside
  EXPECT_FALSE(g.inFreeClosure({-0.0001, 1.5}));
  EXPECT_TRUE(g.inFreeClosure({0, 1.5}));  // left border beside free (0, 1)
  EXPECT_FALSE(g.inFreeClosure({std::nan(""), 1}));
}

TEST(Grid, DegenerateSizes) {
  const Grid empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.freeCount(), 0U);
  EXPECT_TRUE(empty.blocked(0, 0));
  EXPECT_TRUE(empty.contains(Vertex{0, 0}));
  const Grid zero(0, 0);
  EXPECT_TRUE(zero.empty());
  EXPECT_TRUE(zero.anyBlockedInRow(0, 0, 0));
  EXPECT_EQ(zero.firstBlockedInRow(0, 0, 3), 0);
  EXPECT_EQ(zero.toString(), "");
  EXPECT_FALSE(zero.inFreeClosure({0, 0}));
  const Grid wide(5, 0);
  EXPECT_TRUE(wide.empty());
  EXPECT_EQ(wide.freeCount(), 0U);
  const Grid row = gridFromRows({".@..."});
  EXPECT_EQ(row.width(), 5);
  EXPECT_EQ(row.height(), 1);
  EXPECT_EQ(row.firstBlockedInRow(0, 0, 4), 1);
  EXPECT_EQ(row.firstBlockedInRow(0, 2, 3), 4);  // none: x1 + 1
  EXPECT_EQ(row.firstBlockedInRow(0, 2, 9), 5);  // the border at x = 5
  const Grid col = gridFromRows({".", ".", "@"});
  EXPECT_EQ(col.firstBlockedInColumn(0, 0, 0), 1);  // none: y1 + 1
  EXPECT_EQ(col.firstBlockedInColumn(0, 1, 2), 2);
  EXPECT_EQ(col.firstBlockedInColumn(0, -1, 1), -1);
  EXPECT_EQ(gridFromRows({}).width(), 0);
}

TEST(Grid, ConstructionErrorsAndText) {
  EXPECT_THROW(Grid(-1, 3), Error);
  EXPECT_THROW(Grid(3, -1), Error);
  EXPECT_THROW(Grid((1 << 20) + 1, 1), Error);
  EXPECT_THROW(Grid(2, 2, std::vector<uint8_t>(3, 0)), Error);
  try {
    gridFromRows({"...", ".."});
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 1"), std::string::npos) << e.what();
  }
  const Grid g = gridFromRows({".#x", "..."});  // anything but '.' is blocked
  EXPECT_EQ(g.toString(), ".@@\n...\n");
  EXPECT_EQ(gridFromRows({g.toString().substr(0, 3), "..."}).toString(), g.toString());
}

TEST(GridTest, EditsInPlaceKeepRowsAndColumnsConsistent) {
  Grid g(70, 67);  // words of both layouts are crossed by the rectangle
  EXPECT_EQ(g.revision(), 0U);
  g.setBlockedRect(60, 1, 66, 65, true);
  const uint64_t afterBlock = g.revision();
  EXPECT_EQ(afterBlock, 7U * 65U);
  for (int x = 0; x < 70; ++x) {
    EXPECT_EQ(g.anyBlockedInColumn(x, 0, 66), x >= 60 && x <= 66) << x;
    if (x >= 60 && x <= 66) {
      EXPECT_EQ(g.firstBlockedInColumn(x, 0, 66), 1) << x;
    }
  }
  EXPECT_EQ(g.firstBlockedInRow(64, 0, 69), 60);
  g.setBlocked(61, 3, true);  // already blocked: no change, no new revision
  EXPECT_EQ(g.revision(), afterBlock);
  g.setBlockedRect(60, 1, 66, 65, false);  // a door opens: back to the empty map
  EXPECT_EQ(g.freeCount(), 70U * 67U);
  EXPECT_FALSE(g.anyBlockedInRow(64, 0, 69));
  EXPECT_FALSE(g.anyBlockedInColumn(63, 0, 66));
  EXPECT_GT(g.revision(), afterBlock);
  EXPECT_THROW(g.setBlockedRect(0, 0, 70, 3, true), Error);
  EXPECT_THROW(g.setBlockedRect(5, 0, 4, 3, true), Error);
  EXPECT_EQ(g.freeCount(), 70U * 67U);  // a refused rectangle changes nothing
}

// Copies and moves make grids of their own id; edits keep it (and bump revision()).
TEST(GridTest, CopiesAndMovesGetTheirOwnId) {
  Grid a = test::randomGrid(20, 10, 0.2, 5);
  const Grid b = a;
  EXPECT_NE(a.id(), b.id());
  EXPECT_EQ(a.revision(), b.revision());
  Grid c = std::move(a);
  EXPECT_NE(c.id(), b.id());
  // A moved-from grid is empty, with an id of its own.
  EXPECT_NE(a.id(), c.id());  // NOLINT(bugprone-use-after-move,clang-analyzer-cplusplus.Move)
  EXPECT_TRUE(a.empty());     // NOLINT(bugprone-use-after-move,clang-analyzer-cplusplus.Move)
  Grid d(3, 3);
  const uint64_t before = d.id();
  d = b;
  EXPECT_NE(d.id(), before);
  EXPECT_NE(d.id(), b.id());
  const uint64_t id = d.id();
  d.setBlocked(1, 1, !d.blocked(1, 1));
  EXPECT_EQ(d.id(), id);
}

}  // namespace
}  // namespace hvg
