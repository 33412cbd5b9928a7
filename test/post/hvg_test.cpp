#include "hvg/engine/hvg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../../src/engine/hvg_internal.h"
#include "hvg/domain/lattice_moves.h"
#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/path_validator.h"
#include "hvg/io/movingai.h"
#include "hvg/search/astar.h"
#include "hvg/util/error.h"
#include "hvg/util/thread_pool.h"
#include "support/test_support.h"

namespace hvg {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers: a naive scan, a small octile Dijkstra on the corner lattice, the brute-force optimum.

ScanStop naiveScan(const Grid& g, Vertex v, int dir, bool stopAtFrom) {
  const Vertex from = v;
  while (true) {
    if (g.isConvexCorner(v.x, v.y) && (stopAtFrom || v != from)) return {v, true};
    if (!canMove(g, v, dir)) return {v, false};
    v.x += kDirX[dir];
    v.y += kDirY[dir];
  }
}

// Octile-shortest lattice path with the pinch rule (states (vertex, wedge)); empty if none.
LatticePath latticeDijkstra(const Grid& g, Vertex s, Vertex t) {
  const int w = g.width() + 1;
  const int h = g.height() + 1;
  auto id = [&](Vertex v, int wedge) { return (static_cast<size_t>(v.y) * w + v.x) * 2 + wedge; };
  const size_t n = static_cast<size_t>(w) * h * 2;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<size_t> par(n, n);
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[id(s, 0)] = 0;
  open.push({0.0, id(s, 0)});
  const bool startFree = true;
  (void)startFree;
  size_t goal = n;
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d != dist[u]) continue;
    const size_t cell = u / 2;
    const Vertex v{static_cast<int32_t>(cell % w), static_cast<int32_t>(cell / w)};
    const int wedge = static_cast<int>(u % 2);
    if (v == t) {
      goal = u;
      break;
    }
    const uint8_t mask = g.vertexMask(v.x, v.y);
    const bool pinch = g.isPinch(v.x, v.y) && !(v == s);
    for (int dir = 0; dir < 8; ++dir) {
      if (!canMove(g, v, dir)) continue;
      if (pinch && pinchWedge(mask, kDirX[dir], kDirY[dir]) != wedge) continue;
      const Vertex nv{v.x + kDirX[dir], v.y + kDirY[dir]};
      int nw = 0;
      if (g.isPinch(nv.x, nv.y))
        nw = pinchWedge(g.vertexMask(nv.x, nv.y), -kDirX[dir], -kDirY[dir]);
      if (nw < 0) continue;
      const size_t k = id(nv, nw);
      const double nd = d + (isDiagonal(dir) ? std::sqrt(2.0) : 1.0);
      if (nd < dist[k]) {
        dist[k] = nd;
        par[k] = u;
        open.push({nd, k});
      }
    }
  }
  LatticePath path;
  if (goal == n) return path;
  for (size_t u = goal; u != n; u = par[u]) {
    const size_t cell = u / 2;
    path.push_back(Vertex{static_cast<int32_t>(cell % w), static_cast<int32_t>(cell / w)});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// The any-angle optimum: Dijkstra over the visibility graph of s, t and ALL convex corners.
double globalOptimum(const Grid& g, const Point& s, const Point& t, Path* best = nullptr) {
  std::vector<Point> pts{s, t};
  for (int y = 0; y <= g.height(); ++y)
    for (int x = 0; x <= g.width(); ++x)
      if (g.isConvexCorner(x, y)) pts.push_back(Point{double(x), double(y)});
  const size_t n = pts.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<size_t> par(n, n);
  std::vector<char> done(n, 0);
  dist[0] = 0;
  for (size_t it = 0; it < n; ++it) {
    size_t u = n;
    for (size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || dist[i] < dist[u])) u = i;
    if (u == n || !std::isfinite(dist[u])) break;
    done[u] = 1;
    if (u == 1) break;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double nd = dist[u] + distance(pts[u], pts[v]);
      if (nd < dist[v] && lineOfSight(g, pts[u], pts[v])) {
        dist[v] = nd;
        par[v] = u;
      }
    }
  }
  if (best && std::isfinite(dist[1])) {
    best->clear();
    for (size_t u = 1; u != n; u = par[u]) best->push_back(pts[u]);
    std::reverse(best->begin(), best->end());
  }
  return dist[1];
}

// Collinear points dropped: the same polyline given by its turning points only.
Path turningPoints(const Path& p) {
  Path out;
  for (const Point& q : p) {
    if (!out.empty() && out.back() == q) continue;
    while (out.size() >= 2) {
      const Point& a = out[out.size() - 2];
      const Point& b = out.back();
      const double cross = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
      const double dot = (b.x - a.x) * (q.x - b.x) + (b.y - a.y) * (q.y - b.y);
      if (cross == 0 && dot > 0)
        out.pop_back();
      else
        break;
    }
    out.push_back(q);
  }
  return out;
}

bool sameBits(const Point& a, const Point& b) {
  auto bits = [](double v) {
    uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  return bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y);
}

Vertex randomFreeVertex(const Grid& g, std::mt19937_64& rng) {
  while (true) {
    const Vertex v{static_cast<int32_t>(rng() % (g.width() + 1)),
                   static_cast<int32_t>(rng() % (g.height() + 1))};
    if (g.inFreeClosure(toPoint(v))) return v;
  }
}

Point randomFreePoint(const Grid& g, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(0.0, g.width());
  std::uniform_real_distribution<double> uy(0.0, g.height());
  while (true) {
    const Point p{ux(rng), uy(rng)};
    if (g.free(static_cast<int>(p.x), static_cast<int>(p.y))) return p;
  }
}

