/* hvg OMPL plugin: the Homotopic Visibility Graph as an OMPL path simplifier. */
#ifndef HVG_OMPL_HVG_PATH_SIMPLIFIER_
#define HVG_OMPL_HVG_PATH_SIMPLIFIER_

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <vector>

#include "hvg/engine/hvg.h"
#include "hvg/post/hvg_plus.h"
#include "hvg_ompl/GridMap.h"

namespace ompl
{
    /// @cond IGNORE
    namespace base
    {
        namespace gridsupport
        {
            struct Engines;
        }
    }  // namespace base
    /// @endcond

    namespace geometric
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(HVGPathSimplifier);
        /// @endcond

        /** \class ompl::geometric::HVGPathSimplifierPtr
            \brief A shared pointer wrapper for ompl::geometric::HVGPathSimplifier */

        /** \brief A PathSimplifier that can also tauten a path on a grid with hvg's Homotopic
            Visibility Graph (Senthil Kumar, Aine, Likhachev, "Euclidean Distance-Optimal
            Post-Processing of Grid-Based Paths", AAAI 2021).

            hvg() accepts any valid path on the grid: grid paths, and the polylines of sampling
            planners (RRTConnect, RRT*, PRM, ...). Its result is never longer, in the x-y plane,
            than the shortest path homotopic to the input (so never longer than the input); it
            may end in a shorter homotopy class. The grid is the one given to the constructor, or
            else the one of the SpaceInformation's GridValidityChecker.

            Like OMPL's own simplifiers, hvg() and hvgWithShortcuts() free the states they remove
            from a path only if freeStates() is true (the default).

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

            /** \brief Not copyable (a simplifier owns its engines and their threads). */
            HVGPathSimplifier(const HVGPathSimplifier &) = delete;

            /** \brief Not copyable. */
            HVGPathSimplifier &operator=(const HVGPathSimplifier &) = delete;

            /** \brief Tautens \e path in place. The result is valid, and in the x-y plane never longer
                than the shortest path homotopic to the input; it may be shorter than that, in
                another homotopy class (an input that loops round an obstacle may lose the loop).

                The first and last state objects are the input's, unchanged; every state in between
                is new, allocated through the SpaceInformation (a copy of the first state, moved to
                its point: the coordinates of a RealVectorStateSpace beyond x and y are interpolated
                from the first state's to the last's by x-y arc length, and the yaw of SE2 states
                follows GridMap::getYawMode()). The replaced states are freed if freeStates() is
                true, and left to the caller otherwise.

                Returns true if the path changed. If the path is not valid under the exact grid
                rules, or no grid is known, the path is left untouched, an OMPL_WARN says why
                (positions in cell units), and false is returned. The written path is re-checked
                after its conversion to the world frame; should rounding ever make it invalid, the
                input is kept (with a warning). Throws ompl::Exception for a car-like space
                (GridMap::whyUnsupported()): its states are joined by curves, not the segments HVG
                writes. */
            bool hvg(PathGeometric &path);

            /** \brief As hvg(path), within the time \e ptc allows, as OMPL's simplify(path, ptc):
                the engine checks \e ptc between its scans and between the expansions of its graph
                search, and returns soon after it fires with the best valid path it has found, never
                longer than the input (the input itself if none); getLastHvgStats().stopped then says
                so. A condition that never fires gives hvg(path)'s result. */
            bool hvg(PathGeometric &path, const base::PlannerTerminationCondition &ptc);

            /** \brief As hvg(), with hvg::HvgPlus: after HVG, an exact any-angle search (ANYA)
                between the path's ends, which may end in another homotopy class (ends that are
                not lattice points, as those of sampling planners, are joined to the nearest
                corner of their cell, and that path is tautened by HVG); the shorter of the two is
                kept (x-y length, compared exactly). So the result is valid, never longer than
                hvg()'s, and never shorter than the shortest valid path on the grid.

                The state objects, freeing (freeStates()), warnings and return value are those of
                hvg(); getLastHvgStats() gives the HVG part's statistics. */
            bool hvgPlus(PathGeometric &path);

