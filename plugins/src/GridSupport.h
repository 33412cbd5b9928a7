/* hvg OMPL plugin, private (not installed): the steps HVGPathSimplifier and GridHVG share. */
#ifndef HVG_OMPL_SRC_GRID_SUPPORT_
#define HVG_OMPL_SRC_GRID_SUPPORT_

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/post/post_processor.h"
#include "hvg/util/stop.h"
#include "hvg_ompl/GridMap.h"

namespace ompl
{
    namespace base
    {
        namespace gridsupport
        {
            /** True iff \e threads is a thread count the plugin accepts (0 to GridMap::MAX_THREADS). */
            bool threadsInRange(unsigned long threads);

            /** "0 (one per hardware thread) to 1024": the accepted range, for messages. */
            std::string threadRange();

            /** The one check of a thread count: throws ompl::Exception ("caller: N threads
                requested; the range is ...") unless threadsInRange(threads). */
            void checkThreads(const std::string &caller, unsigned long threads);

            /** \e given if not null, else the map of the GridValidityChecker of \e si (null if it has
                none). */
            GridMapPtr findMap(const GridMapPtr &given, const SpaceInformation &si);

            /** Writes the cell path \e cells into \e path, whose first and last state objects are kept
                (cells.front() and cells.back() must be their points); docs/ompl.md says what each
                coordinate of a new state is. The written path is read back and checked with
                hvg::validatePath: if the world frame made it invalid, \e path is left as it was and
                the failed check returned; else the replaced states are appended to \e removed. */
            hvg::PathCheck writeCellPath(const GridMap &map, const SpaceInformation &si, geometric::PathGeometric &path,
                                         const std::vector<hvg::Point> &cells, std::vector<State *> &removed);

            /** An HVG engine with \e threads workers (checkThreads first); with \e validateInput
                false, the caller has validated the paths (and reported why not). */
            std::unique_ptr<hvg::HvgEngine> makeEngine(unsigned threads, bool validateInput);

            /** As makeEngine(), an hvg::HvgPlus whose HVG engine has the same options. */
            std::unique_ptr<hvg::HvgPlus> makeHvgPlus(unsigned threads, bool validateInput);

            /** The post-processors of one simplifier or planner (hvg::makePostProcessor), made on
                first use. */
            struct Engines
            {
                bool validateInput{true};
                unsigned threads{1};
                std::unique_ptr<hvg::PostProcessor> engine;  // "hvg"
                std::unique_ptr<hvg::PostProcessor> plus;    // "hvgplus"

                /** checkThreads(caller, count), then forgets the engines made with another count. */
                void setThreads(const std::string &caller, unsigned count);

                /** The one switch between the post-processors: HVG, or hvgplus if \e usePlus. */
                hvg::PostResult run(const hvg::Grid &grid, const hvg::Path &path, const hvg::StopCondition &stop,
                                    bool usePlus);
            };

            /** Deletes an Engines (for the classes whose headers only declare it). */
            void deleteEngines(Engines *engines);

            /** A stop condition that fires when \e ptc does (\e ptc must outlive it). */
            hvg::StopCondition stopWhen(const PlannerTerminationCondition &ptc);
        }  // namespace gridsupport
    }      // namespace base
}  // namespace ompl

#endif
