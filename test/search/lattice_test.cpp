// The parts every search shares: the lattice tables, the integer line of sight, the open list
// order, the stamped node memory, and the grid's word view the scanners read.
#include "hvg/search/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/search/lattice_search.h"
#include "hvg/search/node_memory.h"
#include "hvg/search/open_list.h"
#include "support/test_support.h"

namespace hvg {
namespace {

using search_detail::LatticeTables;

TEST(LatticeTables, MasksMovesAndNodeNumbers) {
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Grid g = test::randomGrid(70 + static_cast<int>(seed), 9 + static_cast<int>(seed % 5),
                                    0.1 + 0.04 * static_cast<double>(seed), seed);
    const LatticeTables t(g);
    std::set<uint32_t> nodes;
    uint32_t previousPinchNode = 0;
    for (int y = 0; y <= g.height(); ++y)
      for (int x = 0; x <= g.width(); ++x) {
        const uint32_t v = t.index(x, y);
        ASSERT_EQ(t.mask[v], g.vertexMask(x, y));
        for (int d = 0; d < 8; ++d)
          ASSERT_EQ(((t.moves(v) >> d) & 1U) != 0, canMove(g, {x, y}, d)) << x << "," << y;
        ASSERT_EQ(t.node(v, 0), v);
        ASSERT_EQ(t.vertexOf(v), v);
        ASSERT_TRUE(nodes.insert(v).second);
        if (g.isPinch(x, y)) {
          const uint32_t n = t.node(v, 1);
          ASSERT_GE(n, t.vertexCount());
          ASSERT_LT(n, t.nodeCount());
          ASSERT_GT(n, previousPinchNode);  // numbered in vertex order (ties break by node)
          previousPinchNode = n;
          ASSERT_EQ(t.vertexOf(n), v);
          ASSERT_EQ(t.wedgeOf(n), 1);
          ASSERT_TRUE(nodes.insert(n).second);
        }
      }
    EXPECT_EQ(nodes.size(), t.nodeCount());
  }
}

TEST(LatticeTables, RefreshNoticesEdits) {
  Grid g = test::randomGrid(40, 30, 0.3, 7);
  LatticeTables t(g);
  EXPECT_FALSE(t.refresh(g));
  g.setBlockedRect(3, 4, 20, 6, true);
  EXPECT_TRUE(t.refresh(g));
  EXPECT_FALSE(t.refresh(g));
  const LatticeTables fresh(g);
  EXPECT_EQ(t.mask, fresh.mask);
  EXPECT_EQ(t.nodeCount(), fresh.nodeCount());
  for (uint32_t n = 0; n < t.nodeCount(); ++n) ASSERT_EQ(t.vertexOf(n), fresh.vertexOf(n));
}

// Tables made empty are stale until the first refresh, which builds them as the grid is.
TEST(LatticeTables, EmptyTablesAreBuiltByTheFirstRefresh) {
  const Grid g = test::randomGrid(70, 9, 0.4, 2);
  LatticeTables t;
  EXPECT_TRUE(t.stale(g));
  EXPECT_TRUE(t.refresh(g));
  EXPECT_FALSE(t.stale(g));
  const LatticeTables built(g);
  EXPECT_EQ(t.mask, built.mask);
  EXPECT_EQ(t.nodeCount(), built.nodeCount());
}

// The integer walk agrees with the exact segment check on every pair of vertices of small maps
// and on random pairs of wider maps (runs across 64-bit words, long shallow and steep segments).
TEST(LatticeLineOfSight, AgreesWithCheckSegment) {
  size_t tested = 0;
  size_t visible = 0;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    const Grid g = test::randomGrid(6 + static_cast<int>(seed % 5), 5 + static_cast<int>(seed % 4),
                                    0.1 + 0.02 * static_cast<double>(seed), seed);
    for (int ay = 0; ay <= g.height(); ++ay)
      for (int ax = 0; ax <= g.width(); ++ax)
        for (int by = 0; by <= g.height(); ++by)
          for (int bx = 0; bx <= g.width(); ++bx) {
            const Vertex a{ax, ay}, b{bx, by};
            const bool expected = checkSegment(g, a, b).valid();
            ASSERT_EQ(search_detail::latticeLineOfSight(g, a, b), expected)
                << "(" << ax << "," << ay << ") -> (" << bx << "," << by << ")\n"
                << g.toString();
            ++tested;
            visible += expected;
          }
  }
  std::mt19937_64 rng(3);
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const Grid g = test::randomGrid(300, 140, 0.005 + 0.01 * static_cast<double>(seed), seed);
    for (int i = 0; i < 4000; ++i) {
      const Vertex a{static_cast<int>(rng() % 301), static_cast<int>(rng() % 141)};
      Vertex b{static_cast<int>(rng() % 301), static_cast<int>(rng() % 141)};
      if (i % 4 == 1) b.y = a.y;  // along a lattice line
      if (i % 4 == 2) b.x = a.x;
      if (i % 8 == 3) b = {a.x + 64 * static_cast<int>(rng() % 3) - 64, a.y + 1};  // runs of 64
      if (i % 8 == 7) b = {a.x - 1, a.y + 64 * static_cast<int>(rng() % 3) - 64};
      const bool expected = checkSegment(g, a, b).valid();
      ASSERT_EQ(search_detail::latticeLineOfSight(g, a, b), expected)
          << "(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ") seed " << seed;
      ++tested;
      visible += expected;
    }
  }
  // Both verdicts occur often, so the agreement is not a trivial one.
  EXPECT_GT(visible, tested / 10);
  EXPECT_LT(visible, tested - tested / 10);
}

