// Small helpers shared by the tests.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "hvg/domain/grid.h"

namespace hvg::test {

/// The folder of MovingAI benchmark maps: $HVG_SHARED_MAPS if set, else the configured default.
std::string sharedMapsDir();
/// True if sharedMapsDir() exists (tests that need it skip with a message otherwise).
bool haveSharedMaps();
/// The project's source folder (for bundled data such as data/).
std::string sourceDir();

/// A w x h grid with each cell blocked with probability density, from a seeded std::mt19937_64.
Grid randomGrid(int w, int h, double density, uint64_t seed);

/// A uniformly drawn lattice vertex of g touching at least one free cell (draws x, then y, from
/// rng until one does). Throws hvg::Error if g has no free cell.
Vertex randomVertexTouchingFree(const Grid& g, std::mt19937_64& rng);

}  // namespace hvg::test
