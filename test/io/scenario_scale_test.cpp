// A scenario of a million queries (docs/limits.md): parsed whole, line numbers right to the last,
// and checkScenario still points at the exact line of a bad query at the end.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "hvg/io/movingai.h"
#include "hvg/util/error.h"

namespace hvg {
namespace {

TEST(ScenarioScale, AMillionQueries) {
  constexpr int kQueries = 1000000;
  std::string text = "version 1\n";
  text.reserve(static_cast<size_t>(kQueries) * 40);
  for (int i = 0; i < kQueries; ++i)
    text += std::to_string(i / 1000) + "\tm.map\t64\t64\t" + std::to_string(i % 64) + "\t" +
            std::to_string((i / 64) % 64) + "\t63\t63\t1.5\n";
  std::istringstream in(text);
  const std::vector<ScenarioQuery> q = parseScenario(in, "million.scen");
  ASSERT_EQ(q.size(), static_cast<size_t>(kQueries));
  EXPECT_EQ(q.back().line, kQueries + 1);
  EXPECT_EQ(q.back().bucket, (kQueries - 1) / 1000);
  EXPECT_EQ(q.back().startX, (kQueries - 1) % 64);
  EXPECT_EQ(q.back().startY, ((kQueries - 1) / 64) % 64);
  EXPECT_EQ(q[123456].startX, 123456 % 64);

  Grid grid(64, 64);
  EXPECT_NO_THROW(checkScenario(q, grid, "million.scen"));
  grid.setBlocked(63, 63, true);  // every goal is now blocked: the first query is reported
  try {
    checkScenario(q, grid, "million.scen");
    FAIL() << "a blocked goal was accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace hvg
