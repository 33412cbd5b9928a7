#include "hvg/search/astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/path_validator.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// Every step of the path is one allowed lattice move, turns at pinches keep the wedge, the
// path is valid by the geometry rules and its length is the reported one.
void expectLatticePath(const Grid& g, const SearchResult& r, const Vertex& s, const Vertex& t) {
  ASSERT_TRUE(r.found);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), s);
  EXPECT_EQ(r.path.back(), t);
  int previous = -1;
  for (size_t i = 1; i < r.path.size(); ++i) {
    const int dx = r.path[i].x - r.path[i - 1].x;
    const int dy = r.path[i].y - r.path[i - 1].y;
    int dir = -1;
    for (int d = 0; d < 8; ++d)
      if (kDirX[d] == dx && kDirY[d] == dy) dir = d;
    ASSERT_GE(dir, 0) << "step " << i << " is not a single lattice move";
    EXPECT_TRUE(canMove(g, r.path[i - 1], dir)) << "step " << i;
    if (previous >= 0) {
      EXPECT_TRUE(canTurn(g, r.path[i - 1], previous, dir)) << "turn " << i;
    }
    previous = dir;
  }
  const PathCheck check = validatePath(g, r.path);
  EXPECT_TRUE(check.valid()) << check.message;
  EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
}

// An independent reference: Dijkstra over states (vertex, direction it was entered by) with
// canMove/canTurn straight from lattice_moves.h and double costs.
double referenceLength(const Grid& g, const Vertex& s, const Vertex& t) {
  if (s == t) return 0.0;
  const int w = g.width() + 1;
  const int h = g.height() + 1;
  const auto state = [&](int x, int y, int d) { return (static_cast<size_t>(y) * w + x) * 9 + d; };
  std::vector<double> dist(static_cast<size_t>(w) * h * 9, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[state(s.x, s.y, 8)] = 0.0;
  open.push({0.0, state(s.x, s.y, 8)});
  while (!open.empty()) {
    const auto [d0, st] = open.top();
    open.pop();
    if (d0 > dist[st]) continue;
    const int arrived = static_cast<int>(st % 9);
    const size_t v = st / 9;
    const int x = static_cast<int>(v % w);
    const int y = static_cast<int>(v / w);
    if (x == t.x && y == t.y) return d0;
    for (int d = 0; d < 8; ++d) {
      if (!canMove(g, Vertex{x, y}, d)) continue;
      if (arrived < 8 && !canTurn(g, Vertex{x, y}, arrived, d)) continue;
      const size_t next = state(x + kDirX[d], y + kDirY[d], d);
      const double nd = d0 + (isDiagonal(d) ? kSqrt2 : 1.0);
      if (nd < dist[next]) {
        dist[next] = nd;
        open.push({nd, next});
      }
    }
  }
  return -1.0;
}

TEST(Octile, ExactComparisonNearTies) {
  // Pell-number pairs: a / b approximates sqrt2 from alternating sides.
  EXPECT_EQ(compareOctile({3, 0}, {0, 2}), 1);       // 3 > 2.828
  EXPECT_EQ(compareOctile({7, 0}, {0, 5}), -1);      // 7 < 7.071
  EXPECT_EQ(compareOctile({17, 0}, {0, 12}), 1);     // 17 > 16.97
  EXPECT_EQ(compareOctile({239, 0}, {0, 169}), -1);  // 239 < 239.002
  EXPECT_EQ(compareOctile({665857, 0}, {0, 470832}), 1);
  EXPECT_EQ(compareOctile({1000, 5}, {1000, 5}), 0);
  EXPECT_EQ(compareOctile({1, 1}, {2, 0}), 1);
  EXPECT_EQ(compareOctile({0, 3}, {4, 0}), 1);
  EXPECT_EQ(compareOctile({2, 0}, {2, 1}), -1);
  // Large counts (near 2^31) still compare exactly.
  EXPECT_EQ(compareOctile({1518500248, 0}, {0, 1073741823}), -1);  // sqrt2 * b = 1518500248.57
  EXPECT_EQ(compareOctile({1518500249, 0}, {0, 1073741823}), 1);
  EXPECT_EQ(compareOctile({0, 1073741823}, {1518500249, 0}), -1);
  const OctileLength d = octileDistance({1, 2}, {7, -1});
  EXPECT_EQ(d.straight, 3);
  EXPECT_EQ(d.diagonal, 3);
}

TEST(AStar, OpenGridGivesOctileDistance) {
  const Grid g(10, 6);
  AStar astar(g);
  EXPECT_STREQ(astar.name(), "astar");
  const SearchResult r = astar.search({0, 0}, {10, 3});
  expectLatticePath(g, r, {0, 0}, {10, 3});
  EXPECT_NEAR(r.length, 7 + 3 * kSqrt2, 1e-12);
  EXPECT_EQ(r.path.size(), 11U);
}

TEST(AStar, PinchMustNotBeCrossedAndDetourIsLonger) {
  // Cells (1,1) and (2,2) blocked: vertex (2,2) is a pinch (free wedges NW and SE).
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  ASSERT_TRUE(g.isPinch(2, 2));
  AStar astar(g);
  const SearchResult r = astar.search({1, 3}, {3, 1});
  expectLatticePath(g, r, {1, 3}, {3, 1});
  // Through the pinch would be 2 * sqrt2; the path must go around a blocked cell.
  EXPECT_GT(r.length, 2 * kSqrt2 + 0.5);
  EXPECT_NEAR(r.length, referenceLength(g, {1, 3}, {3, 1}), 1e-9);
  // Turning at the pinch within one wedge is fine: (1,3) -> (2,2) -> (1,2)... any path along
  // the NW wedge reaches (2,2) itself.
  const SearchResult toPinch = astar.search({1, 3}, {2, 2});
  expectLatticePath(g, toPinch, {1, 3}, {2, 2});
  EXPECT_NEAR(toPinch.length, kSqrt2, 1e-12);
  // From the pinch, both wedges are open to a path that starts there.
  const SearchResult fromPinch = astar.search({2, 2}, {3, 1});
  expectLatticePath(g, fromPinch, {2, 2}, {3, 1});
  EXPECT_NEAR(fromPinch.length, kSqrt2, 1e-12);
}

TEST(AStar, PinchOnlyConnectionMeansNoPath) {
  // Two free cells that touch only at the pinch vertex (1,1).
  const Grid g = gridFromRows({".@", "@."});
  ASSERT_TRUE(g.isPinch(1, 1));
  AStar astar(g);
  const SearchResult r = astar.search({0, 0}, {2, 2});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.path.empty());
  // The pinch itself is reachable from both sides.
  EXPECT_TRUE(astar.search({0, 0}, {1, 1}).found);
  EXPECT_TRUE(astar.search({2, 2}, {1, 1}).found);
}

