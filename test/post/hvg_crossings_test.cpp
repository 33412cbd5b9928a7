// Where a path meets the lattice lines (src/engine/hvg_path.cpp): the repeats dropped by the
// bitmap and by the hash set (boxes too large for the bitmap) give the same crossings, bit for
// bit, as an exact reference computed by division; and the engine's 10^9 limit is checked before
// the validation walks the path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../../src/engine/hvg_internal.h"
#include "hvg/engine/hvg.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

using Key = std::pair<int64_t, int64_t>;  // (line, pos2)

int64_t floorDiv(int64_t num, int64_t den, int64_t* rem) {
  int64_t q = num / den;
  int64_t r = num % den;
  if (r < 0) {
    --q;
    r += den;
  }
  *rem = r;
  return q;
}

// The crossings of a lattice path with the lines of one family, by division per line.
std::set<Key> referenceCrossings(const LatticePath& path, bool horizontal) {
  std::set<Key> out;
  auto u = [&](const Vertex& p) -> int64_t { return horizontal ? p.x : p.y; };
  auto v = [&](const Vertex& p) -> int64_t { return horizontal ? p.y : p.x; };
  for (size_t i = 0; i < path.size(); ++i) {
    out.insert({v(path[i]), 2 * u(path[i])});
    if (i + 1 == path.size()) break;
    Vertex a = path[i];
    Vertex b = path[i + 1];
    if (v(a) == v(b)) {
      for (int64_t x = std::min(u(a), u(b)) + 1; x < std::max(u(a), u(b)); ++x)
        out.insert({v(a), 2 * x});
      continue;
    }
    if (v(b) < v(a)) std::swap(a, b);
    for (int64_t k = v(a) + 1; k < v(b); ++k) {
      int64_t r = 0;
      const int64_t q = floorDiv((k - v(a)) * (u(b) - u(a)), v(b) - v(a), &r);
      out.insert({k, 2 * (u(a) + q) + (r == 0 ? 0 : 1)});
    }
  }
  return out;
}

std::set<Key> keysOf(const std::vector<detail::LineCrossing>& crossings) {
  std::set<Key> out;
  for (const detail::LineCrossing& c : crossings) out.insert({c.line, c.pos2});
  EXPECT_EQ(out.size(), crossings.size()) << "repeated crossings";
  EXPECT_TRUE(std::is_sorted(crossings.begin(), crossings.end())) << "not in (line, pos2) order";
  return out;
}

uint64_t bitsOf(double x) {
  uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

void expectSameCrossings(const std::vector<detail::LineCrossing>& a,
                         const std::vector<detail::LineCrossing>& b, int trial) {
  ASSERT_EQ(a.size(), b.size()) << "trial " << trial;
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].line, b[k].line) << "trial " << trial << " crossing " << k;
    ASSERT_EQ(a[k].pos2, b[k].pos2) << "trial " << trial << " crossing " << k;
    // The same point, bit for bit: the first generated crossing of each position is kept.
    ASSERT_EQ(bitsOf(a[k].at.x), bitsOf(b[k].at.x)) << "trial " << trial << " crossing " << k;
    ASSERT_EQ(bitsOf(a[k].at.y), bitsOf(b[k].at.y)) << "trial " << trial << " crossing " << k;
  }
}

// The crossings found with the bitmap, checked against those found with the hash set.
detail::PathCrossings crossingsBothWays(const Path& path, int trial) {
  detail::PathCrossings bitmap = detail::pathCrossings(path);
  const detail::PathCrossings hashed = detail::pathCrossings(path, 0);
  expectSameCrossings(bitmap.horizontal, hashed.horizontal, trial);
  expectSameCrossings(bitmap.vertical, hashed.vertical, trial);
  EXPECT_EQ(bitmap.latticePoints, hashed.latticePoints) << "trial " << trial;
  return bitmap;
}

TEST(HvgCrossings, LatticePathsMatchTheDivisionReferenceWithBitmapAndHash) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 300);
    const int h = 1 + static_cast<int>(rng() % 300);
    LatticePath path;
    for (int i = 0; i < 30; ++i) {
      path.push_back(
          {static_cast<int32_t>(rng() % (w + 1)), static_cast<int32_t>(rng() % (h + 1))});
      if (i % 5 == 2) path.push_back(path[path.size() - 2]);  // back again: repeats
      if (i % 9 == 4) path.push_back({path.back().x, static_cast<int32_t>(rng() % (h + 1))});
    }
    const detail::PathCrossings pc = crossingsBothWays(toPath(path), trial);
    EXPECT_EQ(keysOf(pc.horizontal), referenceCrossings(path, true)) << "trial " << trial;
    EXPECT_EQ(keysOf(pc.vertical), referenceCrossings(path, false)) << "trial " << trial;
  }
}

TEST(HvgCrossings, PolylinesGiveTheSameCrossingsWithBitmapAndHash) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 100);
    const int h = 1 + static_cast<int>(rng() % 100);
    Path path;
    for (int i = 0; i < 30; ++i) {
      const bool lattice = rng() % 3 == 0;
      const double x =
          lattice ? static_cast<double>(rng() % (w + 1))
                  : static_cast<double>(rng() % (64UL * static_cast<unsigned long>(w))) / 64.0;
      const double y =
          lattice ? static_cast<double>(rng() % (h + 1))
                  : static_cast<double>(rng() % (64UL * static_cast<unsigned long>(h))) / 64.0;
      path.push_back({x, y});
      if (i % 4 == 1) path.push_back(path[path.size() - 2]);
    }
    const detail::PathCrossings pc = crossingsBothWays(path, trial);
    keysOf(pc.horizontal);  // sorted, no repeats
    keysOf(pc.vertical);
  }
}

// Over the limit and invalid from its first segment (through a blocked cell): the limit is
// what the engine reports, found in O(points) before validation would walk 600,001 segments.
TEST(HvgCrossings, TheLimitIsCheckedBeforeTheValidation) {
  Grid g(2000, 2000);
  g.setBlocked(0, 0, true);
  Path zig;
  for (int i = 0; i <= 600001; ++i)  // ends at (2000, 2000)
    zig.push_back(i % 2 == 0 ? Point{0.0, 0.0} : Point{2000.0, 2000.0});
  HvgOptions o;
  o.threads = 1;
  ASSERT_TRUE(o.validateInput);
  try {
    HvgEngine(o).run(g, zig);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("meets the lattice lines about 2401804004 times"), std::string::npos) << m;
    EXPECT_NE(m.find("engine's limit"), std::string::npos) << m;
  }
  // Within the limit, the same invalid path is refused by the validation.
  zig.resize(3);
  EXPECT_THROW(
      {
        try {
          HvgEngine(o).run(g, zig);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("not a valid path"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace hvg
