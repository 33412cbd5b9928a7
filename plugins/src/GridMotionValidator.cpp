/* hvg OMPL plugin: GridMotionValidator. */
#include "hvg_ompl/GridMotionValidator.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

#include "hvg/domain/line_of_sight.h"

namespace ompl
{
    namespace base
    {
        GridMotionValidator::GridMotionValidator(const SpaceInformationPtr &si, GridMapPtr map)
            : MotionValidator(si), map_(std::move(map)), space_(si->getStateSpace().get())
        {
            if (!map_)
                throw Exception("GridMotionValidator: the grid map is null");
            const std::string why = GridMap::whyUnsupported(space_);
            if (!why.empty())
                throw Exception("GridMotionValidator: " + why);
        }

        void GridMotionValidator::setTolerance(double tolerance)
        {
            if (!(tolerance > 0.0) || !std::isfinite(tolerance))
                throw Exception("GridMotionValidator: the tolerance must be a positive number of cells");
            tolerance_ = tolerance;
        }

        bool GridMotionValidator::segmentValid(const hvg::Point &a, const hvg::Point &b) const
        {
            const hvg::Grid &grid = map_->getGrid();
            // checkSegment reports non-finite ends; a zero-length segment still needs its point free.
            return grid.inFreeClosure(a) && grid.inFreeClosure(b) && hvg::checkSegment(grid, a, b).valid();
        }

        bool GridMotionValidator::checkMotion(const State *s1, const State *s2) const
        {
            const bool ok = segmentValid(map_->cellPoint(space_, s1), map_->cellPoint(space_, s2));
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }

        bool GridMotionValidator::checkMotion(const State *s1, const State *s2,
                                              std::pair<State *, double> &lastValid) const
        {
            const hvg::Point a = map_->cellPoint(space_, s1);
            const hvg::Point b = map_->cellPoint(space_, s2);
            if (segmentValid(a, b))
            {
                ++valid_;
                return true;
            }
            ++invalid_;
            const hvg::Grid &grid = map_->getGrid();
            if (!grid.inFreeClosure(a) || !std::isfinite(b.x) || !std::isfinite(b.y))
            {
                if (lastValid.first != nullptr)
                    si_->copyState(lastValid.first, s1);
                lastValid.second = 0.0;
                return false;
            }
            // Bisection on the fraction t: the motion to the interpolated state at lo is valid, the one
            // to hi is not. Valid prefixes of a segment are valid, so the answer is an interval [0, t*).
            State *probe = si_->allocState();
            const double length = hvg::distance(a, b);
            double lo = 0.0;
            double hi = 1.0;
            for (int iteration = 0; iteration < 200 && (hi - lo) * length > tolerance_; ++iteration)
            {
                const double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi)
                    break;
                space_->interpolate(s1, s2, mid, probe);
                if (segmentValid(a, map_->cellPoint(space_, probe)))
                    lo = mid;
                else
                    hi = mid;
            }
            if (lastValid.first != nullptr)
            {
                if (lo > 0.0)
                    space_->interpolate(s1, s2, lo, lastValid.first);
                else
                    si_->copyState(lastValid.first, s1);
            }
            lastValid.second = lo;
            si_->freeState(probe);
            return false;
        }
    }  // namespace base
}  // namespace ompl
