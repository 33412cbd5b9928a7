// Maps that change between queries: every search object notices Grid::revision() and answers
// the next query on the edited map exactly as a search built on the edited map does.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "hvg/domain/path_validator.h"
#include "hvg/search/planners.h"
#include "support/search_checks.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// The same search reused across edits gives the path a fresh search gives on the edited map.
void expectAsFresh(const std::string& name, GridSearch& reused, const Grid& grid, const Vertex& s,
                   const Vertex& g, const std::string& when) {
  const SearchResult r = reused.search(s, g);
  const SearchResult fresh = makeSearch(name, grid)->search(s, g);
  ASSERT_EQ(r.found, fresh.found) << name << " " << when;
  if (!r.found) return;
  test::expectValidSearch(grid, r, s, g);
  EXPECT_EQ(r.path, fresh.path) << name << " " << when;
  EXPECT_DOUBLE_EQ(r.length, fresh.length) << name << " " << when;
}

// Two rooms joined by a door in a wall; the door closes, another opens, then the wall goes.
TEST(MapEdits, DoorsCloseAndOpen) {
  for (const std::string& name : searchNames()) {
    Grid grid(40, 30);
    grid.setBlockedRect(19, 0, 20, 29, true);    // the wall
    grid.setBlockedRect(19, 24, 20, 26, false);  // door near the top
    const Vertex s{2, 3}, g{37, 4};
    std::unique_ptr<GridSearch> search = makeSearch(name, grid);
    const SearchResult viaTop = search->search(s, g);
    ASSERT_TRUE(viaTop.found) << name;
    expectAsFresh(name, *search, grid, s, g, "door at the top");

    grid.setBlockedRect(19, 24, 20, 26, true);  // close it
    const SearchResult closed = search->search(s, g);
    EXPECT_FALSE(closed.found) << name << ": the only door is closed";
    expectAsFresh(name, *search, grid, s, g, "no door");

    grid.setBlockedRect(19, 2, 20, 5, false);  // a door near the bottom: a shorter way
    const SearchResult viaBottom = search->search(s, g);
    ASSERT_TRUE(viaBottom.found) << name;
    EXPECT_LT(viaBottom.length, viaTop.length) << name;
    expectAsFresh(name, *search, grid, s, g, "door at the bottom");

    grid.setBlockedRect(19, 0, 20, 29, false);  // no wall
    expectAsFresh(name, *search, grid, s, g, "no wall");
    expectAsFresh(name, *search, grid, g, s, "no wall, backwards");
  }
}

// A corridor closed by single cells (pinches appear and vanish) on random maps, many queries.
TEST(MapEdits, RandomEditsBetweenQueries) {
  for (const std::string& name : searchNames()) {
    for (uint64_t seed = 0; seed < 3; ++seed) {
      Grid grid = test::randomGrid(48, 36, 0.25, seed);
      std::unique_ptr<GridSearch> search = makeSearch(name, grid);
      std::mt19937_64 rng(seed);
      for (int round = 0; round < 12; ++round) {
        const Vertex s = test::randomVertexTouchingFree(grid, rng);
        const Vertex g = test::randomVertexTouchingFree(grid, rng);
        expectAsFresh(name, *search, grid, s, g, "round " + std::to_string(round));
        // Edit a few cells away from the endpoints' own cells, then query again.
        for (int k = 0; k < 6; ++k) {
          const int x = static_cast<int>(rng() % 48), y = static_cast<int>(rng() % 36);
          if (std::abs(x - s.x) < 2 && std::abs(y - s.y) < 2) continue;
          if (std::abs(x - g.x) < 2 && std::abs(y - g.y) < 2) continue;
          grid.setBlocked(x, y, !grid.blocked(x, y));
        }
      }
    }
  }
}

}  // namespace
}  // namespace hvg