// Checks every guarantee that does not need the homotopic oracle.
void checkResult(const Grid& g, const Path& input, const HvgResult& r, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(r.path.empty());
  const PathCheck check = validatePath(g, r.path);
  EXPECT_TRUE(check.valid()) << check.message;
  EXPECT_FALSE(r.stats.outputRejected);
  EXPECT_TRUE(sameBits(r.path.front(), input.front()));
  EXPECT_TRUE(sameBits(r.path.back(), input.back()));
  EXPECT_LE(r.length, r.inputLength);
  EXPECT_DOUBLE_EQ(r.length, pathLength(r.path));
  EXPECT_DOUBLE_EQ(r.inputLength, pathLength(input));
  const double opt = globalOptimum(g, input.front(), input.back());
  EXPECT_GE(r.length, opt - 1e-9);
  EXPECT_LE(r.stats.edgesKept, r.stats.edgesTested);
  EXPECT_GE(r.stats.graphVertices, 2U);
}

// Points at random on a w x h map (lattice points, or hundredths), not checked for collisions;
// every `back`-th one followed by the point before it again (repeated crossings).
Path randomWalk(std::mt19937& rng, int w, int h, int points, bool lattice, int back) {
  Path path;
  for (int i = 0; i < points; ++i) {
    const double x = lattice ? static_cast<double>(rng() % (w + 1))
                             : static_cast<double>(rng() % (uint64_t{100} * w)) / 100.0;
    const double y = lattice ? static_cast<double>(rng() % (h + 1))
                             : static_cast<double>(rng() % (uint64_t{100} * h)) / 100.0;
    path.push_back({x, y});
    if (i % back == back / 2) path.push_back(path[path.size() - 2]);
  }
  return path;
}

HvgOptions opts(unsigned threads, size_t threshold = 1024) {
  HvgOptions o;
  o.threads = threads;
  o.parallelThreshold = threshold;
  return o;
}

// ---------------------------------------------------------------------------------------------
// Scans.

TEST(HvgScan, WordScanMatchesNaiveScanOnRandomGrids) {
  size_t checked = 0;
  for (int size : {1, 3, 62, 63, 64, 65, 127, 130}) {
    for (double density : {0.05, 0.3, 0.6}) {
      const Grid g = test::randomGrid(size, (size * 7) % 67 + 1, density, 1000 + size);
      for (int y = 0; y <= g.height(); ++y)
        for (int x = 0; x <= g.width(); ++x)
          for (int dir : {kE, kN, kW, kS})
            for (bool stopAtFrom : {true, false}) {
              const ScanStop a = scanLine(g, Vertex{x, y}, dir, stopAtFrom);
              const ScanStop b = naiveScan(g, Vertex{x, y}, dir, stopAtFrom);
              ASSERT_EQ(a.at, b.at) << size << " " << density << " (" << x << "," << y << ") "
                                    << dir << " " << stopAtFrom;
              ASSERT_EQ(a.corner, b.corner);
              ++checked;
            }
    }
  }
  EXPECT_GT(checked, 100000U);
}

// Scans read from the per-map tables (runScans with ScanTables) stop where scanLine stops alone:
// from every vertex of small random grids in the four directions, and for the scans of random
// paths (lattice walks with repeats, non-lattice polylines), on one thread and over a pool.
TEST(HvgScan, TableScansMatchSingleScans) {
  std::mt19937 rng(23);
  ThreadPool pool(3);
  size_t checked = 0;
  auto check = [&](const Grid& grid, const std::vector<detail::ScanOrigin>& origins,
                   const std::string& what) {
    const detail::ScanTables tables = detail::buildScanTables(grid);
    ASSERT_TRUE(tables.matches(grid));
    const std::vector<ScanStop> one = detail::runScans(grid, tables, origins, nullptr, SIZE_MAX);
    const std::vector<ScanStop> spread = detail::runScans(grid, tables, origins, &pool, 1);
    ASSERT_EQ(one.size(), origins.size());
    for (size_t t = 0; t < origins.size(); ++t) {
      const detail::ScanOrigin& o = origins[t];
      const ScanStop alone = scanLine(grid, o.from, o.dir, o.stopAtFrom);
      ASSERT_EQ(one[t].at, alone.at) << what << " scan " << t;
      ASSERT_EQ(one[t].corner, alone.corner) << what << " scan " << t;
      ASSERT_EQ(spread[t].at, alone.at) << what << " scan " << t;
      ASSERT_EQ(spread[t].corner, alone.corner) << what << " scan " << t;
      ++checked;
    }
  };
  for (int size : {1, 3, 63, 64, 65, 130}) {
    const Grid grid = test::randomGrid(size, (size * 5) % 71 + 1, 0.3, 40 + size);
    std::vector<detail::ScanOrigin> all;
    for (int y = 0; y <= grid.height(); ++y)
      for (int x = 0; x <= grid.width(); ++x)
        for (int dir : {kE, kN, kW, kS})
          for (bool stopAtFrom : {true, false}) {
            detail::ScanOrigin o;
            o.from = {x, y};
            o.dir = dir;
            o.stopAtFrom = stopAtFrom;
            o.horizontal = dir == kE || dir == kW;
            all.push_back(o);
          }
    check(grid, all, "grid " + std::to_string(size));
  }
  for (int trial = 0; trial < 80; ++trial) {
    const int w = 3 + static_cast<int>(rng() % 90);
    const int h = 3 + static_cast<int>(rng() % 90);
    const Grid grid = test::randomGrid(w, h, 0.05 * (trial % 9), 700 + trial);
    const Path path = randomWalk(rng, w, h, 30, trial % 3 != 0, 5);
    check(grid, detail::scanOrigins(detail::pathCrossings(path)), "trial " + std::to_string(trial));
  }
  EXPECT_GT(checked, 100000U);
}

