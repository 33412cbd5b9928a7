/* hvg OMPL plugin: GridValidityChecker. */
#include "hvg_ompl/GridValidityChecker.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ompl
{
    namespace base
    {
        namespace
        {
            // Distance from p to the square of cell (i, j), in cell units.
            double cellDistance(const hvg::Point &p, int i, int j)
            {
                const double dx = std::max({static_cast<double>(i) - p.x, 0.0, p.x - static_cast<double>(i + 1)});
                const double dy = std::max({static_cast<double>(j) - p.y, 0.0, p.y - static_cast<double>(j + 1)});
                return std::hypot(dx, dy);
            }
        }  // namespace

        GridValidityChecker::GridValidityChecker(const SpaceInformationPtr &si, GridMapPtr map)
            : StateValidityChecker(si), map_(std::move(map)), space_(si->getStateSpace().get())
        {
            if (!map_)
                throw Exception("GridValidityChecker: the grid map is null");
            if (!GridMap::readsPoints(space_))
                throw Exception("GridValidityChecker: " + GridMap::whyUnsupported(space_));
            specs_.clearanceComputationType = StateValidityCheckerSpecs::EXACT;
        }

        bool GridValidityChecker::isValid(const State *state) const
        {
            const hvg::Point p = map_->cellPoint(space_, state);
            return std::isfinite(p.x) && std::isfinite(p.y) && map_->getGrid().inFreeClosure(p);
        }

        double GridValidityChecker::clearance(const State *state) const
        {
            const hvg::Point p = map_->cellPoint(space_, state);
            const hvg::Grid &grid = map_->getGrid();
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !grid.inFreeClosure(p))
                return 0.0;
            // Square rings of cells around the cell holding p; a cell of ring r is at least r - 1
            // away. The blocked outside of the map bounds the search.
            const double fx = std::floor(p.x);
            const double fy = std::floor(p.y);
            const int cx = static_cast<int>(std::clamp(fx, -1.0, static_cast<double>(grid.width())));
            const int cy = static_cast<int>(std::clamp(fy, -1.0, static_cast<double>(grid.height())));
            double best = std::numeric_limits<double>::infinity();
            for (int r = 0; static_cast<double>(r - 1) < best; ++r)
            {
                for (int i = cx - r; i <= cx + r; ++i)
                {
                    const bool edgeColumn = (i == cx - r || i == cx + r);
                    const int step = edgeColumn ? 1 : 2 * r;
                    for (int j = cy - r; j <= cy + r; j += (step == 0 ? 1 : step))
                    {
                        if (grid.blocked(i, j))
                            best = std::min(best, cellDistance(p, i, j));
                    }
                }
            }
            return best * map_->getResolution();
        }
    }  // namespace base
}  // namespace ompl
