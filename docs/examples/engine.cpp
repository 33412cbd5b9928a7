// JPS + HVG with the engine alone (hvg::hvg): read a map, search, tauten, check.
#include <iostream>

#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"

int main(int argc, char** argv) try {
  const char* file = argc > 1 ? argv[1] : "data/Berlin_0_256.map";
  hvg::Grid grid = hvg::readMovingAiMap(file);
  auto search = hvg::makeSearch("jps", grid);  // astar, wastar, jps, theta, lazytheta, anya
  hvg::SearchResult grid_path = search->search({41, 156}, {252, 233});
  if (!grid_path.found) return 1;
  hvg::HvgEngine engine;  // owns its thread pool: reuse it for many paths
  hvg::HvgResult r = engine.run(grid, grid_path.path);  // r.path, r.length, r.stats
  const bool valid = hvg::validatePath(grid, r.path).valid();
  std::cout << "JPS " << grid_path.length << " -> HVG " << r.length << ", " << r.path.size()
            << " points, " << (valid ? "valid" : "INVALID") << "\n";
  return valid && r.length <= r.inputLength ? 0 : 1;
} catch (const hvg::Error& e) {  // a missing or malformed map: file:line: what was expected
  std::cerr << e.what() << "\n";
  return 1;
}