// Two runs agree on everything but the times and the table flags.
void expectSameRun(const HvgResult& a, const HvgResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_TRUE(sameBits(a.path[i], b.path[i])) << i;
  EXPECT_EQ(a.stats.horizontalCorners, b.stats.horizontalCorners);
  EXPECT_EQ(a.stats.verticalCorners, b.stats.verticalCorners);
  EXPECT_EQ(a.stats.graphVertices, b.stats.graphVertices);
  EXPECT_EQ(a.stats.expanded, b.stats.expanded);
  EXPECT_EQ(a.stats.edgesTested, b.stats.edgesTested);
}

HvgOptions withoutTables(size_t threshold) {
  HvgOptions o = opts(1, threshold);
  o.scanTables = false;
  return o;
}

// The same queries, scanned with and without the per-map tables: the same runs. The tables are
// built once, by the query that makes the scans pay for them, and read by every later one.
TEST(HvgTables, ResultsDoNotDependOnTheTables) {
  HvgEngine plain(withoutTables(1));
  std::mt19937_64 rng(41);
  size_t fromTables = 0;
  for (int map = 0; map < 8; ++map) {
    const Grid g = test::randomGrid(60 + 9 * map, 50 + 7 * map, 0.05 + 0.04 * map, 1700 + map);
    HvgEngine cached(opts(1 + map % 3, 1));
    size_t builds = 0;
    for (int q = 0; q < 12; ++q) {
      const LatticePath lp = latticeDijkstra(g, randomFreeVertex(g, rng), randomFreeVertex(g, rng));
      if (lp.size() < 2) continue;
      const HvgResult r0 = plain.run(g, lp);
      EXPECT_FALSE(r0.stats.scansFromTables);
      EXPECT_EQ(r0.stats.tableMicros, 0.0);
      const HvgResult r = cached.run(g, lp);
      expectSameRun(r, r0, "map " + std::to_string(map) + " query " + std::to_string(q));
      builds += r.stats.tableMicros > 0.0 ? 1 : 0;
      fromTables += r.stats.scansFromTables ? 1 : 0;
      EXPECT_TRUE(r.stats.scansFromTables || r.stats.tableMicros == 0.0);
    }
    EXPECT_LE(builds, 1U) << "map " << map;
  }
  EXPECT_GT(fromTables, 60U);
}

// A grid edited between two runs (in place: the same Grid::id(), a new revision()), and another
// grid of the same size and revision: every run equals a fresh engine's, so no run reads the
// tables of another content.
TEST(HvgTables, EditsAndOtherGridsNeverReadStaleTables) {
  Grid g = test::randomGrid(90, 70, 0.15, 1801);
  const Grid other = test::randomGrid(90, 70, 0.3, 1802);
  HvgEngine cached(opts(2, 1));
  std::mt19937_64 rng(43);
  size_t fromTables = 0;
  for (int round = 0; round < 10; ++round) {
    for (const Grid* grid : std::vector<const Grid*>{&g, &g, &g, &other, &g}) {
      const LatticePath lp =
          latticeDijkstra(*grid, randomFreeVertex(*grid, rng), randomFreeVertex(*grid, rng));
      if (lp.size() < 2) continue;
      const HvgResult r = cached.run(*grid, lp);
      HvgEngine fresh(withoutTables(1));
      expectSameRun(r, fresh.run(*grid, lp), "round " + std::to_string(round));
      fromTables += r.stats.scansFromTables ? 1 : 0;
    }
    // A wall with a gap across the middle, moved every round, and a few cells flipped.
    const uint64_t revision = g.revision();
    const int x = 10 + 7 * round;
    g.setBlockedRect(x, 0, x + 1, g.height() - 1, true);
    g.setBlockedRect(x, 20 + 3 * round, x + 1, 24 + 3 * round, false);
    for (int k = 0; k < 20; ++k)
      g.setBlocked(static_cast<int>(rng() % 90), static_cast<int>(rng() % 70), rng() % 2 == 0);
    ASSERT_GT(g.revision(), revision);
  }
  EXPECT_GT(fromTables, 20U);
}

TEST(HvgScan, HandMade) {
  // y = 0 first. Cell (2,1) blocked: corners (2,1), (3,1), (2,2), (3,2).
  const Grid g = gridFromRows({".....", "..@..", "....."});
  EXPECT_EQ(scanLine(g, {0, 1}, kE).at, (Vertex{2, 1}));
  EXPECT_TRUE(scanLine(g, {0, 1}, kE).corner);
  EXPECT_EQ(scanLine(g, {2, 1}, kE).at, (Vertex{2, 1}));         // a corner at the origin counts
  EXPECT_EQ(scanLine(g, {2, 1}, kE, false).at, (Vertex{3, 1}));  // or is walked past
  EXPECT_TRUE(scanLine(g, {2, 1}, kE, false).corner);
  EXPECT_EQ(scanLine(g, {2, 0}, kN, false).at, (Vertex{2, 1}));
  EXPECT_EQ(scanLine(g, {0, 0}, kE).at, (Vertex{5, 0}));  // along the border to the end
  EXPECT_FALSE(scanLine(g, {0, 0}, kE).corner);
  EXPECT_EQ(scanLine(g, {2, 0}, kN).at, (Vertex{2, 1}));
  EXPECT_EQ(scanLine(g, {4, 3}, kS).at, (Vertex{4, 0}));
  EXPECT_THROW(scanLine(g, {6, 0}, kE), Error);
  EXPECT_THROW(scanLine(g, {0, 0}, kNE), Error);
}

