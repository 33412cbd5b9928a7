#include "hvg/domain/lattice_moves.h"

namespace hvg {

bool canMove(const Grid& g, const Vertex& v, int dir) {
  const int x = v.x;
  const int y = v.y;
  switch (dir) {
    case kE:
      return g.free(x, y) || g.free(x, y - 1);
    case kN:
      return g.free(x - 1, y) || g.free(x, y);
    case kW:
      return g.free(x - 1, y) || g.free(x - 1, y - 1);
    case kS:
      return g.free(x - 1, y - 1) || g.free(x, y - 1);
    case kNE:
      return g.free(x, y);
    case kNW:
      return g.free(x - 1, y);
    case kSW:
      return g.free(x - 1, y - 1);
    case kSE:
      return g.free(x, y - 1);
    default:
      return false;
  }
}

int pinchWedge(uint8_t mask, double dx, double dy) {
  if (mask == (kCellSW | kCellNE)) {  // free wedges: NW (0) and SE (1)
    if (dx <= 0 && dy >= 0 && (dx != 0 || dy != 0)) return 0;
    if (dx >= 0 && dy <= 0 && (dx != 0 || dy != 0)) return 1;
    return -1;
  }
  if (mask == (kCellSE | kCellNW)) {  // free wedges: SW (0) and NE (1)
    if (dx <= 0 && dy <= 0 && (dx != 0 || dy != 0)) return 0;
    if (dx >= 0 && dy >= 0 && (dx != 0 || dy != 0)) return 1;
    return -1;
  }
  return -1;
}

bool canTurn(const Grid& g, const Vertex& v, int arrivedBy, int leaveBy) {
  const uint8_t m = g.vertexMask(v.x, v.y);
  if (m != (kCellSW | kCellNE) && m != (kCellSE | kCellNW)) return true;
  const int back = opposite(arrivedBy);
  return pinchWedge(m, kDirX[back], kDirY[back]) == pinchWedge(m, kDirX[leaveBy], kDirY[leaveBy]);
}

}  // namespace hvg
