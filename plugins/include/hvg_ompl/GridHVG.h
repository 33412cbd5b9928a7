/* hvg OMPL plugin: grid search followed by HVG post-processing, as an OMPL planner. */
#ifndef HVG_OMPL_GRID_HVG_
#define HVG_OMPL_GRID_HVG_

#include <ompl/base/Planner.h>

#include <memory>
#include <string>
#include <vector>

#include "hvg/post/hvg.h"
#include "hvg/search/grid_search.h"
#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace geometric
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(GridHVG);
        /// @endcond

        /** \class ompl::geometric::GridHVGPtr
            \brief A shared pointer wrapper for ompl::geometric::GridHVG */

        /** \brief Grid search on the corner lattice (A*, weighted A* or Jump Point Search),
            then the Homotopic Visibility Graph: the Euclidean-shortest path homotopic to the
            grid path.

            The OMPL start and goal may be anywhere in the free space: each is joined by a
            straight, valid segment to the nearest corner of a free cell that contains it (a
            non-pinch corner where possible), and the search runs between those lattice
            vertices; HVG then tautens the whole path, from the exact start to the exact goal.

            Parameters: \e search ("astar", "wastar" or "jps"), \e weight (of wastar, >= 1),
            \e threads (of the HVG engine, 0 = one per hardware thread) and \e post_process (run
            HVG, or return the grid path).

            The termination condition is checked before the search, between the search and HVG,
            and after HVG; a running search or HVG pass is not interrupted. If the condition
            fires after the search, the grid path is returned as the (exact) solution. The
            planner is deterministic and answers one query per solve() call (the first start and
            the first goal state). */
        class GridHVG : public base::Planner
        {
        public:
            /** \brief The grid is \e map, or, if null, the one of the GridValidityChecker of \e si
                (looked up in setup()). */
            GridHVG(const base::SpaceInformationPtr &si, base::GridMapPtr map = nullptr);

            ~GridHVG() override;

            base::PlannerStatus solve(const base::PlannerTerminationCondition &ptc) override;

            void clear() override;

            void setup() override;

            /** \brief The vertices and edges of the last solution. */
            void getPlannerData(base::PlannerData &data) const override;

            /** \brief "astar", "wastar" or "jps"; throws ompl::Exception for another name. */
            void setSearch(const std::string &search);

            const std::string &getSearch() const
            {
                return search_;
            }

            /** \brief The weight of "wastar"; throws ompl::Exception unless >= 1. */
            void setWeight(double weight);

            double getWeight() const
            {
                return weight_;
            }

            void setThreads(unsigned threads);

            unsigned getThreads() const
            {
                return threads_;
            }

            void setPostProcess(bool postProcess)
            {
                postProcess_ = postProcess;
            }

            bool getPostProcess() const
            {
                return postProcess_;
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

            /** \brief The lattice vertices the last query's search ran between. */
            const hvg::Vertex &getLastStartVertex() const
            {
                return lastStartVertex_;
            }

            const hvg::Vertex &getLastGoalVertex() const
            {
                return lastGoalVertex_;
            }

        private:
            void freeSolution();

            base::GridMapPtr map_;
            base::GridMapPtr givenMap_;
            std::string search_{"astar"};
            double weight_{3.0};
            unsigned threads_{1};
            bool postProcess_{true};

            std::unique_ptr<hvg::GridSearch> searcher_;
            std::unique_ptr<hvg::HvgEngine> engine_;

            std::vector<base::State *> solution_;
            double lastGridLength_{0.0};
            hvg::HvgStats lastStats_;
            hvg::Vertex lastStartVertex_;
            hvg::Vertex lastGoalVertex_;
        };
    }  // namespace geometric
}  // namespace ompl

#endif