TEST(AStar, OneCellCorridorsReachBothWalls) {
  // A horizontal corridor one cell wide (row 1) and a vertical one (column 5).
  const Grid g = gridFromRows({"@@@@@.@", ".......", "@@@@@.@", "@@@@@.@"});
  AStar astar(g);
  for (const auto& [s, t, len] : std::vector<std::tuple<Vertex, Vertex, double>>{
           {{0, 1}, {7, 1}, 7.0},
           {{0, 2}, {7, 2}, 7.0},
           {{0, 1}, {7, 2}, 6 + kSqrt2},
           {{0, 2}, {5, 1}, 4 + kSqrt2},
           {{5, 4}, {6, 4}, 1.0},
           {{0, 1}, {6, 4}, 5 + 2 * kSqrt2},
       }) {
    const SearchResult r = astar.search(s, t);
    expectLatticePath(g, r, s, t);
    EXPECT_NEAR(r.length, referenceLength(g, s, t), 1e-9);
    EXPECT_NEAR(r.length, len, 1e-9) << s.x << "," << s.y << " -> " << t.x << "," << t.y;
  }
}

TEST(AStar, StartEqualsGoal) {
  const Grid g = gridFromRows({"..", ".@"});
  AStar astar(g);
  const SearchResult r = astar.search({1, 1}, {1, 1});
  EXPECT_TRUE(r.found);
  ASSERT_EQ(r.path.size(), 1U);
  EXPECT_EQ(r.path[0], (Vertex{1, 1}));
  EXPECT_EQ(r.length, 0.0);
}

TEST(AStar, UnreachableGoal) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@.."});
  AStar astar(g);
  const SearchResult r = astar.search({0, 0}, {5, 3});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.path.empty());
  EXPECT_GT(r.expanded, 0U);
  // The wall's own sides are reachable from their side.
  EXPECT_TRUE(astar.search({0, 0}, {2, 3}).found);
  EXPECT_TRUE(astar.search({5, 0}, {3, 3}).found);
}