TEST(OpenList, PopsInTheOneOrder) {
  search_detail::OpenList<search_detail::RealEntry> open;
  std::mt19937_64 rng(5);
  std::vector<search_detail::RealEntry> all;
  for (uint32_t i = 0; i < 3000; ++i) {
    const search_detail::RealEntry e{static_cast<double>(rng() % 20),
                                     static_cast<double>(rng() % 5), i};
    all.push_back(e);
    open.push(e);
  }
  for (size_t k = 1; k < all.size(); ++k) {
    const search_detail::RealEntry a = open.pop();
    const search_detail::RealEntry& b = open.pop();
    // smaller f, then larger g, then smaller node
    ASSERT_TRUE(a.f < b.f || (a.f == b.f && (a.g > b.g || (a.g == b.g && a.node < b.node))));
    open.push(b);
  }
}

// IndexedOpenList with pushes and updates (shorter and longer g) pops the node whose current
// entry is first in the one order, and the double-only BoundedOctileEntry orders exactly as the
// exact OctileEntry for counts below its limit.
TEST(IndexedOpenList, PopsTheCurrentEntriesInTheOneOrder) {
  struct Slot {
    uint32_t heap;
  };
  constexpr uint32_t kNodes = 400;
  std::vector<Slot> slotsB(kNodes), slotsE(kNodes);
  search_detail::IndexedOpenList<search_detail::BoundedOctileEntry> bounded;
  search_detail::IndexedOpenList<search_detail::OctileEntry> exact;
  std::vector<std::pair<int32_t, int32_t>> g(kNodes);
  std::vector<OctileLength> h(kNodes);
  std::vector<bool> open(kNodes, false);
  std::mt19937_64 rng(11);
  // Small counts (many exact ties) and counts near the limit with s close to d sqrt2, so that
  // different lengths are near-ties (differences down to about 1e-7).
  const int32_t half = search_detail::BoundedOctileEntry::kCountLimit / 2;
  auto pair = [&](bool large) -> std::pair<int32_t, int32_t> {
    if (!large) return {static_cast<int32_t>(rng() % 5), static_cast<int32_t>(rng() % 5)};
    const int32_t d = half / 2 + static_cast<int32_t>(rng() % 64);
    const int32_t s = static_cast<int32_t>(std::llround(d * search_detail::kSqrt2)) +
                      static_cast<int32_t>(rng() % 3) - 1;
    return rng() % 2 ? std::make_pair(s, d) : std::make_pair(half - s / 2, half / 2 - d / 2);
  };
  size_t pops = 0;
  for (int round = 0; round < 20000; ++round) {
    const uint32_t n = static_cast<uint32_t>(rng() % kNodes);
    if (rng() % 3 != 0) {
      const bool large = rng() % 2;
      const auto [gs, gd] = pair(large);
      if (!open[n]) {
        const auto hp = pair(large);
        h[n] = {hp.first, hp.second};
      }
      g[n] = {gs, gd};
      const auto eb = search_detail::BoundedOctileEntry::make(gs, gd, h[n], 1.0, n, n);
      const auto ee = search_detail::OctileEntry::make(gs, gd, h[n], 1.0, n, n);
      if (open[n]) {
        bounded.update(eb, slotsB);
        exact.update(ee, slotsE);
      } else {
        bounded.push(eb, slotsB);
        exact.push(ee, slotsE);
        open[n] = true;
      }
    } else if (!exact.empty()) {
      // The reference: the first open node in the exact order of its current key.
      uint32_t best = kNodes;
      for (uint32_t k = 0; k < kNodes; ++k) {
        if (!open[k]) continue;
        const auto ek = search_detail::OctileEntry::make(g[k].first, g[k].second, h[k], 1.0, k, k);
        if (best == kNodes || search_detail::OctileEntry::before(
                                  ek, search_detail::OctileEntry::make(
                                          g[best].first, g[best].second, h[best], 1.0, best, best)))
          best = k;
      }
      ASSERT_EQ(exact.pop(slotsE).node, best) << "round " << round;
      ASSERT_EQ(bounded.pop(slotsB).node, best) << "round " << round;
      open[best] = false;
      ++pops;
    }
  }
  EXPECT_GT(pops, 5000U);
}

// runOctileSearch reruns with exact entries when a count reaches the bounded entry's limit: with
// a limit of 8 moves, far queries overflow, and every answer is A*'s.
struct TinyLimitEntry : search_detail::BoundedOctileEntry {
  static constexpr int32_t kCountLimit = 8;
  static TinyLimitEntry make(int32_t gs, int32_t gd, const OctileLength& h, double w, uint32_t n,
                             uint32_t parent) {
    return {search_detail::BoundedOctileEntry::make(gs, gd, h, w, n, parent)};
  }
};

