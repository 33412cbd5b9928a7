/* hvg OMPL plugin, private: the steps HVGPathSimplifier and GridHVG share. */
#include "GridSupport.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <utility>

#include "hvg_ompl/GridValidityChecker.h"

namespace ompl
{
    namespace base
    {
        namespace gridsupport
        {
            namespace
            {
                // Linear interpolation, by x-y arc length, of the coordinates beyond x and y of the
                // states strictly between the first and the last (RealVectorStateSpace(n > 2) only).
                void interpolateOtherCoordinates(const StateSpace *space, geometric::PathGeometric &path)
                {
                    if (space->getType() != STATE_SPACE_REAL_VECTOR || space->getDimension() <= 2 ||
                        path.getStateCount() < 3)
                        return;
                    std::vector<State *> &states = path.getStates();
                    const std::size_t n = states.size();
                    std::vector<double> along(n, 0.0);
                    for (std::size_t i = 1; i < n; ++i)
                    {
                        const auto *a = states[i - 1]->as<RealVectorStateSpace::StateType>();
                        const auto *b = states[i]->as<RealVectorStateSpace::StateType>();
                        along[i] = along[i - 1] + std::hypot(b->values[0] - a->values[0], b->values[1] - a->values[1]);
                    }
                    const auto *first = states.front()->as<RealVectorStateSpace::StateType>();
                    const auto *last = states.back()->as<RealVectorStateSpace::StateType>();
                    for (std::size_t i = 1; i + 1 < n; ++i)
                    {
                        const double f = along.back() > 0.0 ? along[i] / along.back()
                                                            : static_cast<double>(i) / static_cast<double>(n - 1);
                        auto *s = states[i]->as<RealVectorStateSpace::StateType>();
                        for (unsigned k = 2; k < space->getDimension(); ++k)
                            s->values[k] = first->values[k] + f * (last->values[k] - first->values[k]);
                    }
                }

                hvg::HvgOptions engineOptions(unsigned threads, bool validateInput)
                {
                    checkThreads("hvg::ompl engine", threads);
                    hvg::HvgOptions options;
                    options.threads = threads;
                    options.validateInput = validateInput;
                    return options;
                }
            }  // namespace

            bool threadsInRange(unsigned long threads)
            {
                return threads <= GridMap::MAX_THREADS;
            }

            std::string threadRange()
            {
                return "0 (one per hardware thread) to " + std::to_string(GridMap::MAX_THREADS);
            }

            void checkThreads(const std::string &caller, unsigned long threads)
            {
                if (!threadsInRange(threads))
                    throw Exception(caller + ": " + std::to_string(threads) + " threads requested; the range is " +
                                    threadRange());
            }

            GridMapPtr findMap(const GridMapPtr &given, const SpaceInformation &si)
            {
                if (given)
                    return given;
                auto checker = std::dynamic_pointer_cast<GridValidityChecker>(si.getStateValidityChecker());
                return checker ? checker->getGridMap() : nullptr;
            }

            hvg::PathCheck writeCellPath(const GridMap &map, const SpaceInformation &si, geometric::PathGeometric &path,
                                         const std::vector<hvg::Point> &cells, std::vector<State *> &removed)
            {
                if (path.getStateCount() < 2 || cells.size() < 2)
                    throw Exception("GridMap::writeCellPath: the path and the cell path need two points or more");
                const StateSpace *space = si.getStateSpace().get();
                std::vector<State *> &states = path.getStates();
                std::vector<State *> written;
                written.reserve(cells.size());
                written.push_back(states.front());
                for (std::size_t i = 1; i + 1 < cells.size(); ++i)
                {
                    State *s = si.allocState();
                    si.copyState(s, states.front());  // defined coordinates beyond x and y, and yaw
                    map.setCellPoint(space, s, cells[i]);
                    written.push_back(s);
                }
                written.push_back(states.back());

                std::vector<State *> old;
                old.swap(states);
                states = written;
                interpolateOtherCoordinates(space, path);
                map.assignYaw(space, path);
                hvg::PathCheck check = hvg::validatePath(map.getGrid(), map.cellPath(path));
                if (!check.valid())
                {
                    for (std::size_t i = 1; i + 1 < written.size(); ++i)
                        si.freeState(written[i]);
                    states.swap(old);
                    return check;
                }
                removed.insert(removed.end(), old.begin() + 1, old.end() - 1);
                return check;
            }

            std::unique_ptr<hvg::HvgEngine> makeEngine(unsigned threads, bool validateInput)
            {
                return std::make_unique<hvg::HvgEngine>(engineOptions(threads, validateInput));
            }

            std::unique_ptr<hvg::HvgPlus> makeHvgPlus(unsigned threads, bool validateInput)
            {
                return std::make_unique<hvg::HvgPlus>(engineOptions(threads, validateInput));
            }

            void Engines::setThreads(const std::string &caller, unsigned count)
            {
                checkThreads(caller, count);
                if (count != threads)
                {
                    engine.reset();
                    plus.reset();
                }
                threads = count;
            }

            hvg::PostResult Engines::run(const hvg::Grid &grid, const hvg::Path &path, const hvg::StopCondition &stop,
                                         bool usePlus)
            {
                std::unique_ptr<hvg::PostProcessor> &post = usePlus ? plus : engine;
                if (!post)
                {
                    hvg::PostOptions options;
                    options.hvg = engineOptions(threads, validateInput);
                    post = hvg::makePostProcessor(usePlus ? "hvgplus" : "hvg", options);
                }
                return post->run(grid, path, stop);
            }

            void deleteEngines(Engines *engines)
            {
                delete engines;
            }

            hvg::StopCondition stopWhen(const PlannerTerminationCondition &ptc)
            {
                return hvg::StopCondition([&ptc] { return ptc(); });
            }
        }  // namespace gridsupport
    }      // namespace base
}  // namespace ompl
