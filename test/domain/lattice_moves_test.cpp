// Corner-lattice moves: canMove agrees with segment validity on random grids, and the
// pinch-wedge table of canTurn and pinchWedge is checked entry by entry.
#include <gtest/gtest.h>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "support/test_support.h"

namespace hvg {
namespace {

TEST(LatticeMoves, DirectionTables) {
  for (int d = 0; d < 8; ++d) {
    EXPECT_EQ(kDirX[opposite(d)], -kDirX[d]);
    EXPECT_EQ(kDirY[opposite(d)], -kDirY[d]);
    EXPECT_EQ(isDiagonal(d), kDirX[d] != 0 && kDirY[d] != 0);
  }
  EXPECT_EQ(kDirX[kE], 1);
  EXPECT_EQ(kDirY[kN], 1);
  EXPECT_EQ(kDirX[kSW], -1);
  EXPECT_EQ(kDirY[kSW], -1);
}

TEST(LatticeMoves, CanMoveIsTheUnitSegmentRule) {
  // A unit move along an edge is allowed iff a cell beside it is free, a diagonal one iff the
  // crossed cell is free: exactly the validity of the unit segment (which also rules out every
  // move leaving the map's closure).
  long long checked = 0;
  for (int m = 0; m < 60; ++m) {
    const int w = 1 + m % 9;
    const int h = 1 + (m * 5) % 11;
    const Grid g = test::randomGrid(w, h, 0.1 * (m % 7), static_cast<uint64_t>(m));
    for (int y = -1; y <= h + 1; ++y)
      for (int x = -1; x <= w + 1; ++x)
        for (int d = 0; d < 8; ++d) {
          const Vertex v{x, y};
          const Vertex u{x + kDirX[d], y + kDirY[d]};
          const bool inside = g.contains(v) && g.contains(u);
          EXPECT_EQ(canMove(g, v, d), inside && lineOfSight(g, v, u))
              << "(" << x << "," << y << ") dir " << d << "\n"
              << g.toString();
          ++checked;
        }
  }
  EXPECT_GT(checked, 10000);
}

TEST(LatticeMoves, CanMoveHandCases) {
  const Grid g = gridFromRows({".@", ".."});  // (1, 0) blocked
  EXPECT_TRUE(canMove(g, {1, 0}, kN));        // between free (0, 0) and blocked (1, 0)
  EXPECT_TRUE(canMove(g, {1, 1}, kE));        // between blocked (1, 0) and free (1, 1)
  EXPECT_FALSE(canMove(g, {1, 0}, kE));       // between blocked (1, 0) and the outside
  EXPECT_FALSE(canMove(g, {1, 0}, kNE));      // across blocked (1, 0)
  EXPECT_TRUE(canMove(g, {0, 0}, kNE));
  EXPECT_FALSE(canMove(g, {0, 0}, kW));  // off the map
  EXPECT_FALSE(canMove(g, {0, 0}, kSW));
  EXPECT_FALSE(canMove(g, {1, 0}, 8));  // not a direction
}

TEST(LatticeMoves, PinchWedgeTable) {
  const uint8_t swNe = kCellSW | kCellNE;  // free NW (wedge 0) and SE (wedge 1)
  const uint8_t seNw = kCellSE | kCellNW;  // free SW (wedge 0) and NE (wedge 1)
  // Each axis direction belongs to the wedge of the free cell it borders.
  const int swNeWedge[8] = {1, -1, 0, 0, 0, -1, 1, 1};  // E NE N NW W SW S SE
  const int seNwWedge[8] = {1, 1, 1, -1, 0, 0, 0, -1};
  for (int d = 0; d < 8; ++d) {
    EXPECT_EQ(pinchWedge(swNe, kDirX[d], kDirY[d]), swNeWedge[d]) << d;
    EXPECT_EQ(pinchWedge(seNw, kDirX[d], kDirY[d]), seNwWedge[d]) << d;
  }
  // Other directions by quadrant; the zero vector and non-pinch masks have no wedge.
  EXPECT_EQ(pinchWedge(swNe, -0.3, 2.0), 0);
  EXPECT_EQ(pinchWedge(swNe, 0.3, -2.0), 1);
  EXPECT_EQ(pinchWedge(swNe, 0.3, 2.0), -1);
  EXPECT_EQ(pinchWedge(seNw, -0.3, -2.0), 0);
  EXPECT_EQ(pinchWedge(seNw, 0.3, 2.0), 1);
  EXPECT_EQ(pinchWedge(swNe, 0, 0), -1);
  EXPECT_EQ(pinchWedge(kCellSW, -1, 1), -1);
  EXPECT_EQ(pinchWedge(0, 1, 0), -1);
  EXPECT_EQ(pinchWedge(kCellSW | kCellNE | kCellNW, 1, -1), -1);
}

TEST(LatticeMoves, CanTurnAtPinchesOnly) {
  const Grid sw = gridFromRows({"....", ".@..", "..@.", "...."});  // SW/NE pinch at (2, 2)
  const Grid se = gridFromRows({"....", "..@.", ".@..", "...."});  // SE/NW pinch at (2, 2)
  // Wedge of each direction leaving (2, 2), -1 into a blocked cell.
  const int swWedge[8] = {1, -1, 0, 0, 0, -1, 1, 1};
  const int seWedge[8] = {1, 1, 1, -1, 0, 0, 0, -1};
  for (int in = 0; in < 8; ++in)
    for (int out = 0; out < 8; ++out) {
      // Arriving by direction `in` means coming from the side opposite(in).
      const int from = opposite(in);
      if (swWedge[from] >= 0 && swWedge[out] >= 0) {
        EXPECT_EQ(canTurn(sw, {2, 2}, in, out), swWedge[from] == swWedge[out]) << in << " " << out;
      }
      if (seWedge[from] >= 0 && seWedge[out] >= 0) {
        EXPECT_EQ(canTurn(se, {2, 2}, in, out), seWedge[from] == seWedge[out]) << in << " " << out;
      }
      // Elsewhere every turn is allowed.
      EXPECT_TRUE(canTurn(sw, {1, 1}, in, out));
      EXPECT_TRUE(canTurn(sw, {3, 3}, in, out));
      EXPECT_TRUE(canTurn(se, {0, 0}, in, out));
    }
  // Straight through the pinch: never.
  EXPECT_FALSE(canTurn(sw, {2, 2}, kSE, kSE));
  EXPECT_FALSE(canTurn(sw, {2, 2}, kE, kE));
  EXPECT_FALSE(canTurn(sw, {2, 2}, kS, kS));
  EXPECT_FALSE(canTurn(se, {2, 2}, kNE, kNE));
  EXPECT_TRUE(canTurn(sw, {2, 2}, kSE, kNW));  // back the way it came
}

}  // namespace
}  // namespace hvg
