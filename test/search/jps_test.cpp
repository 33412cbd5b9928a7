#include "hvg/search/jps.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/path_validator.h"
#include "hvg/search/astar.h"
#include "hvg/util/error.h"
#include "support/test_support.h"

namespace hvg {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// Every step is one allowed move, turns at pinches keep the wedge, validatePath passes and the
// reported length is the path's.
::testing::AssertionResult isLatticePath(const Grid& g, const SearchResult& r, const Vertex& s,
                                         const Vertex& t) {
  if (!r.found || r.path.empty()) return ::testing::AssertionFailure() << "no path";
  if (r.path.front() != s || r.path.back() != t)
    return ::testing::AssertionFailure() << "wrong ends";
  int previous = -1;
  for (size_t i = 1; i < r.path.size(); ++i) {
    const int dx = r.path[i].x - r.path[i - 1].x;
    const int dy = r.path[i].y - r.path[i - 1].y;
    int dir = -1;
    for (int d = 0; d < 8; ++d)
      if (kDirX[d] == dx && kDirY[d] == dy) dir = d;
    if (dir < 0) return ::testing::AssertionFailure() << "step " << i << " is no single move";
    if (!canMove(g, r.path[i - 1], dir))
      return ::testing::AssertionFailure() << "step " << i << " is not allowed";
    if (previous >= 0 && !canTurn(g, r.path[i - 1], previous, dir))
      return ::testing::AssertionFailure() << "turn " << i << " crosses a pinch";
    previous = dir;
  }
  const PathCheck check = validatePath(g, r.path);
  if (!check.valid()) return ::testing::AssertionFailure() << check.message;
  if (std::abs(r.length - pathLength(r.path)) > 1e-9)
    return ::testing::AssertionFailure() << "length " << r.length << " vs " << pathLength(r.path);
  return ::testing::AssertionSuccess();
}

// JPS and A* agree on every pair of vertices of g (both found or both not, same length).
int compareAllPairs(const Grid& g, const std::string& label) {
  AStar astar(g);
  JumpPointSearch jps(g);
  int compared = 0;
  for (int sy = 0; sy <= g.height(); ++sy)
    for (int sx = 0; sx <= g.width(); ++sx) {
      if (g.vertexMask(sx, sy) == 15) continue;
      for (int ty = 0; ty <= g.height(); ++ty)
        for (int tx = 0; tx <= g.width(); ++tx) {
          if (g.vertexMask(tx, ty) == 15) continue;
          const Vertex s{sx, sy};
          const Vertex t{tx, ty};
          const SearchResult a = astar.search(s, t);
          const SearchResult j = jps.search(s, t);
          EXPECT_EQ(a.found, j.found)
              << label << " (" << sx << "," << sy << ")->(" << tx << "," << ty << ")\n"
              << g.toString();
          if (a.found && j.found) {
            EXPECT_NEAR(a.length, j.length, 1e-9)
                << label << " (" << sx << "," << sy << ")->(" << tx << "," << ty << ")\n"
                << g.toString();
            EXPECT_TRUE(isLatticePath(g, j, s, t)) << label;
          }
          if (::testing::Test::HasFailure()) return compared;
          ++compared;
        }
    }
  return compared;
}

TEST(Jps, OpenGrid) {
  const Grid g(12, 9);
  JumpPointSearch jps(g);
  EXPECT_STREQ(jps.name(), "jps");
  const SearchResult r = jps.search({1, 1}, {11, 4});
  EXPECT_TRUE(isLatticePath(g, r, {1, 1}, {11, 4}));
  EXPECT_NEAR(r.length, 7 + 3 * kSqrt2, 1e-12);
  EXPECT_LE(r.expanded, 3U);  // open space: the start and the goal are the only jump points
}

TEST(Jps, PinchRules) {
  const Grid g = gridFromRows({"....", ".@..", "..@.", "...."});
  ASSERT_TRUE(g.isPinch(2, 2));
  JumpPointSearch jps(g);
  AStar astar(g);
  const SearchResult around = jps.search({1, 3}, {3, 1});
  EXPECT_TRUE(isLatticePath(g, around, {1, 3}, {3, 1}));
  EXPECT_GT(around.length, 2 * kSqrt2 + 0.5);
  EXPECT_NEAR(around.length, astar.search({1, 3}, {3, 1}).length, 1e-9);
  // Start and goal at the pinch.
  EXPECT_TRUE(isLatticePath(g, jps.search({2, 2}, {3, 1}), {2, 2}, {3, 1}));
  EXPECT_TRUE(isLatticePath(g, jps.search({2, 2}, {1, 3}), {2, 2}, {1, 3}));
  EXPECT_TRUE(isLatticePath(g, jps.search({0, 4}, {2, 2}), {0, 4}, {2, 2}));
  // Free cells touching only at a pinch are not connected.
  const Grid split = gridFromRows({".@", "@."});
  JumpPointSearch jsplit(split);
  EXPECT_FALSE(jsplit.search({0, 0}, {2, 2}).found);
  EXPECT_TRUE(jsplit.search({0, 0}, {1, 1}).found);
  EXPECT_TRUE(jsplit.search({1, 1}, {2, 2}).found);
}

TEST(Jps, OneCellCorridors) {
  const Grid g = gridFromRows({"@@@@@.@", ".......", "@@@@@.@", "@@@@@.@"});
  JumpPointSearch jps(g);
  EXPECT_NEAR(jps.search({0, 1}, {7, 1}).length, 7.0, 1e-12);
  EXPECT_NEAR(jps.search({0, 2}, {7, 2}).length, 7.0, 1e-12);
  EXPECT_NEAR(jps.search({0, 1}, {7, 2}).length, 6 + kSqrt2, 1e-12);
  EXPECT_NEAR(jps.search({0, 1}, {6, 4}).length, 5 + 2 * kSqrt2, 1e-12);
  EXPECT_TRUE(isLatticePath(g, jps.search({0, 1}, {6, 4}), {0, 1}, {6, 4}));
  EXPECT_GT(compareAllPairs(g, "corridors"), 100);
}

TEST(Jps, StartGoalUnreachableAndErrors) {
  const Grid g = gridFromRows({"..@..", "..@..", "..@.."});
  JumpPointSearch jps(g);
  const SearchResult same = jps.search({1, 1}, {1, 1});
  EXPECT_TRUE(same.found);
  ASSERT_EQ(same.path.size(), 1U);
  EXPECT_EQ(same.length, 0.0);
  EXPECT_FALSE(jps.search({0, 0}, {5, 3}).found);
  EXPECT_TRUE(jps.search({0, 0}, {2, 3}).found);
  EXPECT_THROW(jps.search({6, 0}, {0, 0}), Error);
  EXPECT_THROW(jps.search({0, 0}, {0, -1}), Error);
  const Grid walled = gridFromRows({"...", ".@@", ".@@"});
  JumpPointSearch jw(walled);
  try {
    jw.search({0, 0}, {2, 2});
    FAIL() << "no error for a goal touching no free cell";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("goal (2, 2) touches no free cell"), std::string::npos);
  }
}

