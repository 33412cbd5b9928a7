// GoogleTest checks shared by the search tests.
#pragma once

#include <gtest/gtest.h>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/search/grid_search.h"

namespace hvg::test {

/// r found a path from s to g that passes validatePath and whose length is its Euclidean length.
inline void expectValidSearch(const Grid& grid, const SearchResult& r, const Vertex& s,
                              const Vertex& g) {
  ASSERT_TRUE(r.found);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), s);
  EXPECT_EQ(r.path.back(), g);
  const PathCheck c = validatePath(grid, r.path);
  EXPECT_TRUE(c.valid()) << c.message << "\n" << grid.toString();
  EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
}

}  // namespace hvg::test
