// Instances the property suite (or the oracles' own cross-checks) once failed on, pasted whole.
// Each is checked with every property of the suite.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exact.h"
#include "path_gen.h"
#include "property_check.h"

namespace hvg::test {
namespace {

void expectProperties(const std::vector<std::string>& rows, const Path& p) {
  const Grid grid = gridFromRows(rows);
  const exact::ExactPath global = exact::globalShortestPath(grid, p.front(), p.back());
  ASSERT_TRUE(global.found);
  exact::HomotopicOracle homotopic(grid);
  const exact::HomotopyWord words(grid);
  Engines engines;
  PropertyStats stats;
  EXPECT_EQ(checkPath(grid, p, global, homotopic, words, engines, stats, "regression"), "");
}

// Oracle: the start on a triangulation edge made the funnel put its apex on the first portal.
TEST(Regression, OracleStartOnThePortal) {
  const std::vector<std::string> rows{
      "....@.@", "...@@..", "@..@@@@", "@.@@...", ".@...@@", "@...@.@", "@@.@@@.", "@....@@",
      ".@..@@@", ".@....@", "@..@...", ".@@..@@", "@......", ".....@.", ".@....@", ".@@@@..",
      "...@.@@", "@......", "....@.@", "@@@..@@", ".@@@@@.", "@.@@.@."};
  const Grid grid = gridFromRows(rows);
  const Path opt{{3, 18}, {1, 16}, {1, 14}, {3, 13}};
  const exact::ExactPath global = exact::globalShortestPath(grid, {3, 18}, {3, 13});
  ASSERT_TRUE(global.found);
  EXPECT_EQ(global.path, opt);
  EXPECT_NEAR(exact::homotopicShortestPath(grid, opt).length, global.length, 1e-12);
  expectProperties(rows, {{3, 18}, {2, 17}, {1, 16}, {1, 15}, {1, 14}, {2, 13}, {3, 13}});
}

// HVG: a non-lattice path that runs down x = 7 and back up the same line (a corner-cut U-turn)
// made HvgEngine::run loop in pathCrossings (seed 1 of Property.SmallMaps, detour-cut).
TEST(Regression, HvgUTurnAlongALatticeLine) {
  const std::vector<std::string> rows{"@@.@...@", "..@..@..", "........", ".@@@....", "..@...@.",
                                      "...@....", ".@....@.", "@@@@@@@.", "...@....", "........"};
  expectProperties(rows, {{0, 8},
                          {1.6099999999999999, 8},
                          {2.21, 8.2100000000000009},
                          {3, 9},
                          {4, 9},
                          {4.915, 8.0850000000000009},
                          {5.6200000000000001, 8},
                          {7, 8},
                          {7, 6.8300000000000001},
                          {7, 6.4299999999999997},
                          {7, 8},
                          {5.29, 8},
                          {4.5800000000000001, 8.4199999999999999},
                          {4, 9},
                          {3, 9},
                          {2.4350000000000001, 8.4350000000000005},
                          {2.1099999999999999, 8.1099999999999994},
                          {3, 9},
                          {4, 9},
                          {4.8150000000000004, 8.1850000000000005},
                          {5.5199999999999996, 8},
                          {7, 8},
                          {7, 6},
                          {6, 6}});
}

TEST(Regression, HvgUTurnMinimal) {
  const std::vector<std::string> rows{"@@.@...@", "..@..@..", "........", ".@@@....", "..@...@.",
                                      "...@....", ".@....@.", "@@@@@@@.", "...@....", "........"};
  expectProperties(rows, {{6, 8}, {7, 8}, {7, 6.83}, {7, 6.43}, {7, 8}, {6, 8}});
}

// HVG (engine of 3abb4f9's day, before its later fixes): longer than the shortest path in the
// input's own class, which here is the global optimum (seed 14 of Property.SmallMaps, wastar and
// jps paths).
TEST(Regression, HvgMissedTheOptimumOfItsClass) {
  const std::vector<std::string> rows{
      ".@@....@...........", ".........@.....@...", "..@..@....@.@@.....", "@..........@@@.@...",
      "@...@@..@.......@..", ".............@.....", ".@..@.@......@.@.@.", "...@@..........@...",
      "@.@@..@..@...@.@@.@", "@.....@..@.........", "@......@...@.....@.", ".....@......@@.....",
      "@..............@@@.", ".......@..@@@@.....", ".@......@.@........"};
  expectProperties(rows, {{18, 4}, {16, 6}, {15, 6}, {8, 13}, {3, 13}});
  expectProperties(rows, {{18, 4}, {16, 6}, {15, 6}, {10, 11}, {5, 11}, {3, 13}});
  expectProperties(rows, {{18, 4},
                          {17, 5},
                          {16, 6},
                          {15, 6},
                          {14, 7},
                          {13, 8},
                          {12, 9},
                          {11, 10},
                          {10, 11},
                          {9, 11},
                          {8, 11},
                          {7, 11},
                          {6, 11},
                          {5, 11},
                          {4, 12},
                          {3, 13}});
}

// Oracle: the goal (a free vertex) on the triangulation edge from the apex to a corner made the
// funnel go round that corner (seed 1000809 of the soak: a one-step path, homotopic length 3).
TEST(Regression, OracleGoalOnTheApexEdge) {
  const std::vector<std::string> rows{
      "..@....@.@..@@@@@@..@@.@..@@.@@@....@.......@.@@.@...@@@@@..@",
      "...@@..@.@@.@@@...@@..@......@@.@.@..@@.@@@@...........@.....",
      "...@@@..@.@@...@.@...@@.@@...@@...@.@@..@@@@..@@..@@.@..@@.@@",
      "@.......@.@...@@..@..@.@....@.@@@...@.@.@@.@.....@@..@..@....",
      "@@...@.@...@..@.@.@..@@.@....@.....@.@@@.@@@.@@@.@..@......@@",
      "@.@..........@.@..@@..@..@..@.@...@.@.....@@..@...@@@@@....@.",
      ".@@@..@..@.@@..@..@@.@@.@@.......@..@@...@@@..@@....@.@...@..",
      "..@.@...@.....@@@@@..@@@..@..@@.@........@@.@@.......@.@.@.@.",
      "..@@.@.@.@....@..@.@.@.....@.@@@..@@..@.@..@.@.@@@.@@@.@.@..@",
      "@....@@.....@@@@@@@......@.....@..@@@@.@.@.@...@@...@@...@..@",
      "@....@@.@..@@@@@@@@@@@@.@@...@.@@.@@..@@.@@@@@...@...@.@@.@@.",
      ".@..@...@...@.......@.....@..@@...@.@.@.@...@@...@........@..",
      ".@@@@.@..@.@...@@@....@...@.....@@@@@.....@@..@@@.@...@......",
      "@@...@.@..@.@.@..@.@@@...@..@.........@..@..@..@....@..@.....",
      ".@..@@..@..@@..@@@@..@@....@..@....@@..@@.@.@@.@@....@......@",
      "@.@@@@.@.@...@....@@@..@....@.@..@@..@.@.......@@.@....@.@@@.",
      "....@...@@@@....@@..@........@.@@..@.@@@.@.@..@@..@....@..@..",
      "..@....@.@.@@...@...@...@@@...@@@...@..@@..@....@@...@.@.@...",
      "@@@@@.@@.@.@@....@.@@.........@.@.@.@.@.@@@...@..@.....@.@..@",
      "@.@..@.@@.@.@.@.@...@...@..@.@@@@.@.....@@@.@.@@.@@...@@....@",
      "..@@..@.@..@.@.@@.@@.@..@@.....@@.@..@@....@@..@.@@@.....@...",
      "..@.@...@@..@@@......@@..@..@@@@...@@.@.@.......@.@@@.@@@@..@",
      "@@@.@@.....@....@..@.....@.@@.@@...@@@@@@..@...@..@@@.@@.....",
      "@.@@@...@@.@@@@@.....@@.@..@@....@.@@@..@@@..@...@@....@....@",
      "@@..@@@...@@@@@..@@...@@@@.@.@.......@...@@.@@..@@.@.@@..@.@@",
      ".@.@.@@@...@@@@.....@@...@@..@..@@.@@@..@.@..@@.@..@......@@@",
      ".@...@@@@@.@@@.@...@.@......@@.@..@@.@..@.@@....@.@@@@@......",
      "..@@@..@.....@.@@.@..@@......@.@@.@..@@.@.@........@@@@@@@.@."};
  const Grid grid = gridFromRows(rows);
  const exact::ExactPath r = exact::homotopicShortestPath(grid, {{49, 1}, {49, 2}});
  EXPECT_EQ(r.path, (Path{{49, 1}, {49, 2}}));
  expectProperties(rows, {{49, 1}, {49, 2}});
}

}  // namespace
}  // namespace hvg::test
