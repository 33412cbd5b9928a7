/* hvg OMPL plugin: the Homotopic Visibility Graph as an OMPL path simplifier. */
#ifndef HVG_OMPL_HVG_PATH_SIMPLIFIER_
#define HVG_OMPL_HVG_PATH_SIMPLIFIER_

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>

#include "hvg/post/hvg.h"
#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace geometric
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(HVGPathSimplifier);
        /// @endcond

        /** \class ompl::geometric::HVGPathSimplifierPtr
            \brief A shared pointer wrapper for ompl::geometric::HVGPathSimplifier */

        /** \brief A PathSimplifier that can also replace a path on a grid by the shortest path
            homotopic to it, with hvg's Homotopic Visibility Graph (Senthil Kumar, Aine, Likhachev,
            "Euclidean Distance-Optimal Post-Processing of Grid-Based Paths", AAAI 2021).

            hvg() accepts any valid path on the grid: grid paths, and the polylines of sampling
            planners (RRTConnect, RRT*, PRM, ...). The result is never longer than the input, in
            the x-y plane. The grid is the one given to the constructor, or else the one of the
            SpaceInformation's GridValidityChecker.

            OMPL's SimpleSetup and Benchmark call the base class's non-virtual simplify() on a
            simplifier they create themselves, so this class cannot be slipped in there: call
            hvg() on the solution path, or use simplifySolutionWithHVG(). */
        class HVGPathSimplifier : public PathSimplifier
        {
        public:
            /** \brief The grid is taken from the GridValidityChecker of \e si when hvg() runs. */
            using PathSimplifier::PathSimplifier;

            /** \brief Simplifies on \e map (which must be the map the path was planned on). */
            HVGPathSimplifier(base::SpaceInformationPtr si, base::GridMapPtr map, const base::GoalPtr &goal = {},
                              const base::OptimizationObjectivePtr &obj = nullptr);

            ~HVGPathSimplifier() override;

            /** \brief Tautens \e path in place: afterwards it is the shortest path homotopic to the
                input (its first and last states are the input's, unchanged). States are reused
                or allocated and freed through the SpaceInformation. Returns true if the path
                changed. If the path is not valid under the exact grid rules, or no grid is
                known, the path is left untouched, an OMPL_WARN says why, and false is returned.
                The written path is re-checked after its conversion to the world frame; should
                rounding ever make it invalid, the input is kept (with a warning). */
            bool hvg(PathGeometric &path);

            /** \brief hvg() is optimal within the input's homotopy class, but OMPL's shortcutting may
                leave that class for a shorter one (when a shortcut jumps over an obstacle the
                input winds around). This runs hvg() on a copy of \e path and on a copy first
                simplified by simplifyMax(), and keeps the shorter valid result (x-y length): the
                result is never longer than simplifyMax() alone nor than hvg() alone. Returns true
                if the path changed; an invalid input is left untouched (with a warning). The
                simplifyMax() copy is used only if it passes the exact grid check (it may not, if
                the SpaceInformation uses OMPL's sampling motion validator). */
            bool hvgWithShortcuts(PathGeometric &path);

            /** \brief The statistics of the last hvg() call that ran the engine. */
            const hvg::HvgStats &lastStats() const
            {
                return lastStats_;
            }

            /** \brief The engine's worker threads (0 = one per hardware thread); the result does
                not depend on it. */
            void setThreads(unsigned threads);

            unsigned getThreads() const
            {
                return threads_;
            }

            /** \brief The map hvg() works on: the constructor's, else the validity checker's
                (null if neither). */
            base::GridMapPtr getGridMap() const;

        private:
            base::GridMapPtr map_;
            unsigned threads_{1};
            std::unique_ptr<hvg::HvgEngine> engine_;
            hvg::HvgStats lastStats_;
        };

        /** \brief Runs HVGPathSimplifier::hvg() on the solution path of \e ss (whose
            SpaceInformation must use a GridValidityChecker, or pass \e map). Returns true if
            the path changed; false if there is no solution path or it could not be improved.
            \e stats, if not null, receives the run's statistics. */
        bool simplifySolutionWithHVG(SimpleSetup &ss, const base::GridMapPtr &map = nullptr,
                                     hvg::HvgStats *stats = nullptr);
    }  // namespace geometric
}  // namespace ompl

#endif
