/* hvg OMPL plugin: grid search followed by HVG post-processing, as an OMPL planner. */
#ifndef HVG_OMPL_GRID_HVG_
#define HVG_OMPL_GRID_HVG_

#include <ompl/base/Planner.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hvg/engine/hvg.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/grid_search.h"
#include "hvg/util/stop.h"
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
        OMPL_CLASS_FORWARD(GridHVG);
        /// @endcond

        /** \class ompl::geometric::GridHVGPtr
            \brief A shared pointer wrapper for ompl::geometric::GridHVG */

        /** \brief A search on the corner lattice of the grid (any of hvg::searchNames(): A*, weighted
            A*, Jump Point Search, or an any-angle search), then the Homotopic Visibility Graph,
            whose path is never longer than the shortest path homotopic to the search's path.

            The OMPL start and goal may be anywhere in the free space: each is joined by a
            straight, valid segment to the nearest corner of a free cell that contains it (a
            non-pinch corner where possible), and the search runs between those lattice
            vertices; HVG then tautens the whole path, from the exact start to the exact goal.

            Parameters (params().setParam() returns false, with an OMPL_WARN naming the value and
            the allowed range, for a bad value): \e search (one of "astar", "wastar", "jps",
            "theta", "lazytheta", "anya", the names of hvg::searchNames()), \e weight (of wastar,
            a finite number >= 1), \e threads (of the HVG engine, 0 = one per hardware thread, at
            most base::GridMap::MAX_THREADS) and \e post_process ("1" or "true": run HVG; "0" or
            "false": return the grid path; "hvgplus": run hvg::HvgPlus, HVG followed by an exact
            any-angle search that may leave the grid path's homotopy class, never longer than
            HVG's result).

            The search object is made once per map and parameter set and reused across solve()
            calls; it is made anew when the grid was edited in place (hvg::Grid::revision()).

            The termination condition stops the grid search (checked between its expansions) and
            the post-processing (between HVG's scans and the expansions of its graph search). If
            it fires during the search, solve() returns TIMEOUT; if it fires later, the solution
            is what is valid by then: the grid path, or the best path HVG had found, never longer
            than the grid path. That is an EXACT_SOLUTION in OMPL's sense (it reaches the goal
            state exactly; OMPL's APPROXIMATE_SOLUTION is a path that stops short of the goal), and
            the planner says it: an OMPL_INFORM, getLastTautened() and getLastStoppedEarly(), and
            the planner data's properties "tautened BOOLEAN", "stopped early BOOLEAN" and "grid
            path length REAL", which ompl::tools::Benchmark records with each run. Building the
            search's tables for a map it has not seen is not interrupted. The planner is
            deterministic and answers one query per solve() call (the first start and the first
            goal state). */
        class GridHVG : public base::Planner
        {
        public:
            /** \brief The grid is \e map, or, if null, the one of the GridValidityChecker of \e si
                (looked up in setup()). */
            GridHVG(const base::SpaceInformationPtr &si, base::GridMapPtr map = nullptr);

            ~GridHVG() override;

            /** \brief Plans from the first start state to the first goal state (see the class
                comment for the statuses). */
            base::PlannerStatus solve(const base::PlannerTerminationCondition &ptc) override;

            /** \brief Forgets the last solution (the search object is kept). */
            void clear() override;

            /** \brief Finds the grid map; throws ompl::Exception if there is none or the state
                space is not supported (GridMap::whyUnsupported(): car-like spaces are refused, since
                GridHVG's paths are straight segments). */
            void setup() override;

            /** \brief The vertices and edges of the last solution, and the properties "tautened
                BOOLEAN", "stopped early BOOLEAN" and "grid path length REAL" of the last solve(). */
            void getPlannerData(base::PlannerData &data) const override;

            /** \brief One of hvg::searchNames() ("astar", "wastar", "jps", "theta", "lazytheta",
                "anya"); throws ompl::Exception for another name. */
            void setSearch(const std::string &search);

            /** \brief The search's name. */
            const std::string &getSearch() const
            {
                return search_;
            }

            /** \brief The weight of "wastar"; throws ompl::Exception unless finite and >= 1. */
            void setWeight(double weight);

            /** \brief The weight of "wastar". */
            double getWeight() const
            {
                return weight_;
            }

            /** \brief The HVG engine's threads, 0 (one per hardware thread) to
                base::GridMap::MAX_THREADS; throws ompl::Exception above that. */
            void setThreads(unsigned threads);

            /** \brief The HVG engine's threads (0 = one per hardware thread). */
            unsigned getThreads() const
            {
                return threads_;
            }

            /** \brief Whether HVG runs on the search's path (else the path is the search's). */
            void setPostProcess(bool postProcess)
            {
                postProcess_ = postProcess;
            }

            /** \brief Whether HVG runs on the search's path. */
            bool getPostProcess() const
            {
                return postProcess_;
            }

            /** \brief Whether the post-processing (when getPostProcess()) is hvg::HvgPlus instead of
                plain HVG: never longer than HVG's result, never shorter than the optimum, and it
                may leave the grid path's homotopy class. The parameter post_process = "hvgplus"
                sets both. */
            void setHvgPlus(bool hvgPlus)
            {
                hvgPlus_ = hvgPlus;
            }

            /** \brief Whether the post-processing is hvg::HvgPlus. */
            bool getHvgPlus() const
            {
                return hvgPlus_;
            }

            /** \brief The length (metres, x-y plane) of the last grid path, start and goal joins
                included; 0 before a solve. */
            double getLastGridLength() const
            {
                return lastGridLength_;
            }

            /** \brief The statistics of the last HVG run. */
            const hvg::HvgStats &getLastHvgStats() const
            {
                return lastStats_;
            }

            /** \brief The lattice vertex the last query's search started from. */
            const hvg::Vertex &getLastStartVertex() const
            {
                return lastStartVertex_;
            }

            /** \brief The lattice vertex the last query's search ended at. */
            const hvg::Vertex &getLastGoalVertex() const
            {
                return lastGoalVertex_;
            }

            /** \brief Whether the last solution is the complete result of the post-processing (HVG,
                or hvgplus): false for the grid path (post_process off, out of time, or HVG failed)
                and for HVG's best path when the termination condition stopped it. */
            bool getLastTautened() const
            {
                return lastTautened_;
            }

            /** \brief Whether the termination condition fired before the last solve() finished its
                work: during the grid search (TIMEOUT, no solution), or before or during the
                post-processing (the solution is then the grid path or the best path HVG had found,
                valid and never longer than the grid path). */
            bool getLastStoppedEarly() const
            {
                return lastStoppedEarly_;
            }

        private:
            void freeSolution();

            /** The grid path from s to g through the first valid pair of candidate vertices. */
            base::PlannerStatus searchGrid(const hvg::Point &s, const hvg::Point &g,
                                           const std::vector<hvg::Vertex> &starts,
                                           const std::vector<hvg::Vertex> &goals, const hvg::StopCondition &stop,
                                           hvg::Path &gridPath);

            /** HVG or hvgplus on the grid path (the grid path itself if off, failed or out of time). */
            hvg::Path postProcess(const hvg::Path &gridPath, const hvg::StopCondition &stop);

            /** Writes \e finalPath (else \e gridPath) as the solution, checked in the world frame. */
            base::PlannerStatus addSolution(const base::State *start, const base::State *goal,
                                            const hvg::Path &gridPath, const hvg::Path &finalPath);

            base::GridMapPtr map_;
            base::GridMapPtr givenMap_;
            std::string search_{"astar"};
            double weight_{3.0};
            unsigned threads_{1};
            bool postProcess_{true};
            bool hvgPlus_{false};

            std::unique_ptr<hvg::GridSearch> searcher_;
            const hvg::Grid *searcherGrid_{nullptr};
            std::uint64_t searcherRevision_{0};
            std::shared_ptr<base::gridsupport::Engines> engines_;

            std::vector<base::State *> solution_;
            double lastGridLength_{0.0};
            bool lastTautened_{false};
            bool lastStoppedEarly_{false};
            hvg::HvgStats lastStats_;
            hvg::Vertex lastStartVertex_;
            hvg::Vertex lastGoalVertex_;
        };
    }  // namespace geometric
}  // namespace ompl

#endif
