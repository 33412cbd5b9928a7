// Every benchmark map and scenario in the shared folder loads and agrees with MANIFEST.tsv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/io/image.h"
#include "hvg/io/movingai.h"
#include "support/test_support.h"

namespace hvg {
namespace {

namespace fs = std::filesystem;

struct ManifestRow {
  int width = 0;
  int height = 0;
  double freePct = 0.0;
  long long scenEntries = -1;  // -1: not listed
};

std::map<std::string, ManifestRow> readManifest(const std::string& file) {
  std::map<std::string, ManifestRow> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // column names
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() < 5) continue;
    ManifestRow r;
    r.width = std::stoi(f[2]);
    r.height = std::stoi(f[3]);
    r.freePct = std::stod(f[4]);
    if (f.size() > 6 && !f[6].empty()) r.scenEntries = std::stoll(f[6]);
    rows[f[0]] = r;
  }
  return rows;
}

TEST(SharedMaps, EveryMapAndScenarioLoadsAndMatchesTheManifest) {
  if (!test::haveSharedMaps()) GTEST_SKIP() << "no shared maps at " << test::sharedMapsDir();
  const fs::path root = test::sharedMapsDir();
  const std::string manifestFile = (root / "MANIFEST.tsv").string();
  ASSERT_TRUE(fs::exists(manifestFile)) << manifestFile;
  const auto manifest = readManifest(manifestFile);
  ASSERT_FALSE(manifest.empty());

  std::vector<fs::path> maps;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".map") maps.push_back(e.path());
  std::sort(maps.begin(), maps.end());

  int mapCount = 0;
  int scenCount = 0;
  long long queries = 0;
  for (const fs::path& p : maps) {
    SCOPED_TRACE(p.string());
    const Grid g = readMovingAiMap(p.string());
    ++mapCount;
    // readMap dispatches .map files to the same reader.
    EXPECT_EQ(readMap(p.string()).freeCount(), g.freeCount());
    const std::string rel = fs::relative(p, root).generic_string();
    const auto it = manifest.find(rel);
    ASSERT_NE(it, manifest.end()) << rel << " is not in MANIFEST.tsv";
    EXPECT_EQ(g.width(), it->second.width);
    EXPECT_EQ(g.height(), it->second.height);
    const double freePct =
        100.0 * static_cast<double>(g.freeCount()) / (static_cast<double>(g.width()) * g.height());
    EXPECT_NEAR(freePct, it->second.freePct, 0.05 + 1e-9) << rel;

    for (const char* suffix : {".scen", ".scen.movingai-current"}) {
      const std::string scen = p.string() + suffix;
      if (!fs::exists(scen)) {
        EXPECT_STRNE(suffix, ".scen") << "every map has its .map.scen";
        continue;
      }
      const auto qs = readScenario(scen);
      checkScenario(qs, g, scen);
      EXPECT_FALSE(qs.empty()) << scen;
      for (const ScenarioQuery& q : qs)  // the map column names this map (maybe with a path)
        EXPECT_NE(q.map.find(p.filename().string()), std::string::npos)
            << scen << ":" << q.line << " names map " << q.map;
      if (std::string(suffix) == ".scen" && it->second.scenEntries >= 0) {
        EXPECT_EQ(static_cast<long long>(qs.size()), it->second.scenEntries) << scen;
      }
      ++scenCount;
      queries += static_cast<long long>(qs.size());
    }
  }
  EXPECT_EQ(mapCount, static_cast<int>(manifest.size()));
  std::printf("[ info ] %d maps, %d scenario files, %lld queries\n", mapCount, scenCount, queries);
}

}  // namespace
}  // namespace hvg