// Exhaustive: every vertex pair of small random maps at densities up to 60% (many pinches,
// corridors and dead ends), JPS against A*.
TEST(Jps, MatchesAStarOnAllPairsOfSmallRandomMaps) {
  int compared = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const double density = 0.05 + 0.05 * static_cast<double>(seed % 12);
    const int w = 5 + static_cast<int>(seed % 6);
    const int h = 4 + static_cast<int>((seed / 3) % 5);
    const Grid g = test::randomGrid(w, h, density, seed);
    compared += compareAllPairs(g, "seed " + std::to_string(seed));
    if (HasFailure()) return;
  }
  EXPECT_GT(compared, 50000);
}

// Larger random maps, random pairs.
TEST(Jps, MatchesAStarOnRandomMaps) {
  int compared = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const double density = 0.04 * static_cast<double>(seed);
    const Grid g = test::randomGrid(80, 60, density, seed);
    AStar astar(g);
    JumpPointSearch jps(g);
    std::mt19937_64 rng(seed);
    for (int q = 0; q < 150; ++q) {
      const Vertex s{static_cast<int>(rng() % 81), static_cast<int>(rng() % 61)};
      const Vertex t{static_cast<int>(rng() % 81), static_cast<int>(rng() % 61)};
      if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
      const SearchResult a = astar.search(s, t);
      const SearchResult j = jps.search(s, t);
      ASSERT_EQ(a.found, j.found) << "seed " << seed;
      if (!a.found) continue;
      ASSERT_NEAR(a.length, j.length, 1e-9)
          << "seed " << seed << " (" << s.x << "," << s.y << ")->(" << t.x << "," << t.y << ")";
      ASSERT_TRUE(isLatticePath(g, j, s, t));
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

// Maps with long open runs and rectangular blocks (like the street maps), crossing 64-bit word
// boundaries of the bit rows.
TEST(Jps, MatchesAStarOnBlockMapsAcrossWordBoundaries) {
  int compared = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    const int w = 130 + static_cast<int>(seed);
    const int h = 70 + static_cast<int>(seed * 7);
    Grid g(w, h);
    for (int b = 0; b < 40; ++b) {
      const int x0 = static_cast<int>(rng() % w);
      const int y0 = static_cast<int>(rng() % h);
      const int bw = 1 + static_cast<int>(rng() % 20);
      const int bh = 1 + static_cast<int>(rng() % 12);
      for (int y = y0; y < std::min(h, y0 + bh); ++y)
        for (int x = x0; x < std::min(w, x0 + bw); ++x) g.setBlocked(x, y, true);
    }
    AStar astar(g);
    JumpPointSearch jps(g);
    for (int q = 0; q < 150; ++q) {
      const Vertex s{static_cast<int>(rng() % (w + 1)), static_cast<int>(rng() % (h + 1))};
      const Vertex t{static_cast<int>(rng() % (w + 1)), static_cast<int>(rng() % (h + 1))};
      if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
      const SearchResult a = astar.search(s, t);
      const SearchResult j = jps.search(s, t);
      ASSERT_EQ(a.found, j.found) << "seed " << seed;
      if (!a.found) continue;
      ASSERT_NEAR(a.length, j.length, 1e-9) << "seed " << seed;
      ASSERT_TRUE(isLatticePath(g, j, s, t));
      EXPECT_LE(j.expanded, a.expanded);
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(Jps, ReusedSearchIsDeterministic) {
  const Grid g = test::randomGrid(50, 50, 0.2, 11);
  JumpPointSearch reused(g);
  std::mt19937_64 rng(5);
  for (int q = 0; q < 40; ++q) {
    const Vertex s{static_cast<int>(rng() % 51), static_cast<int>(rng() % 51)};
    const Vertex t{static_cast<int>(rng() % 51), static_cast<int>(rng() % 51)};
    if (g.vertexMask(s.x, s.y) == 15 || g.vertexMask(t.x, t.y) == 15) continue;
    JumpPointSearch fresh(g);
    const SearchResult a = reused.search(s, t);
    const SearchResult b = fresh.search(s, t);
    ASSERT_EQ(a.found, b.found);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.expanded, b.expanded);
  }
}

// The straight jump from v in d, walked move by move from the rules of docs/search.md: it stops
// where the next move is not allowed or where a forced neighbour appears (a side turns from
// blocked behind to free ahead); it hits a jump point iff it moved and stopped at a forced vertex
// that is no pinch.
bool rayHitsByWalking(const Grid& g, Vertex v, int d) {
  if (!canMove(g, v, d)) return false;
  const auto blockedAt = [&](const Vertex& u, int cellDir) {
    return g.blocked(u.x + (kDirX[cellDir] > 0 ? 0 : -1), u.y + (kDirY[cellDir] > 0 ? 0 : -1));
  };
  while (true) {
    v = {v.x + kDirX[d], v.y + kDirY[d]};
    // The diagonal cells behind-left, ahead-left, behind-right, ahead-right of the ray at v.
    const bool forced = (blockedAt(v, (d + 3) & 7) && !blockedAt(v, (d + 1) & 7)) ||
                        (blockedAt(v, (d + 5) & 7) && !blockedAt(v, (d + 7) & 7));
    if (forced) return !g.isPinch(v.x, v.y);
    if (!canMove(g, v, d)) return false;
  }
}

void expectRaysAsWalked(const Grid& g, const std::string& when) {
  search_detail::JumpRays rays;
  rays.build(g);
  for (int y = 0; y <= g.height(); ++y)
    for (int x = 0; x <= g.width(); ++x)
      for (int d = 0; d < 8; d += 2)
        ASSERT_EQ(rays.hits(d, x, y), rayHitsByWalking(g, {x, y}, d))
            << when << ": vertex " << x << "," << y << " direction " << d;
}

// JPS's ray table against the walk, on maps whose lines cross 64-bit words, before and after
// edits (the table is per grid revision: JPS rebuilds it with its lattice tables).
TEST(JumpRays, EveryBitIsTheWalkedRay) {
  for (uint64_t seed = 0; seed < 12; ++seed) {
    Grid g = test::randomGrid(60 + 13 * static_cast<int>(seed), 140 - 9 * static_cast<int>(seed),
                              0.05 + 0.05 * static_cast<double>(seed), seed);
    expectRaysAsWalked(g, "seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    for (int e = 0; e < 30; ++e)
      g.setBlocked(static_cast<int>(rng() % static_cast<uint64_t>(g.width())),
                   static_cast<int>(rng() % static_cast<uint64_t>(g.height())), rng() % 2 == 0);
    expectRaysAsWalked(g, "seed " + std::to_string(seed) + " edited");
  }
}

// A search object whose grid is edited between queries answers from the edited map: each
// query equals a fresh search's, and the table is rebuilt (tableMicros) only after an edit.
TEST(Jps, EditsBetweenQueriesAreSeen) {
  Grid g = test::randomGrid(150, 90, 0.2, 21);
  JumpPointSearch reused(g);
  std::mt19937_64 rng(8);
  int rebuilt = 0;
  for (int q = 0; q < 300; ++q) {
    if (q % 3 == 0) {
      const int x0 = static_cast<int>(rng() % 130);
      const int y0 = static_cast<int>(rng() % 80);
      g.setBlockedRect(x0, y0, x0 + static_cast<int>(rng() % 20), y0 + static_cast<int>(rng() % 10),
                       rng() % 2 == 0);
    }
    const Vertex s = test::randomVertexTouchingFree(g, rng);
    const Vertex t = test::randomVertexTouchingFree(g, rng);
    const uint64_t before = g.revision();
    const SearchResult a = reused.search(s, t);
    const SearchResult b = JumpPointSearch(g).search(s, t);
    ASSERT_EQ(a.found, b.found) << "query " << q;
    EXPECT_EQ(a.path, b.path) << "query " << q;
    EXPECT_EQ(a.expanded, b.expanded) << "query " << q;
    if (s != t) rebuilt += a.tableMicros > 0.0;
    ASSERT_EQ(g.revision(), before);
  }
  EXPECT_GT(rebuilt, 0);
  EXPECT_LE(rebuilt, 101);
}

}  // namespace
}  // namespace hvg