// ---------------------------------------------------------------------------------------------
// Edge cases and errors.

TEST(Hvg, EmptySingleAndLoop) {
  const Grid g = gridFromRows({"...", "...", "..."});
  HvgEngine e(opts(2));
  EXPECT_TRUE(e.run(g, Path{}).path.empty());
  const HvgResult one = e.run(g, Path{{0.5, 1.25}});
  ASSERT_EQ(one.path.size(), 1U);
  EXPECT_TRUE(sameBits(one.path[0], Point{0.5, 1.25}));
  const HvgResult loop = e.run(g, Path{{1, 1}, {2, 2}, {1, 2}, {1, 1}});
  ASSERT_EQ(loop.path.size(), 1U);
  EXPECT_EQ(loop.path[0], (Point{1, 1}));
  EXPECT_EQ(loop.length, 0.0);
}

TEST(Hvg, InvalidInputThrowsNamingSegmentAndRule) {
  const Grid g = gridFromRows({"...", ".@.", "..."});
  HvgEngine e(opts(1));
  try {
    e.run(g, Path{{0, 0}, {0, 3}, {3, 0}});
    FAIL() << "no exception";
  } catch (const Error& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("segment 1"), std::string::npos) << m;
    EXPECT_NE(m.find("blocked cell"), std::string::npos) << m;
  }
  try {
    e.run(g, Path{{1.5, 1.5}, {0, 0}});
    FAIL() << "no exception";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("start"), std::string::npos) << err.what();
  }
  // Without validation the engine still refuses points off the map.
  HvgOptions o = opts(1);
  o.validateInput = false;
  HvgEngine lax(o);
  EXPECT_THROW(lax.run(g, Path{{0, 0}, {9, 9}}), Error);
  EXPECT_THROW(lax.run(g, Path{{0, 0}, {std::nan(""), 1}}), Error);
}

TEST(Hvg, StraightLineAndAroundABlock) {
  const Grid g = gridFromRows({"......", "......", "..@@..", "......", "......"});
  HvgEngine e(opts(1));
  // A detour above-left of the block: tautened around its corner (2, 3).
  const Path detour{{0, 0}, {0, 5}, {6, 5}};
  const HvgResult r = e.run(g, detour);
  checkResult(g, detour, r, "detour");
  EXPECT_NEAR(r.length, std::sqrt(13.0) + std::sqrt(20.0), 1e-12);
  ASSERT_EQ(r.path.size(), 3U);
  EXPECT_EQ(r.path[1], (Point{2, 3}));
  // Around the block from below-left to above-right: the graph bends at a block corner.
  const LatticePath lp = latticeDijkstra(g, {0, 2}, {6, 3});
  ASSERT_FALSE(lp.empty());
  const HvgResult r2 = e.run(g, lp);
  checkResult(g, toPath(lp), r2, "block");
  EXPECT_NEAR(r2.length, globalOptimum(g, {0, 2}, {6, 3}), 1e-9);
}

TEST(Hvg, TautInputWithRoundingIsNotAFallback) {
  // A diagonal run of k unit steps sums to k sqrt2 with other rounding than the one segment the
  // graph finds; the lengths are compared exactly, so the segment is returned, never the input.
  const Grid g = gridFromRows(std::vector<std::string>(64, std::string(64, '.')));
  HvgEngine e(opts(1));
  for (int k = 2; k <= 64; ++k) {
    Path run;
    for (int i = 0; i <= k; ++i) run.push_back({static_cast<double>(i), static_cast<double>(i)});
    const HvgResult r = e.run(g, run);
    EXPECT_FALSE(r.stats.returnedInput) << k;
    EXPECT_EQ(r.path, (Path{run.front(), run.back()})) << k;
  }
}

TEST(Hvg, PinchIsNeverSqueezedThrough) {
  // Cells (2,2) and (3,3) blocked: (3,3) is a pinch. A path around it must not cut through.
  const Grid g = gridFromRows({"......", "......", "..@...", "...@..", "......", "......"});
  ASSERT_TRUE(g.isPinch(3, 3));
  HvgEngine e(opts(1));
  const LatticePath lp = latticeDijkstra(g, {1, 5}, {5, 1});
  ASSERT_FALSE(lp.empty());
  const HvgResult r = e.run(g, lp);
  checkResult(g, toPath(lp), r, "around the pinch");
  // A path that bounces off the pinch vertex (corner of the path) stays valid.
  const Path touch{{1, 5}, {3, 3}, {1, 3}};
  ASSERT_TRUE(validatePath(g, touch).valid());
  const HvgResult r2 = e.run(g, touch);
  checkResult(g, touch, r2, "touches the pinch");
  EXPECT_NEAR(r2.length, 2.0, 1e-12);
}

