/* hvg OMPL plugin: one-call set-up of OMPL's classes for planning on a grid. */
#ifndef HVG_OMPL_GRID_SETUP_
#define HVG_OMPL_GRID_SETUP_

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>

#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace base
    {
        /** \brief Installs a GridValidityChecker and a GridMotionValidator for \e map on \e si, so
            that every planner using \e si plans exactly on the grid. Throws ompl::Exception (the
            text of GridMap::whyUnsupported()) for a space the plugin does not support, car-like
            spaces (Dubins, Reeds-Shepp) included. */
        void setGridValidity(const SpaceInformationPtr &si, const GridMapPtr &map);
    }  // namespace base

    namespace geometric
    {
        /** \brief The state spaces the grid helpers build. */
        enum GridSpaceType
        {
            GRID_SPACE_REAL_VECTOR_2,
            GRID_SPACE_SE2
        };

        /** \brief A SimpleSetup on a space that covers \e map (GridMap::makeRealVectorStateSpace or
            makeSE2StateSpace), with the grid's exact validity checker and motion validator. */
        SimpleSetupPtr makeGridSimpleSetup(const base::GridMapPtr &map, GridSpaceType type = GRID_SPACE_REAL_VECTOR_2);
    }  // namespace geometric
}  // namespace ompl

#endif
