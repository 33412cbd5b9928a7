/* hvg OMPL plugin: exact motion validity on an occupancy grid. */
#ifndef HVG_OMPL_GRID_MOTION_VALIDATOR_
#define HVG_OMPL_GRID_MOTION_VALIDATOR_

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <utility>

#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace base
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(GridMotionValidator);
        /// @endcond

        /** \class ompl::base::GridMotionValidatorPtr
            \brief A shared pointer wrapper for ompl::base::GridMotionValidator */

        /** \brief Checks a motion as the straight segment between the two states' points with
            hvg's exact line of sight (hvg::checkSegment): the segment must meet no blocked cell's
            interior and must not pass between two blocked cells (along a shared blocked edge,
            along the map border beside a blocked cell, or through a pinch vertex). Unlike
            DiscreteMotionValidator, which tests sampled states, it never cuts a corner.

            The pinch rule of whole paths (a path must not bend at a pinch vertex from one free
            wedge into the other) is a property of two consecutive motions, not of one, and is
            therefore not checked here; it matters only for states lying exactly on a pinch
            vertex (see docs/ompl.md). The yaw of SE2 states is ignored. */
        class GridMotionValidator : public MotionValidator
        {
        public:
            /** \brief Throws ompl::Exception if \e map is null or the space of \e si is not
                supported (GridMap::whyUnsupported(), whose text the exception carries): a car-like
                space's motions are curves, not the segments this class checks. */
            GridMotionValidator(const SpaceInformationPtr &si, GridMapPtr map);

            /** \brief True iff both ends lie in the closure of a free cell and the segment between
                them is valid. */
            bool checkMotion(const State *s1, const State *s2) const override;

            /** \brief As checkMotion(s1, s2); when the motion is invalid, lastValid.first (if not
                null) is set to the last valid state along the motion and lastValid.second to its
                fraction of the motion. It is found by bisection on the exact segment test over
                the interpolated states (StateSpace::interpolate), down to getTolerance() cells
                along the segment: the returned state is always verified valid (the motion from s1
                to it passes the exact test), and the first invalid point lies less than the
                tolerance beyond it. If s1 itself is invalid, the fraction is 0 and the state is
                s1. */
            bool checkMotion(const State *s1, const State *s2, std::pair<State *, double> &lastValid) const override;

            /** \brief Length tolerance, in cell units, of the bisection in checkMotion(s1, s2,
                lastValid); default 1e-9. */
            double getTolerance() const
            {
                return tolerance_;
            }

            /** \brief Throws ompl::Exception unless tolerance > 0. */
            void setTolerance(double tolerance);

            /** \brief The map the validator tests against. */
            const GridMapPtr &getGridMap() const
            {
                return map_;
            }

        private:
            bool segmentValid(const hvg::Point &a, const hvg::Point &b) const;

            GridMapPtr map_;
            const StateSpace *space_;
            double tolerance_{1e-9};
        };
    }  // namespace base
}  // namespace ompl

#endif