TEST(Hvg, ScanFromACornerWalksPastIt) {
  // The path reaches (5, 8), a corner (blocked cell NE of it); the taut path bends at (5, 7),
  // directly below, which only a vertical scan from (5, 8) that walks past its origin finds.
  const Grid g = gridFromRows({"....@...@...", "..@........@", "..@@@..@.@@.", "@@.....@@@..",
                               ".@.@...@@.@.", "@@....@.@..@", ".....@@..@.@", "@@..........",
                               "..@..@@.....", ".@@@..@..@.@", "@@....@..@.@", ".@@...@..@.."});
  ASSERT_TRUE(g.isConvexCorner(5, 8));
  ASSERT_TRUE(g.isConvexCorner(5, 7));
  const LatticePath lp{{2, 5}, {3, 6}, {4, 7}, {5, 8}, {6, 8}, {7, 8}, {8, 8}};
  HvgEngine e(opts(1));
  const HvgResult r = e.run(g, lp);
  checkResult(g, toPath(lp), r, "corner origin");
  EXPECT_FALSE(r.stats.returnedInput);
  EXPECT_LE(r.length, std::sqrt(13.0) + std::sqrt(10.0) + 1e-9);
}

TEST(Hvg, NonLatticeEndsAreKeptBitwise) {
  const Grid g = gridFromRows({"......", "..@...", "..@...", "......"});
  HvgEngine e(opts(1));
  const Path p{{0.1, 0.3}, {0.1 + 0.2, 3.7}, {4.0 / 3.0, 3.9}, {5.0 - 1e-9, 3.1}, {4.5, 0.1 + 0.2}};
  ASSERT_TRUE(validatePath(g, p).valid());
  const HvgResult r = e.run(g, p);
  checkResult(g, p, r, "non-lattice");
  EXPECT_FALSE(r.stats.returnedInput);
}

TEST(Hvg, ReturnsTheInputWhenItIsAlreadyShortest) {
  const Grid g = gridFromRows({"....", "....", "...."});
  HvgEngine e(opts(1));
  const Path p{{0.5, 0.5}, {3.5, 2.5}};
  const HvgResult r = e.run(g, p);
  checkResult(g, p, r, "already straight");
  EXPECT_EQ(r.path.size(), 2U);
  EXPECT_NEAR(r.length, r.inputLength, 1e-12);
}

// A long zig-zag repeats its crossings thousands of times: they are dropped as generated, so the
// graph is that of the distinct crossings and the answer is the straight line.
TEST(Hvg, RepeatedCrossingsAreDroppedAsGenerated) {
  const Grid g(200, 200);
  Path zig;
  for (int i = 0; i <= 20000; ++i)
    zig.push_back(i % 2 == 0 ? Point{10.0, 10.0 + i % 7} : Point{190.0, 150.0 - i % 5});
  const HvgResult r = tautenPath(g, zig, opts(1));
  EXPECT_FALSE(r.stats.returnedInput);
  EXPECT_TRUE(validatePath(g, r.path).valid());
  EXPECT_NEAR(r.length, std::hypot(zig.back().x - zig.front().x, zig.back().y - zig.front().y),
              1e-9);
  // At most one crossing per (line, position) of the path's box, each family.
  EXPECT_LE(r.stats.scanOrigins, 2U * 201U * 401U);
}

// The crossings (bucketed by line) and the corner families (counting-sorted) against std::set on
// the same input: sorted by (line, position) and (y, x), no repeats, nothing lost. Random lattice
// walks with repeats and long straight moves, and non-lattice polylines.
TEST(HvgScan, CrossingsAndFamiliesAreSortedSetsOfTheirInputs) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 60);
    const int h = 20 + static_cast<int>(rng() % 60);
    const Grid grid = test::randomGrid(w, h, 0.15 + 0.05 * (trial % 5), 100 + trial);
    const Path path = randomWalk(rng, w, h, 40, trial % 3 != 0, 7);
    const detail::PathCrossings pc = detail::pathCrossings(path);
    for (const auto* family : {&pc.horizontal, &pc.vertical}) {
      std::set<std::pair<int32_t, int64_t>> want;
      for (const detail::LineCrossing& c : *family) want.insert({c.line, c.pos2});
      ASSERT_EQ(want.size(), family->size()) << "trial " << trial << ": repeated crossings";
      size_t k = 0;
      for (const auto& [line, pos2] : want) {
        ASSERT_EQ((*family)[k].line, line) << "trial " << trial << " crossing " << k;
        ASSERT_EQ((*family)[k].pos2, pos2) << "trial " << trial << " crossing " << k;
        ++k;
      }
    }
    const std::vector<detail::ScanOrigin> origins = detail::scanOrigins(pc);
    const std::vector<ScanStop> stops = detail::runScans(grid, origins, nullptr, SIZE_MAX);
    const std::vector<Vertex> corners = detail::pathCorners(grid, pc);
    const detail::CornerFamilies f = detail::cornerFamilies(grid, origins, stops, corners);
    std::set<Vertex> wantH, wantV;
    for (size_t t = 0; t < origins.size(); ++t)
      if (stops[t].corner) (origins[t].horizontal ? wantH : wantV).insert(stops[t].at);
    for (const Vertex& v : corners)
      if (grid.isConvexCorner(v.x, v.y)) {
        wantH.insert(v);
        wantV.insert(v);
      }
    EXPECT_EQ(std::vector<Vertex>(wantH.begin(), wantH.end()), f.horizontal) << "trial " << trial;
    EXPECT_EQ(std::vector<Vertex>(wantV.begin(), wantV.end()), f.vertical) << "trial " << trial;
  }
}

