// Each search's grid limit (docs/limits.md): A*, weighted A* and JPS take at most 2^29 lattice
// vertices, Theta*, Lazy Theta* and ANYA at most 2^31; a larger grid is refused when the search
// is made, with an hvg::Error naming the search and its limit, and a grid within the limit is
// taken without building anything of its size (the tables are built at the first query).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "hvg/search/planners.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

int limitOf(const std::string& name) {
  return name == "astar" || name == "wastar" || name == "jps" ? 29 : 31;
}

std::string refusal(const std::string& name, const Grid& grid) {
  try {
    makeSearch(name, grid);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string expectedRefusal(const std::string& name, int w, int h) {
  const int log2 = limitOf(name);
  const uint64_t vertices = static_cast<uint64_t>(w + 1) * static_cast<uint64_t>(h + 1);
  return name + ": the " + std::to_string(w) + " x " + std::to_string(h) + " grid has " +
         std::to_string(vertices) + " lattice vertices, more than the 2^" + std::to_string(log2) +
         " (" + std::to_string(uint64_t{1} << log2) + ") this search supports";
}

// (W + 1)(H + 1) = 2^29 exactly, then 32768^2 (about 2^30): the octile searches take the first
// and refuse the second, the any-angle searches take both.
TEST(SearchLimits, OctileSearchesStopAt2To29Vertices) {
  {
    const Grid atLimit(32767, 16383);
    for (const std::string& name : searchNames()) EXPECT_EQ(refusal(name, atLimit), "") << name;
  }
  const Grid square(32768, 32768);
  for (const std::string& name : searchNames()) {
    SCOPED_TRACE(name);
    if (limitOf(name) == 29)
      EXPECT_EQ(refusal(name, square), expectedRefusal(name, 32768, 32768));
    else
      EXPECT_EQ(refusal(name, square), "");
  }
}

// (W + 1)(H + 1) = 2^31 exactly is taken by the any-angle searches; the largest grid there is
// (2^31 cells) has more vertices and is refused by every search.
TEST(SearchLimits, AnyAngleSearchesStopAt2To31Vertices) {
  {
    const Grid atLimit(65535, 32767);
    for (const std::string& name : searchNames()) {
      SCOPED_TRACE(name);
      if (limitOf(name) == 31)
        EXPECT_EQ(refusal(name, atLimit), "");
      else
        EXPECT_EQ(refusal(name, atLimit), expectedRefusal(name, 65535, 32767));
    }
  }
  const Grid largest(65536, 32768);
  for (const std::string& name : searchNames())
    EXPECT_EQ(refusal(name, largest), expectedRefusal(name, 65536, 32768)) << name;
}

}  // namespace
}  // namespace hvg