TEST(OctileSearch, RerunsExactlyWhenCountsReachTheLimit) {
  const Grid g = test::randomGrid(40, 30, 0.25, 3);
  search_detail::LatticeTables tables(g);
  search_detail::LatticeNodes nodes;
  nodes.resize(tables.nodeCount());
  search_detail::OctileOpenLists<TinyLimitEntry> tiny;
  search_detail::OctileOpenLists<> normal;
  search_detail::LatticeExpansion expansion(tables);
  std::mt19937_64 rng(4);
  int overflowed = 0;
  for (int q = 0; q < 200; ++q) {
    const Vertex a{static_cast<int>(rng() % 41), static_cast<int>(rng() % 31)};
    const Vertex b{static_cast<int>(rng() % 41), static_cast<int>(rng() % 31)};
    if (a == b || g.vertexMask(a.x, a.y) == 15 || g.vertexMask(b.x, b.y) == 15) continue;
    SearchResult probe;
    overflowed += search_detail::runLatticeSearch(expansion, tables, nodes, tiny.bounded, a, b, 1.0,
                                                  probe, {}) == search_detail::kCountsTooLarge;
    SearchResult r1, r2;
    const uint32_t n1 =
        search_detail::runOctileSearch(expansion, tables, nodes, tiny, a, b, r1, {});
    const uint32_t n2 =
        search_detail::runOctileSearch(expansion, tables, nodes, normal, a, b, r2, {});
    ASSERT_EQ(n1, n2);
    ASSERT_EQ(r1.expanded, r2.expanded);
    ASSERT_EQ(r1.generated, r2.generated);
    EXPECT_EQ(r1.length, r2.length);
  }
  EXPECT_GT(overflowed, 50);
}

TEST(StampedNodes, QueriesStartUnseen) {
  search_detail::StampedNodes<double> nodes;
  nodes.resize(10);
  nodes.nextQuery();
  EXPECT_FALSE(nodes.isSeen(3));
  nodes[3] = 2.5;
  nodes.setOpen(3, 7);
  EXPECT_TRUE(nodes.isOpen(3));
  EXPECT_FALSE(nodes.isClosed(3));
  EXPECT_EQ(nodes.tag(3), 7);
  nodes.setClosed(3);
  EXPECT_TRUE(nodes.isClosed(3));
  EXPECT_EQ(nodes.tag(3), 7);
  nodes.nextQuery();
  EXPECT_FALSE(nodes.isSeen(3));
  EXPECT_FALSE(nodes.isOpen(3));
  EXPECT_FALSE(nodes.isClosed(3));
}

// Grid's word view against cell-by-cell reads, inside, across words and outside the map.
TEST(GridWordView, MatchesCellReads) {
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const Grid g = test::randomGrid(130 + static_cast<int>(seed) * 7, 70, 0.3, seed);
    for (int y = -2; y <= g.height() + 1; ++y)
      for (int x = -70; x <= g.width() + 2; x += 3) {
        const uint64_t rw = g.rowWord(y, x);
        for (int k = 0; k < 64; ++k) ASSERT_EQ((rw >> k) & 1U, g.blocked(x + k, y) ? 1U : 0U);
      }
    for (int x = -2; x <= g.width() + 1; x += 5)
      for (int y = -70; y <= g.height() + 2; y += 3) {
        const uint64_t cw = g.columnWord(x, y);
        for (int k = 0; k < 64; ++k) ASSERT_EQ((cw >> k) & 1U, g.blocked(x, y + k) ? 1U : 0U);
      }
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 3000; ++i) {
      const int y = static_cast<int>(rng() % 72) - 1;
      const int x0 = static_cast<int>(rng() % (g.width() + 4)) - 2;
      const int x1 = x0 + static_cast<int>(rng() % 150) - 10;
      int last = x0 - 1, firstFree = x1 + 1;
      for (int x = x0; x <= x1; ++x) {
        if (g.blocked(x, y)) last = x;
        if (!g.blocked(x, y) && firstFree == x1 + 1) firstFree = x;
      }
      ASSERT_EQ(g.lastBlockedInRow(y, x0, x1), last);
      ASSERT_EQ(g.firstFreeInRow(y, x0, x1), firstFree);
      // The same on the transposed reading: column y of cells (y, x0 .. x1).
      int lastC = x0 - 1, firstFreeC = x1 + 1;
      for (int c = x0; c <= x1; ++c) {
        if (g.blocked(y, c)) lastC = c;
        if (!g.blocked(y, c) && firstFreeC == x1 + 1) firstFreeC = c;
      }
      ASSERT_EQ(g.lastBlockedInColumn(y, x0, x1), lastC);
      ASSERT_EQ(g.firstFreeInColumn(y, x0, x1), firstFreeC);
    }
  }
}

}  // namespace
}  // namespace hvg
