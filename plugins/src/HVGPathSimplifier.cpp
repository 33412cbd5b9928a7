/* hvg OMPL plugin: HVGPathSimplifier. */
#include "hvg_ompl/HVGPathSimplifier.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <string>
#include <utility>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/util/error.h"

#include "GridSupport.h"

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

        std::shared_ptr<base::gridsupport::Engines> HVGPathSimplifier::newEngines()
        {
            auto engines = std::make_shared<base::gridsupport::Engines>();
            engines->validateInput = false;  // tauten() validates, with its own message
            return engines;
        }

        void HVGPathSimplifier::setThreads(unsigned threads)
        {
            engines_->setThreads("HVGPathSimplifier", threads);
            threads_ = threads;
        }

        base::GridMapPtr HVGPathSimplifier::getGridMap() const
        {
            return base::gridsupport::findMap(map_, *si_);
        }

        void HVGPathSimplifier::release(std::vector<base::State *> &states, bool free) const
        {
            if (free)
                for (base::State *s : states)
                    si_->freeState(s);
            states.clear();
        }

        bool HVGPathSimplifier::hvg(PathGeometric &path)
        {
            return tautenAndRelease(path, false, {});
        }

        bool HVGPathSimplifier::hvg(PathGeometric &path, const base::PlannerTerminationCondition &ptc)
        {
            return tautenAndRelease(path, false, base::gridsupport::stopWhen(ptc));
        }

        bool HVGPathSimplifier::hvgPlus(PathGeometric &path)
        {
            return tautenAndRelease(path, true, {});
        }

        bool HVGPathSimplifier::hvgPlus(PathGeometric &path, const base::PlannerTerminationCondition &ptc)
        {
            return tautenAndRelease(path, true, base::gridsupport::stopWhen(ptc));
        }

        bool HVGPathSimplifier::tautenAndRelease(PathGeometric &path, bool plus, const hvg::StopCondition &stop)
        {
            std::vector<base::State *> removed;
            const bool changed = tauten(path, removed, plus, stop);
            release(removed, freeStates());
            return changed;
        }

        bool HVGPathSimplifier::tauten(PathGeometric &path, std::vector<base::State *> &removed, bool plus,
                                       const hvg::StopCondition &stop)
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
            if (!base::GridMap::readsPoints(space))
            {
                OMPL_WARN("HVGPathSimplifier: %s; the path is left as it is",
                          base::GridMap::whyUnsupported(space).c_str());
                return false;
            }
            const std::string why = base::GridMap::whyUnsupported(space);
            if (!why.empty())
                throw Exception("HVGPathSimplifier: " + why);
            if (path.getStateCount() < 2)
                return false;

            const hvg::Grid &grid = map->getGrid();
            const hvg::Path input = map->cellPath(path);
            const hvg::PathCheck check = hvg::validatePath(grid, input);
            if (!check.valid())
            {
                OMPL_WARN(
                    "HVGPathSimplifier: the path is invalid on the grid (positions in cell units, "
                    "cell = (world - origin) / resolution) and is left as it is: %s",
                    check.message.c_str());
                return false;
            }

            hvg::PostResult result;
            try
            {
                result = engines_->run(grid, input, stop, plus);
            }
            catch (const hvg::Error &e)
            {
                OMPL_WARN("HVGPathSimplifier: the engine refused the path, which is left as it is: %s", e.what());
                return false;
            }
            lastStats_ = result.hvg;
            lastStats_.stopped = result.stopped;
            if ((result.hvg.returnedInput && !plus) || result.path.size() < 2 || result.path == input)
                return false;

            const hvg::PathCheck after = base::gridsupport::writeCellPath(*map, *si_, path, result.path, removed);
            if (!after.valid())
            {
                OMPL_WARN(
                    "HVGPathSimplifier: the tautened path became invalid in the world frame (positions in "
                    "cell units): %s; the input is kept",
                    after.message.c_str());
                return false;
            }
            return true;
        }

        bool HVGPathSimplifier::hvgWithShortcuts(PathGeometric &path)
        {
            return withShortcuts(path, nullptr);
        }

        bool HVGPathSimplifier::hvgWithShortcuts(PathGeometric &path, const base::PlannerTerminationCondition &ptc)
        {
            return withShortcuts(path, &ptc);
        }

        bool HVGPathSimplifier::withShortcuts(PathGeometric &path, const base::PlannerTerminationCondition *ptc)
        {
            const base::GridMapPtr map = getGridMap();
            const hvg::Path input = map && path.getStateCount() >= 2 ? map->cellPath(path) : hvg::Path{};
            if (input.empty() || !hvg::validatePath(map->getGrid(), input).valid())
                return ptc ? hvg(path, *ptc) : hvg(path);  // warns and leaves it
            const hvg::StopCondition stop = ptc ? base::gridsupport::stopWhen(*ptc) : hvg::StopCondition{};

            // Two candidates, on copies that own their states: the removed ones are always freed.
            // Lengths are compared exactly on the cell-frame polylines (hvg::isNotLonger).
            std::vector<base::State *> removed;
            PathGeometric taut(path);
            tauten(taut, removed, false, stop);
            release(removed, true);
            const hvg::HvgStats tautStats = lastStats_;
            const hvg::Path tautCells = map->cellPath(taut);

            PathGeometric shortcut(path);
            hvg::Path shortcutCells;
            bool useShortcut = false;
            if (!stop())
            {
                const bool userFrees = freeStates();
                freeStates(true);
                if (ptc)
                    simplify(shortcut, *ptc, false);
                else
                    simplifyMax(shortcut);
                freeStates(userFrees);
                if (hvg::validatePath(map->getGrid(), map->cellPath(shortcut)).valid())
                {
                    tauten(shortcut, removed, false, stop);
                    release(removed, true);
                    shortcutCells = map->cellPath(shortcut);
                    useShortcut = hvg::isNotLonger(shortcutCells, tautCells);
                }
            }
            if (!useShortcut)
                lastStats_ = tautStats;
            lastStats_.stopped = lastStats_.stopped || stop.stopped();
            const hvg::Path &bestCells = useShortcut ? shortcutCells : tautCells;
            if (bestCells == input || !hvg::isNotLonger(bestCells, input))
                return false;
            adopt(path, useShortcut ? shortcut : taut, removed);
            release(removed, freeStates());
            return true;
        }

        void HVGPathSimplifier::adopt(PathGeometric &path, const PathGeometric &best,
                                      std::vector<base::State *> &removed) const
        {
            // The first state object is kept, as by hvg(), and so is the last unless simplify()
            // moved to another goal state (with a GoalSampleableRegion).
            std::vector<base::State *> &states = path.getStates();
            const std::size_t n = best.getStateCount();
            const base::State *last = best.getState(static_cast<unsigned int>(n - 1));
            if (!si_->equalStates(states.back(), last))
            {
                removed.push_back(states.back());
                states.back() = si_->cloneState(last);
            }
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
                removed.push_back(states[i]);
            std::vector<base::State *> written;
            written.reserve(n);
            written.push_back(states.front());
            for (std::size_t i = 1; i + 1 < n; ++i)
                written.push_back(si_->cloneState(best.getState(static_cast<unsigned int>(i))));
            written.push_back(states.back());
            states.swap(written);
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
                *stats = simplifier.getLastHvgStats();
            return changed;
        }
    }  // namespace geometric
}  // namespace ompl