TEST(Hvg, RefusesPathsWithTooManyCrossings) {
  const Grid g(2000, 2000);
  Path zig;
  for (int i = 0; i <= 600001; ++i)  // ends at (2000, 2000)
    zig.push_back(i % 2 == 0 ? Point{0.0, 0.0} : Point{2000.0, 2000.0});
  HvgOptions o = opts(1);
  o.validateInput = false;  // the check below is about the engine's own limit
  try {
    tautenPath(g, zig, o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("engine's limit"), std::string::npos) << e.what();
  }
}

TEST(Hvg, RecordGraphIsConsistent) {
  const Grid g = test::randomGrid(30, 20, 0.25, 7);
  std::mt19937_64 rng(3);
  HvgOptions o = opts(2, 1);
  o.recordGraph = true;
  HvgEngine e(o);
  int runs = 0;
  for (int q = 0; q < 20; ++q) {
    const LatticePath lp = latticeDijkstra(g, randomFreeVertex(g, rng), randomFreeVertex(g, rng));
    if (lp.size() < 3) continue;
    const HvgResult r = e.run(g, lp);
    ++runs;
    ASSERT_GE(r.graph.vertices.size(), 2U);
    EXPECT_EQ(r.graph.vertices.size(), r.stats.graphVertices);
    EXPECT_EQ(r.graph.vertices[0], toPoint(lp.front()));
    EXPECT_EQ(r.graph.vertices[1], toPoint(lp.back()));
    EXPECT_EQ(r.graph.horizontal.size(), r.stats.horizontalCorners);
    EXPECT_EQ(r.graph.vertical.size(), r.stats.verticalCorners);
    EXPECT_FALSE(r.graph.scans.empty());
    for (const Vertex& v : r.graph.horizontal) EXPECT_TRUE(g.isConvexCorner(v.x, v.y));
    for (const auto& [a, b] : r.graph.scans) EXPECT_TRUE(a.x == b.x || a.y == b.y);
    for (const auto& [i, j] : r.graph.edges) {
      ASSERT_LT(i, j);
      ASSERT_LT(j, r.graph.vertices.size());
      EXPECT_TRUE(lineOfSight(g, r.graph.vertices[i], r.graph.vertices[j]));
    }
    if (r.stats.returnedInput) continue;
    // Every segment of the output is an edge of the recorded graph.
    for (size_t k = 1; k < r.path.size(); ++k) {
      auto at = [&](const Point& p) {
        return std::find(r.graph.vertices.begin(), r.graph.vertices.end(), p) -
               r.graph.vertices.begin();
      };
      size_t i = at(r.path[k - 1]);
      size_t j = at(r.path[k]);
      if (i > j) std::swap(i, j);
      EXPECT_NE(std::find(r.graph.edges.begin(), r.graph.edges.end(), std::make_pair(i, j)),
                r.graph.edges.end());
    }
  }
  EXPECT_GT(runs, 10);
}

// ---------------------------------------------------------------------------------------------
// Properties on random grids.

TEST(HvgProperty, LatticePathsTurningPointsAndThreads) {
  HvgEngine one(opts(1, 1));
  HvgEngine two(opts(2, 1));
  HvgEngine eight(opts(8, 1));
  std::mt19937_64 rng(42);
  size_t instances = 0;
  size_t improved = 0;
  for (int map = 0; map < 30; ++map) {
    const int w = 8 + static_cast<int>(rng() % 30);
    const int h = 8 + static_cast<int>(rng() % 30);
    const Grid g = test::randomGrid(w, h, 0.1 + 0.04 * (map % 8), 500 + map);
    for (int q = 0; q < 8; ++q) {
      const Vertex s = randomFreeVertex(g, rng);
      const Vertex t = randomFreeVertex(g, rng);
      // Via a random waypoint: varied homotopy classes, not only shortest ones.
      LatticePath lp = latticeDijkstra(g, s, randomFreeVertex(g, rng));
      const LatticePath second = lp.empty() ? LatticePath{} : latticeDijkstra(g, lp.back(), t);
      if (lp.empty() || second.empty()) continue;
      lp.insert(lp.end(), second.begin() + 1, second.end());
      const Path p = toPath(lp);
      if (!validatePath(g, p).valid()) continue;  // a bend at a pinch waypoint
      const HvgResult r1 = one.run(g, p);
      checkResult(g, p, r1, "lattice map " + std::to_string(map));
      const HvgResult r2 = two.run(g, p);
      const HvgResult r8 = eight.run(g, p);
      ASSERT_EQ(r1.path.size(), r2.path.size());
      ASSERT_EQ(r1.path.size(), r8.path.size());
      for (size_t i = 0; i < r1.path.size(); ++i) {
        EXPECT_TRUE(sameBits(r1.path[i], r2.path[i]));
        EXPECT_TRUE(sameBits(r1.path[i], r8.path[i]));
      }
      EXPECT_EQ(r1.stats.edgesTested, r8.stats.edgesTested);
      EXPECT_EQ(r1.stats.graphVertices, r8.stats.graphVertices);
      // The same polyline given by its turning points only: the same lattice points, the same
      // scans, the same graph and the same answer.
      const Path tp = turningPoints(p);
      const HvgResult rt = one.run(g, tp);
      checkResult(g, tp, rt, "turning points");
      EXPECT_EQ(rt.stats.graphVertices, r1.stats.graphVertices);
      EXPECT_NEAR(rt.length, r1.length, 1e-9);
      ++instances;
      if (r1.length < r1.inputLength - 1e-9) ++improved;
    }
  }
  EXPECT_GT(instances, 150U);
  EXPECT_GT(improved, instances / 2);
}

