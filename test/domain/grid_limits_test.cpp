// The Grid's size limits (docs/limits.md): a side of at most 2^20 cells and at most 2^31 cells
// in all. Sizes beyond them are refused with hvg::Error before anything is allocated, never with
// std::bad_alloc.
#include <gtest/gtest.h>

#include <string>

#include "hvg/domain/grid.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

std::string errorOf(int w, int h) {
  try {
    Grid g(w, h);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

TEST(GridLimits, SizesBeyondTheLimitsAreRefusedBeforeAllocating) {
  // 2^20 x 2^20 passed the old side-only check and then needed about 275 GB.
  const std::string huge = errorOf(1 << 20, 1 << 20);
  EXPECT_NE(huge.find("1048576 x 1048576"), std::string::npos) << huge;
  EXPECT_NE(huge.find("more than the 2^31"), std::string::npos) << huge;
  EXPECT_NE(huge.find("262144 MiB"), std::string::npos) << huge;
  // Just over 2^31 cells, with sides well inside 2^20.
  EXPECT_NE(errorOf(65536, 32769).find("2147549184 cells"), std::string::npos);
  EXPECT_NE(errorOf((1 << 20) + 1, 1).find("side larger"), std::string::npos);
  EXPECT_NE(errorOf(1, (1 << 20) + 1).find("side larger"), std::string::npos);
  EXPECT_NE(errorOf(-1, 5).find("-1 x 5 must be non-negative"), std::string::npos);
  EXPECT_NE(errorOf(5, -7).find("non-negative"), std::string::npos);
  EXPECT_THROW(Grid(1 << 20, 1 << 20, {}), Error);  // the occupancy overload checks first too
}

TEST(GridLimits, SizesAtTheLimitsAreAccepted) {
  const Grid longRow(1 << 20, 1);
  EXPECT_EQ(longRow.width(), 1 << 20);
  EXPECT_EQ(longRow.freeCount(), size_t{1} << 20);
  EXPECT_TRUE(longRow.free((1 << 20) - 1, 0));
  EXPECT_TRUE(longRow.blocked(1 << 20, 0));
  const Grid longColumn(2, 1 << 20);
  EXPECT_EQ(longColumn.freeCount(), size_t{2} << 20);
  EXPECT_EQ(errorOf(0, 0), "");
  EXPECT_EQ(errorOf(1 << 16, 1 << 15), "");  // exactly 2^31 cells: the limit itself
}

}  // namespace
}  // namespace hvg
