/* hvg OMPL plugin: state validity on an occupancy grid. */
#ifndef HVG_OMPL_GRID_VALIDITY_CHECKER_
#define HVG_OMPL_GRID_VALIDITY_CHECKER_

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace base
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(GridValidityChecker);
        /// @endcond

        /** \class ompl::base::GridValidityCheckerPtr
            \brief A shared pointer wrapper for ompl::base::GridValidityChecker */

        /** \brief A state is valid iff its point lies in the closure of a free cell of the grid
            (so a state on the boundary between a free and a blocked cell is valid, as is a
            state at a pinch vertex). The test is exact in cell units. */
        class GridValidityChecker : public StateValidityChecker
        {
        public:
            /** \brief Throws ompl::Exception if the space of \e si is neither RealVector (dimension
                >= 2) nor SE2 (GridMap::readsPoints()), or if \e map is null. Car-like SE2 spaces
                (Dubins, Reeds-Shepp) are accepted: a state's validity is its point's; their motions
                need a motion validator that follows their curves (not GridMotionValidator). */
            GridValidityChecker(const SpaceInformationPtr &si, GridMapPtr map);

            /** \brief True iff the state's point is finite and in the closure of a free cell. */
            bool isValid(const State *state) const override;

            /** \brief The Euclidean distance, in metres, from the state's point to the nearest
                blocked cell (cells outside the map count as blocked); 0 for an invalid state or
                one on the boundary of a blocked cell. The distance to each cell is computed in
                double precision from the exact cell geometry (clearanceComputationType is
                EXACT in that sense); cells are visited in square rings around the point until no
                closer cell can exist, so the cost grows with the square of the clearance. */
            double clearance(const State *state) const override;

            /** \brief The map the checker tests against. */
            const GridMapPtr &getGridMap() const
            {
                return map_;
            }

        private:
            GridMapPtr map_;
            const StateSpace *space_;
        };
    }  // namespace base
}  // namespace ompl

#endif