TEST(AStar, BadEndpointsThrowNamingWhichAndWhere) {
  const Grid g = gridFromRows({"...", ".@@", ".@@"});  // vertex (2,2) has all four cells blocked
  AStar astar(g);
  const auto message = [&](const Vertex& s, const Vertex& t) {
    try {
      astar.search(s, t);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({-1, 0}, {0, 0}).find("start (-1, 0) is outside"), std::string::npos);
  EXPECT_NE(message({0, 0}, {4, 0}).find("goal (4, 0) is outside"), std::string::npos);
  EXPECT_NE(message({0, 0}, {3, 4}).find("goal (3, 4)"), std::string::npos);
  EXPECT_NE(message({2, 2}, {0, 0}).find("start (2, 2) touches no free cell"), std::string::npos);
  EXPECT_NE(message({0, 0}, {2, 2}).find("goal (2, 2) touches no free cell"), std::string::npos);
  EXPECT_EQ(message({0, 0}, {1, 1}), "no error");
  // The corner vertex (3, 0) touches the free cell (2, 0): a valid end.
  EXPECT_EQ(message({0, 0}, {3, 0}), "no error");
}

TEST(AStar, BadWeightThrows) {
  const Grid g(3, 3);
  EXPECT_THROW(AStar(g, 0.5), Error);
  EXPECT_THROW(AStar(g, std::nan("")), Error);
  EXPECT_THROW(AStar(g, std::numeric_limits<double>::infinity()), Error);
  EXPECT_STREQ(AStar(g, 2.0).name(), "wastar");
  EXPECT_STREQ(AStar(g, 1.0).name(), "astar");
}

TEST(AStar, MatchesReferenceOnRandomGrids) {
  int checked = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const double density = 0.05 * static_cast<double>(seed % 9);
    const Grid g = test::randomGrid(9, 7, density, seed);
    AStar astar(g);
    std::mt19937_64 rng(seed * 977);
    for (int q = 0; q < 60; ++q) {
      const Vertex s{static_cast<int>(rng() % 10), static_cast<int>(rng() % 8)};
      const Vertex t{static_cast<int>(rng() % 10), static_cast<int>(rng() % 8)};
      if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
      const double ref = referenceLength(g, s, t);
      const SearchResult r = astar.search(s, t);
      ASSERT_EQ(r.found, ref >= 0) << "seed " << seed << "\n" << g.toString();
      if (!r.found) continue;
      expectLatticePath(g, r, s, t);
      EXPECT_NEAR(r.length, ref, 1e-9) << "seed " << seed;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(AStar, WeightedIsBoundedSuboptimal) {
  int checked = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Grid g = test::randomGrid(48, 40, 0.3, seed);
    AStar astar(g);
    for (double w : {1.5, 3.0}) {
      AStar weighted(g, w);
      std::mt19937_64 rng(seed);
      for (int q = 0; q < 40; ++q) {
        const Vertex s{static_cast<int>(rng() % 49), static_cast<int>(rng() % 41)};
        const Vertex t{static_cast<int>(rng() % 49), static_cast<int>(rng() % 41)};
        if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
        const SearchResult opt = astar.search(s, t);
        const SearchResult sub = weighted.search(s, t);
        ASSERT_EQ(opt.found, sub.found);
        if (!opt.found) continue;
        expectLatticePath(g, sub, s, t);
        EXPECT_GE(sub.length, opt.length - 1e-9);
        EXPECT_LE(sub.length, w * opt.length + 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(AStar, ReusedSearchGivesTheSameAnswers) {
  const Grid g = test::randomGrid(40, 40, 0.25, 7);
  AStar reused(g);
  std::mt19937_64 rng(3);
  for (int q = 0; q < 50; ++q) {
    const Vertex s{static_cast<int>(rng() % 41), static_cast<int>(rng() % 41)};
    const Vertex t{static_cast<int>(rng() % 41), static_cast<int>(rng() % 41)};
    if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
    AStar fresh(g);
    const SearchResult a = reused.search(s, t);
    const SearchResult b = fresh.search(s, t);
    ASSERT_EQ(a.found, b.found);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.path, b.path);  // deterministic tie-breaking
    EXPECT_EQ(a.expanded, b.expanded);
  }
}

TEST(Planners, NamesAndErrors) {
  const Grid g(4, 4);
  const std::vector<std::string> names = searchNames();
  ASSERT_GE(names.size(), 3U);
  EXPECT_EQ(names[0], "astar");
  EXPECT_EQ(names[1], "wastar");
  EXPECT_EQ(names[2], "jps");
  for (const std::string& n : names) {
    const auto s = makeSearch(n, g);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(n, s->name());
    const SearchResult r = s->search({0, 0}, {4, 3});
    EXPECT_TRUE(r.found) << n;
  }
  EXPECT_STREQ(makeSearch("wastar", g, 2.0)->name(), "wastar");
  EXPECT_THROW(makeSearch("wastar", g, 0.9), Error);
  try {
    makeSearch("dijkstra", g);
    FAIL() << "no error for an unknown search";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("dijkstra"), std::string::npos);
    for (const std::string& n : names) EXPECT_NE(what.find(n), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hvg
