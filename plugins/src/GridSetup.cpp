/* hvg OMPL plugin: set-up helpers. */
#include "hvg_ompl/GridSetup.h"

#include <memory>

#include "hvg_ompl/GridMotionValidator.h"
#include "hvg_ompl/GridValidityChecker.h"

namespace ompl
{
    namespace base
    {
        void setGridValidity(const SpaceInformationPtr &si, const GridMapPtr &map)
        {
            si->setStateValidityChecker(std::make_shared<GridValidityChecker>(si, map));
            si->setMotionValidator(std::make_shared<GridMotionValidator>(si, map));
        }
    }  // namespace base

    namespace geometric
    {
        SimpleSetupPtr makeGridSimpleSetup(const base::GridMapPtr &map, GridSpaceType type)
        {
            if (!map)
                throw Exception("makeGridSimpleSetup: the grid map is null");
            base::StateSpacePtr space =
                type == GRID_SPACE_SE2 ? map->makeSE2StateSpace() : map->makeRealVectorStateSpace();
            auto ss = std::make_shared<SimpleSetup>(space);
            base::setGridValidity(ss->getSpaceInformation(), map);
            return ss;
        }
    }  // namespace geometric
}  // namespace ompl
