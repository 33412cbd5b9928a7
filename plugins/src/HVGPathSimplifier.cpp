/* hvg OMPL plugin: HVGPathSimplifier. */
#include "hvg_ompl/HVGPathSimplifier.h"

#include <ompl/util/Console.h>

#include <utility>
#include <vector>

#include "hvg/geometry/length.h"
#include "hvg/geometry/path_validator.h"
#include "hvg/util/error.h"
#include "hvg_ompl/GridValidityChecker.h"

namespace ompl
{
    namespace geometric
    {
        HVGPathSimplifier::HVGPathSimplifier(base::SpaceInformationPtr si, base::GridMapPtr map,
                                             const base::GoalPtr &goal, const base::OptimizationObjectivePtr &obj)
            : PathSimplifier(std::move(si), goal, obj), map_(std::move(map))
        {
        }

        HVGPathSimplifier::~HVGPathSimplifier() = default;

        void HVGPathSimplifier::setThreads(unsigned threads)
        {
            if (threads != threads_)
                engine_.reset();
            threads_ = threads;
        }

        base::GridMapPtr HVGPathSimplifier::getGridMap() const
        {
            if (map_)
                return map_;
            auto checker = std::dynamic_pointer_cast<base::GridValidityChecker>(si_->getStateValidityChecker());
            return checker ? checker->getGridMap() : nullptr;
        }

        bool HVGPathSimplifier::hvg(PathGeometric &path)
        {
            const base::GridMapPtr map = getGridMap();
            if (!map)
            {
                OMPL_WARN(
                    "HVGPathSimplifier: no grid map (pass one to the constructor or use a GridValidityChecker); "
                    "the path is left as it is");
                return false;
            }
            const base::StateSpace *space = si_->getStateSpace().get();
            if (!base::GridMap::isSupportedSpace(space))
            {
                OMPL_WARN(
                    "HVGPathSimplifier: state space '%s' is neither RealVector (dimension >= 2) nor SE2; "
                    "the path is left as it is",
                    space->getName().c_str());
                return false;
            }
            if (path.getStateCount() < 2)
                return false;

            const hvg::Grid &grid = map->getGrid();
            const hvg::Path input = map->cellPath(path);
            const hvg::PathCheck check = hvg::validatePath(grid, input);
            if (!check.valid())
            {
                OMPL_WARN("HVGPathSimplifier: the path is invalid on the grid and is left as it is: %s",
                          check.message.c_str());
                return false;
            }

            if (!engine_)
            {
                hvg::HvgOptions options;
                options.threads = threads_;
                options.validateInput = false;  // validated above, with the message reported
                engine_ = std::make_unique<hvg::HvgEngine>(options);
            }
            hvg::HvgResult result;
            try
            {
                result = engine_->run(grid, input);
            }
            catch (const hvg::Error &e)
            {
                OMPL_WARN("HVGPathSimplifier: the engine refused the path, which is left as it is: %s", e.what());
                return false;
            }
            lastStats_ = result.stats;
            const hvg::Path &output = result.path;
            if (result.stats.returnedInput || output.size() < 2 || output == input)
                return false;

            // The new path: the input's first and last states, fresh states in between.
            std::vector<base::State *> &states = path.getStates();
            std::vector<base::State *> fresh;
            fresh.reserve(output.size());
            fresh.push_back(states.front());
            for (std::size_t i = 1; i + 1 < output.size(); ++i)
            {
                base::State *s = si_->allocState();
                si_->copyState(s, states.front());  // SE2: a defined yaw before assignYaw sets it
                map->setCellPoint(space, s, output[i]);
                fresh.push_back(s);
            }
            fresh.push_back(states.back());

            // Re-check what was written, in the world frame it now lives in.
            hvg::Path written;
            written.reserve(fresh.size());
            for (const base::State *s : fresh)
                written.push_back(map->cellPoint(space, s));
            const hvg::PathCheck after = hvg::validatePath(grid, written);
            if (!after.valid())
            {
                OMPL_WARN(
                    "HVGPathSimplifier: the tautened path became invalid in the world frame (%s); "
                    "the input is kept",
                    after.message.c_str());
                for (std::size_t i = 1; i + 1 < fresh.size(); ++i)
                    si_->freeState(fresh[i]);
                return false;
            }

            for (std::size_t i = 1; i + 1 < states.size(); ++i)
                si_->freeState(states[i]);
            states.swap(fresh);
            map->assignYaw(space, path);
            return true;
        }

        bool HVGPathSimplifier::hvgWithShortcuts(PathGeometric &path)
        {
            const base::GridMapPtr map = getGridMap();
            if (!map || path.getStateCount() < 2)
                return hvg(path);
            // Lengths are compared exactly on the cell-frame polylines (hvg::isNotLonger).
            const hvg::Path input = map->cellPath(path);
            if (!hvg::validatePath(map->getGrid(), input).valid())
                return hvg(path);  // warns and leaves it

            PathGeometric taut(path);
            hvg(taut);
            const hvg::HvgStats tautStats = lastStats_;
            const hvg::Path tautCells = map->cellPath(taut);
            PathGeometric shortcut(path);
            simplifyMax(shortcut);
            hvg::Path shortcutCells = map->cellPath(shortcut);
            bool useShortcut = false;
            if (hvg::validatePath(map->getGrid(), shortcutCells).valid())
            {
                hvg(shortcut);
                shortcutCells = map->cellPath(shortcut);
                useShortcut = hvg::isNotLonger(shortcutCells, tautCells);
            }
            if (!useShortcut)
                lastStats_ = tautStats;
            const hvg::Path &bestCells = useShortcut ? shortcutCells : tautCells;
            if (bestCells == input || !hvg::isNotLonger(bestCells, input))
                return false;
            PathGeometric &best = useShortcut ? shortcut : taut;
            path = best;
            return true;
        }

        bool simplifySolutionWithHVG(SimpleSetup &ss, const base::GridMapPtr &map, hvg::HvgStats *stats)
        {
            const base::ProblemDefinitionPtr &pdef = ss.getProblemDefinition();
            if (!pdef || !pdef->hasSolution())
            {
                OMPL_WARN("simplifySolutionWithHVG: there is no solution path to simplify");
                return false;
            }
            auto *path = dynamic_cast<PathGeometric *>(pdef->getSolutionPath().get());
            if (path == nullptr)
            {
                OMPL_WARN("simplifySolutionWithHVG: the solution is not a geometric path");
                return false;
            }
            HVGPathSimplifier simplifier(ss.getSpaceInformation(), map, pdef->getGoal());
            const bool changed = simplifier.hvg(*path);
            if (stats != nullptr)
                *stats = simplifier.lastStats();
            return changed;
        }
    }  // namespace geometric
}  // namespace ompl