// The shadows and buckets only drop candidates that fail line of sight: with them (threshold 0)
// the search makes the same edges and returns the same path as without, for 1, 2 and 8 threads,
// with fewer line-of-sight tests.
TEST(HvgProperty, ShadowsChangeOnlyTheTests) {
  HvgOptions plainOptions = opts(1);
  plainOptions.shadowThreshold = std::numeric_limits<size_t>::max();
  HvgEngine plain(plainOptions);
  std::vector<std::unique_ptr<HvgEngine>> shadowed;
  for (unsigned threads : {1U, 2U, 8U}) {
    HvgOptions o = opts(threads, 1);
    o.shadowThreshold = 0;
    shadowed.push_back(std::make_unique<HvgEngine>(o));
  }
  std::mt19937_64 rng(77);
  size_t instances = 0;
  size_t plainTests = 0;
  size_t shadowTests = 0;
  size_t hidden = 0;
  for (int map = 0; map < 12; ++map) {
    const int w = 40 + static_cast<int>(rng() % 60);
    const int h = 40 + static_cast<int>(rng() % 60);
    const Grid g = test::randomGrid(w, h, 0.05 + 0.03 * (map % 12), 900 + map);
    for (int q = 0; q < 6; ++q) {
      LatticePath lp = latticeDijkstra(g, randomFreeVertex(g, rng), randomFreeVertex(g, rng));
      const LatticePath second =
          lp.empty() ? LatticePath{} : latticeDijkstra(g, lp.back(), randomFreeVertex(g, rng));
      if (lp.empty() || second.empty()) continue;
      lp.insert(lp.end(), second.begin() + 1, second.end());
      const Path p = toPath(lp);
      if (!validatePath(g, p).valid()) continue;
      const HvgResult r0 = plain.run(g, p);
      checkResult(g, p, r0, "map " + std::to_string(map));
      EXPECT_EQ(r0.stats.edgesShadowed, 0U);
      const HvgResult r1 = shadowed[0]->run(g, p);
      for (const auto& e : shadowed) {
        const HvgResult r = e->run(g, p);
        ASSERT_EQ(r.path.size(), r0.path.size());
        for (size_t i = 0; i < r.path.size(); ++i) EXPECT_TRUE(sameBits(r.path[i], r0.path[i]));
        EXPECT_EQ(r.stats.edgesKept, r0.stats.edgesKept);
        EXPECT_EQ(r.stats.expanded, r0.stats.expanded);
        // Both runs meet the same candidates; each is tested, hidden by a blocked box, or (here
        // only) in a shadow or a shadowed box.
        EXPECT_LE(r.stats.edgesTested + r.stats.edgesHidden,
                  r0.stats.edgesTested + r0.stats.edgesHidden);
        EXPECT_EQ(r.stats.edgesTested, r1.stats.edgesTested);
        EXPECT_EQ(r.stats.edgesShadowed, r1.stats.edgesShadowed);
      }
      plainTests += r0.stats.edgesTested;
      shadowTests += r1.stats.edgesTested;
      hidden += r1.stats.edgesShadowed;
      ++instances;
    }
  }
  EXPECT_GT(instances, 45U);
  EXPECT_GT(hidden, 0U);
  EXPECT_LT(shadowTests, plainTests);
}