            /** \brief As hvgPlus(path), within the time \e ptc allows (as hvg(path, ptc); the exact
                search after HVG stops too, and HVG's result is kept if it has not finished). */
            bool hvgPlus(PathGeometric &path, const base::PlannerTerminationCondition &ptc);

            /** \brief hvg() does not look for shorter homotopy classes, and OMPL's shortcutting may
                reach one (when a shortcut jumps over an obstacle the input winds around). This
                runs hvg() on a copy of \e path and on a copy first simplified by simplifyMax(),
                and keeps the shorter valid result (x-y length, compared exactly): the result is
                never longer than simplifyMax() alone nor than hvg() alone. Returns true if the
                path changed; an invalid input is left untouched (with a warning). The
                simplifyMax() copy is used only if it passes the exact grid check (it may not, if
                the SpaceInformation uses OMPL's sampling motion validator).

                The first state object of \e path is kept, and so is the last unless simplifyMax()
                moved to another state of a sampleable goal region; the states between are new.
                The replaced states are freed if freeStates() is true, and left to the caller
                otherwise (the copies' own states are always freed). */
            bool hvgWithShortcuts(PathGeometric &path);

            /** \brief As hvgWithShortcuts(path), within the time \e ptc allows: the copy is shortcut
                by simplify(copy, ptc, false) instead of simplifyMax(), both HVG runs stop as in
                hvg(path, ptc), and the shortcut candidate is skipped if \e ptc fired during the first
                run. The result is valid and never longer than the input; getLastHvgStats().stopped
                says whether \e ptc cut the call short. */
            bool hvgWithShortcuts(PathGeometric &path, const base::PlannerTerminationCondition &ptc);

            /** \brief The statistics of the last hvg() call that ran the engine (for
                hvgWithShortcuts(), those of the candidate kept). With a termination condition,
                stopped says whether it cut the call short. */
            const hvg::HvgStats &getLastHvgStats() const
            {
                return lastStats_;
            }

            /** \brief The same as getLastHvgStats().
                \deprecated The name of earlier versions; use getLastHvgStats() (GridHVG's name). */
            const hvg::HvgStats &lastStats() const
            {
                return lastStats_;
            }

            /** \brief The engine's worker threads, 0 (one per hardware thread) to
                base::GridMap::MAX_THREADS; the result does not depend on it. Throws
                ompl::Exception above that range. */
            void setThreads(unsigned threads);

            /** \brief The engine's worker threads (0 = one per hardware thread). */
            unsigned getThreads() const
            {
                return threads_;
            }

            /** \brief The map hvg() works on: the constructor's, else the validity checker's
                (null if neither). */
            base::GridMapPtr getGridMap() const;

        private:
            /** hvg() (or hvgPlus() if \e plus) without freeing: the replaced states are appended
                to \e removed. The engine gives up soon after \e stop fires. */
            bool tauten(PathGeometric &path, std::vector<base::State *> &removed, bool plus,
                        const hvg::StopCondition &stop);

            /** tauten(), then the replaced states freed if freeStates(). */
            bool tautenAndRelease(PathGeometric &path, bool plus, const hvg::StopCondition &stop);

            /** hvgWithShortcuts(), with \e ptc if not null. */
            bool withShortcuts(PathGeometric &path, const base::PlannerTerminationCondition *ptc);

            /** Makes \e path the states of \e best: the first state object is kept, and the last
                too unless \e best ends elsewhere; the replaced ones are appended to \e removed. */
            void adopt(PathGeometric &path, const PathGeometric &best, std::vector<base::State *> &removed) const;

            /** Frees \e states if \e free, and empties the list either way. */
            void release(std::vector<base::State *> &states, bool free) const;

            /** The engines of a simplifier (input validated by the caller). */
            static std::shared_ptr<base::gridsupport::Engines> newEngines();

            base::GridMapPtr map_;
            unsigned threads_{1};
            std::shared_ptr<base::gridsupport::Engines> engines_{newEngines()};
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
