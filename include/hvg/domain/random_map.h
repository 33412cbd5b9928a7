// Deterministic random maps like the HVG paper's (random<size>-<density>-<seed>): the same bytes
// on every machine for the same arguments.
#pragma once

#include <cstdint>
#include <string>

#include "hvg/domain/grid.h"

namespace hvg {

/// A width x height map with round(blockedFraction * W * H) blocked cells chosen uniformly from
/// the seed (own PRNG, no std:: distributions, so the result is platform independent).
Grid randomMap(int width, int height, double blockedFraction, uint64_t seed);

/// The paper's name for a square map: randomMapName(2000, 40, 0) == "random2000-40-0".
std::string randomMapName(int size, int densityPercent, uint64_t seed);

}  // namespace hvg
