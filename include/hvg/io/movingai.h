// MovingAI benchmark files: grid maps (.map) and scenarios (.map.scen), both flavours.
// Errors throw hvg::ParseError naming the file, the line and what was expected.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"

namespace hvg {

/// Reads a MovingAI .map. Passable: '.', 'G', 'S'; blocked: '@', 'O', 'T', 'W'. Row 0 is y = 0.
Grid readMovingAiMap(const std::string& path);
/// The same from a stream; sourceName is used in error messages.
Grid parseMovingAiMap(std::istream& in, const std::string& sourceName);
/// Writes a MovingAI .map ('.' free, '@' blocked). Throws hvg::Error if the file cannot be written.
void writeMovingAiMap(const Grid& grid, const std::string& path);
/// Writes a MovingAI .map to a stream (the caller checks the stream's state).
void writeMovingAiMap(const Grid& grid, std::ostream& out);

/// One query of a scenario. Start and goal are cells; the benchmarks use their top-left corner
/// (the lattice vertex (x, y)) as the query's lattice points.
struct ScenarioQuery {
  /// The file's bucket column.
  int bucket = 0;
  /// The map file named by the line.
  std::string map;
  /// The map's width according to the line.
  int width = 0;
  /// The map's height according to the line.
  int height = 0;
  /// Start cell, x.
  int startX = 0;
  /// Start cell, y.
  int startY = 0;
  /// Goal cell, x.
  int goalX = 0;
  /// Goal cell, y.
  int goalY = 0;
  double optimalLength = 0.0;  ///< the octile optimum from the file (not the any-angle optimum)
  int line = 0;                ///< line number in the file
};

/// Reads a .scen ("version 1" and the older flavour with a path in the map column).
std::vector<ScenarioQuery> readScenario(const std::string& path);
std::vector<ScenarioQuery> parseScenario(std::istream& in, const std::string& sourceName);
/// Throws hvg::ParseError (scenario file and line) if a query's size does not match the grid or
/// its start or goal cell is outside it or blocked.
void checkScenario(const std::vector<ScenarioQuery>& queries, const Grid& grid,
                   const std::string& sourceName);

}  // namespace hvg