// The shortest s-g path of the recorded graph (every edge of V_HVG that passes the tangent and
// pinch rules), by a Dijkstra with a state per free wedge of a pinch, as the engine's search.
double shortestInGraph(const Grid& g, const HvgGraph& graph) {
  const size_t n = graph.vertices.size();
  std::vector<std::vector<size_t>> adj(n);
  for (const auto& [i, j] : graph.edges) {
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  auto pinchMask = [&](size_t i) -> uint8_t {
    const Point& p = graph.vertices[i];
    if (i < 2 || !isLattice(p)) return 0;
    const Vertex v = toVertex(p);
    return g.isPinch(v.x, v.y) ? g.vertexMask(v.x, v.y) : 0;
  };
  std::vector<double> dist(2 * n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, size_t>;  // state 2 * vertex + wedge
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d != dist[s]) continue;
    const size_t u = s / 2;
    if (u == 1) return d;
    for (size_t v : adj[u]) {
      const double dx = graph.vertices[v].x - graph.vertices[u].x;
      const double dy = graph.vertices[v].y - graph.vertices[u].y;
      if (pinchMask(u) && pinchWedge(pinchMask(u), dx, dy) != static_cast<int>(s % 2)) continue;
      const int w = pinchMask(v) ? pinchWedge(pinchMask(v), -dx, -dy) : 0;
      if (w < 0) continue;
      const size_t t = 2 * v + static_cast<size_t>(w);
      const double nd = d + std::hypot(dx, dy);
      if (nd < dist[t]) {
        dist[t] = nd;
        open.push({nd, t});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// The search skips candidates (boxes too far for the bound, buckets that cannot improve, blocked
// boxes, shadows) without testing them: it must still find the shortest path of the whole graph
// it searches (docs/algorithm.md, "The graph phase"). Fails if a skipped candidate was needed.
TEST(HvgProperty, GraphSearchFindsTheShortestPathOfItsGraph) {
  std::vector<std::unique_ptr<HvgEngine>> engines;
  for (size_t shadows : {size_t{0}, std::numeric_limits<size_t>::max()}) {
    HvgOptions o = opts(1);
    o.recordGraph = true;
    o.shadowThreshold = shadows;
    engines.push_back(std::make_unique<HvgEngine>(o));
  }
  std::mt19937_64 rng(2027);
  size_t found = 0;
  for (int map = 0; map < 30; ++map) {
    const int w = 30 + static_cast<int>(rng() % 80);
    const int h = 30 + static_cast<int>(rng() % 80);
    const Grid g = test::randomGrid(w, h, 0.05 + 0.025 * (map % 12), 1300 + map);
    for (int q = 0; q < 5; ++q) {
      const LatticePath lp = latticeDijkstra(g, randomFreeVertex(g, rng), randomFreeVertex(g, rng));
      if (lp.size() < 3) continue;
      for (const auto& e : engines) {
        const HvgResult r = e->run(g, lp);
        const double best = shortestInGraph(g, r.graph);
        const std::string what = "map " + std::to_string(map) + " query " + std::to_string(q);
        if (std::isfinite(r.stats.graphLength)) {
          EXPECT_NEAR(r.stats.graphLength, best, 1e-9 * (best + 1.0)) << what;
          ++found;
        } else {
          EXPECT_GE(best, r.inputLength * (1.0 - 1e-12)) << what;  // nothing under the bound
        }
      }
    }
  }
  EXPECT_GT(found, 150U);
}

TEST(HvgProperty, TautInputsAreReproducedByTheGraph) {
  // The any-angle optimum is the shortest path of its own homotopy class: the graph built from
  // it (turning points only, lattice bends) must contain a path at least as short.
  HvgEngine e(opts(2, 1));
  std::mt19937_64 rng(9);
  size_t instances = 0;
  for (int map = 0; map < 25; ++map) {
    const Grid g = test::randomGrid(10 + map, 12 + map % 7, 0.15 + 0.02 * (map % 10), 900 + map);
    for (int q = 0; q < 6; ++q) {
      const Point s = toPoint(randomFreeVertex(g, rng));
      const Point t = q % 2 ? randomFreePoint(g, rng) : toPoint(randomFreeVertex(g, rng));
      Path best;
      if (!std::isfinite(globalOptimum(g, s, t, &best)) || best.size() < 2 || s == t) continue;
      ASSERT_TRUE(validatePath(g, best).valid());
      const HvgResult r = e.run(g, best);
      checkResult(g, best, r, "taut map " + std::to_string(map));
      EXPECT_LE(r.stats.graphLength, r.inputLength + 1e-9);
      ++instances;
    }
  }
  EXPECT_GT(instances, 100U);
}

TEST(HvgProperty, NonLatticePolylines) {
  // Random waypoints on free space joined by visible segments, like a sampling planner's path.
  HvgEngine one(opts(1, 1));
  HvgEngine two(opts(2, 1));
  std::mt19937_64 rng(77);
  size_t instances = 0;
  for (int map = 0; map < 20; ++map) {
    const Grid g = test::randomGrid(20, 16, 0.12 + 0.01 * map, 300 + map);
    for (int q = 0; q < 10; ++q) {
      Path p{randomFreePoint(g, rng)};
      for (int tries = 0; tries < 400 && p.size() < 8; ++tries) {
        const Point c = randomFreePoint(g, rng);
        if (lineOfSight(g, p.back(), c)) p.push_back(c);
      }
      if (p.size() < 3 || !validatePath(g, p).valid()) continue;
      const HvgResult r = one.run(g, p);
      checkResult(g, p, r, "polyline map " + std::to_string(map));
      const HvgResult r2 = two.run(g, p);
      ASSERT_EQ(r.path.size(), r2.path.size());
      for (size_t i = 0; i < r.path.size(); ++i) EXPECT_TRUE(sameBits(r.path[i], r2.path[i]));
      ++instances;
    }
  }
  EXPECT_GT(instances, 100U);
}

TEST(HvgProperty, SharedMapsAStarPaths) {
  // Long scenario queries on a few shared maps, through the project's A*: valid, never longer
  // than the input, never falling back, ends kept bitwise, identical for 1 and 2 threads.
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  HvgEngine one(opts(1));
  HvgEngine two(opts(2, 64));
  size_t runs = 0;
  for (const char* name :
       {"street/512/Berlin_0_512.map", "street/256/Boston_1_256.map", "random/random512-40-3.map",
        "room/32room_000.map", "maze/maze512-1-0.map", "bg512/AR0011SR.map"}) {
    const std::string file = test::sharedMapsDir() + "/" + name;
    const Grid g = readMovingAiMap(file);
    const std::vector<ScenarioQuery> qs = readScenario(file + ".scen");
    AStar astar(g);
    for (size_t k = 0; k < 4; ++k) {
      const ScenarioQuery& q = qs[qs.size() - 1 - 37 * k];
      const SearchResult sr = astar.search({q.startX, q.startY}, {q.goalX, q.goalY});
      if (!sr.found) continue;
      const Path p = toPath(sr.path);
      const HvgResult r = one.run(g, p);
      SCOPED_TRACE(std::string(name) + " line " + std::to_string(q.line));
      EXPECT_TRUE(validatePath(g, r.path).valid());
      EXPECT_LE(r.length, r.inputLength);
      EXPECT_FALSE(r.stats.returnedInput);
      EXPECT_TRUE(sameBits(r.path.front(), p.front()));
      EXPECT_TRUE(sameBits(r.path.back(), p.back()));
      const HvgResult r2 = two.run(g, p);
      ASSERT_EQ(r.path.size(), r2.path.size());
      for (size_t i = 0; i < r.path.size(); ++i) EXPECT_TRUE(sameBits(r.path[i], r2.path[i]));
      ++runs;
    }
  }
  EXPECT_GE(runs, 20U);
}

}  // namespace
}  // namespace hvg
