// The grid searches by name, for the command line, the demos and the OMPL plugin.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/search/grid_search.h"

namespace hvg {

/// A search bound to grid (which must outlive it): "astar", "wastar" (weighted A* with the given
/// weight), "jps", and the any-angle searches "theta", "lazytheta" and "anya". Throws hvg::Error
/// listing the valid names for an unknown name, or for a bad weight.
std::unique_ptr<GridSearch> makeSearch(const std::string& name, const Grid& grid,
                                       double weight = 3.0);

/// The names makeSearch accepts, in a fixed order.
std::vector<std::string> searchNames();

/// Whether the search named name returns an any-angle path (Theta*, Lazy Theta*, ANYA: turning
/// points joined by segments of any direction) rather than a grid path. Throws hvg::Error for an
/// unknown name.
bool isAnyAngleSearch(const std::string& name);

}  // namespace hvg
