/* hvg OMPL plugin: the GridHVG planner. */
#include "hvg_ompl/GridHVG.h"

#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <utility>

#include "hvg/domain/line_of_sight.h"
#include "hvg/domain/path_validator.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"

#include "GridSupport.h"

namespace ompl
{
    namespace geometric
    {
        namespace
        {
            struct Candidate
            {
                hvg::Vertex vertex;
                bool pinch;
                double distance;
            };

            // The corners of the free cells whose closure holds p, each joined to p by a valid
            // segment (it lies in a free cell): p itself if it is one, then non-pinch corners, nearest first.
            std::vector<hvg::Vertex> latticeCandidates(const hvg::Grid &grid, const hvg::Point &p)
            {
                if (!grid.inFreeClosure(p))  // also rules out NaN and far-away points
                    return {};
                std::vector<int> xs{static_cast<int>(std::floor(p.x))};
                std::vector<int> ys{static_cast<int>(std::floor(p.y))};
                if (std::floor(p.x) == p.x)
                    xs.push_back(xs.front() - 1);
                if (std::floor(p.y) == p.y)
                    ys.push_back(ys.front() - 1);
                std::vector<Candidate> candidates;
                for (int cy : ys)
                    for (int cx : xs)
                    {
                        if (grid.blocked(cx, cy))
                            continue;
                        for (int dy = 0; dy <= 1; ++dy)
                            for (int dx = 0; dx <= 1; ++dx)
                            {
                                const hvg::Vertex v{cx + dx, cy + dy};
                                const bool seen = std::any_of(candidates.begin(), candidates.end(),
                                                              [&v](const Candidate &c) { return c.vertex == v; });
                                if (seen || !hvg::checkSegment(grid, p, hvg::toPoint(v)).valid())
                                    continue;
                                candidates.push_back({v, grid.isPinch(v.x, v.y), hvg::distance(p, hvg::toPoint(v))});
                            }
                    }
                std::stable_sort(candidates.begin(), candidates.end(),
                                 [](const Candidate &a, const Candidate &b)
                                 {
                                     if ((a.distance == 0.0) != (b.distance == 0.0))
                                         return a.distance == 0.0;  // p on the lattice is its own vertex
                                     if (a.pinch != b.pinch)
                                         return !a.pinch;
                                     if (a.distance != b.distance)
                                         return a.distance < b.distance;
                                     return a.vertex < b.vertex;
                                 });
                std::vector<hvg::Vertex> vertices;
                vertices.reserve(candidates.size());
                for (const Candidate &c : candidates)
                    vertices.push_back(c.vertex);
                return vertices;
            }

            // start, the search's lattice path, goal (without repeating a lattice end).
            hvg::Path joinPath(const hvg::Point &start, const hvg::LatticePath &lattice, const hvg::Point &goal)
            {
                hvg::Path path;
                path.reserve(lattice.size() + 2);
                path.push_back(start);
                for (const hvg::Vertex &v : lattice)
                {
                    const hvg::Point q = hvg::toPoint(v);
                    if (q != path.back())
                        path.push_back(q);
                }
                if (goal != path.back() || path.size() == 1)
                    path.push_back(goal);
                return path;
            }

            std::string joinNames(const std::vector<std::string> &names, const char *separator = ",")
            {
                std::string out;
                for (const std::string &n : names)
                    out += (out.empty() ? "" : separator) + n;
                return out;
            }

            // A planner parameter whose setValue() checks the text and returns false, with an
            // OMPL_WARN naming the value and the allowed range, instead of throwing or wrapping
            // (OMPL's SpecificParam reads "-1" as 4294967295 for an unsigned).
            class CheckedParam : public base::GenericParam
            {
            public:
                using Setter = std::function<bool(const std::string &)>;  // false: bad value
                using Getter = std::function<std::string()>;

                CheckedParam(const std::string &name, Setter setter, Getter getter, const std::string &range,
                             std::string allowed)
                    : GenericParam(name),
                      setter_(std::move(setter)),
                      getter_(std::move(getter)),
                      allowed_(std::move(allowed))
                {
                    setRangeSuggestion(range);
                }

                bool setValue(const std::string &value) override
                {
                    if (setter_(value))
                        return true;
                    OMPL_WARN("GridHVG: parameter '%s': '%s' is not allowed (%s); the value stays '%s'", name_.c_str(),
                              value.c_str(), allowed_.c_str(), getter_().c_str());
                    return false;
                }

                std::string getValue() const override
                {
                    return getter_();
                }

            private:
                Setter setter_;
                Getter getter_;
                std::string allowed_;
            };

            // The whole text is a decimal number (no sign for unsigned values).
            bool parseDouble(const std::string &text, double &value)
            {
                if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
                    return false;
                char *end = nullptr;
                errno = 0;
                value = std::strtod(text.c_str(), &end);
                return errno == 0 && end == text.c_str() + text.size();
            }

            bool parseUnsigned(const std::string &text, unsigned long &value)
            {
                if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
                    return false;
                value = std::stoul(text);
                return true;
            }

            bool parseBool(const std::string &text, bool &value)
            {
                if (text == "1" || text == "true")
                    value = true;
                else if (text == "0" || text == "false")
                    value = false;
                else
                    return false;
                return true;
            }
        }  // namespace

        GridHVG::GridHVG(const base::SpaceInformationPtr &si, base::GridMapPtr map)
            : base::Planner(si, "GridHVG"),
              givenMap_(std::move(map)),
              engines_(std::make_shared<base::gridsupport::Engines>())
        {
            specs_.approximateSolutions = false;
            specs_.optimizingPaths = false;
            specs_.multithreaded = false;
            specs_.recognizedGoal = base::GOAL_SAMPLEABLE_REGION;

            const std::vector<std::string> names = hvg::searchNames();
            params().add(std::make_shared<CheckedParam>(
                "search",
                [this, names](const std::string &v)
                {
                    if (std::find(names.begin(), names.end(), v) == names.end())
                        return false;
                    setSearch(v);
                    return true;
                },
                [this] { return search_; }, joinNames(names), "one of " + joinNames(names, ", ")));
            params().add(std::make_shared<CheckedParam>(
                "weight",
                [this](const std::string &v)
                {
                    double w = 0.0;
                    if (!parseDouble(v, w) || !std::isfinite(w) || w < 1.0)
                        return false;
                    setWeight(w);
                    return true;
                },
                [this] { return ompl::toString(weight_); }, "1.:0.5:10.", "a finite number >= 1"));
            params().add(std::make_shared<CheckedParam>(
                "threads",
                [this](const std::string &v)
                {
                    unsigned long t = 0;
                    if (!parseUnsigned(v, t) || !base::gridsupport::threadsInRange(t))
                        return false;
                    setThreads(static_cast<unsigned>(t));
                    return true;
                },
                [this] { return std::to_string(threads_); }, "0:1:" + std::to_string(base::GridMap::MAX_THREADS),
                "an integer from " + base::gridsupport::threadRange()));
            params().add(std::make_shared<CheckedParam>(
                "post_process",
                [this](const std::string &v)
                {
                    bool b = false;
                    if (v == "hvgplus")
                        b = true;
                    else if (!parseBool(v, b))
                        return false;
                    setPostProcess(b);
                    setHvgPlus(v == "hvgplus");
                    return true;
                },
                [this] {
                    return std::string(!postProcess_ ? "0" : hvgPlus_ ? "hvgplus" : "1");
                },
                "0,1,hvgplus", "0, 1, false, true or hvgplus"));
        }

        GridHVG::~GridHVG()
        {
            freeSolution();
        }

        void GridHVG::setSearch(const std::string &search)
        {
            const std::vector<std::string> names = hvg::searchNames();
            if (std::find(names.begin(), names.end(), search) == names.end())
                throw Exception("GridHVG: unknown search '" + search + "'; valid: " + joinNames(names, ", "));
            if (search != search_)
                searcher_.reset();
            search_ = search;
        }

        void GridHVG::setWeight(double weight)
        {
            if (!(weight >= 1.0) || !std::isfinite(weight))
                throw Exception("GridHVG: the weight must be a finite number >= 1, got " + std::to_string(weight));
            if (weight != weight_)
                searcher_.reset();
            weight_ = weight;
        }

        void GridHVG::setThreads(unsigned threads)
        {
            engines_->setThreads("GridHVG", threads);
            threads_ = threads;
        }

        void GridHVG::freeSolution()
        {
            for (base::State *s : solution_)
                si_->freeState(s);
            solution_.clear();
        }

        void GridHVG::clear()
        {
            Planner::clear();
            freeSolution();
            lastGridLength_ = 0.0;
            lastStats_ = hvg::HvgStats();
            lastTautened_ = false;
            lastStoppedEarly_ = false;
        }

        void GridHVG::setup()
        {
            Planner::setup();
            const std::string why = base::GridMap::whyUnsupported(si_->getStateSpace().get());
            if (!why.empty())
                throw Exception("GridHVG: " + why);
            const base::GridMapPtr map = base::gridsupport::findMap(givenMap_, *si_);
            if (!map)
                throw Exception("GridHVG: no grid map: pass one to the constructor or use a GridValidityChecker");
            if (map != map_)
                searcher_.reset();  // solve() also rebuilds it when the grid is edited in place
            map_ = map;
        }

        base::PlannerStatus GridHVG::solve(const base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            freeSolution();
            lastTautened_ = false;
            lastStoppedEarly_ = false;
            lastStats_ = hvg::HvgStats();
            pis_.restart();
            const base::State *start = pis_.nextStart();
            if (start == nullptr)
            {
                OMPL_ERROR("%s: there is no valid start state", getName().c_str());
                return base::PlannerStatus::INVALID_START;
            }
            const base::State *goal = pis_.nextGoal(ptc);
            if (goal == nullptr)
            {
                OMPL_ERROR("%s: there is no valid goal state", getName().c_str());
                return base::PlannerStatus::INVALID_GOAL;
            }

            const base::StateSpace *space = si_->getStateSpace().get();
            const hvg::Grid &grid = map_->getGrid();
            const auto worldText = [&](const base::State *state)
            {
                const hvg::Point c = map_->cellPoint(space, state);
                double x = 0.0;
                double y = 0.0;
                map_->toWorld(c, x, y);
                return "(" + ompl::toString(x) + ", " + ompl::toString(y) + ") m in the world frame";
            };
            const hvg::Point s = map_->cellPoint(space, start);
            const hvg::Point g = map_->cellPoint(space, goal);
            const std::vector<hvg::Vertex> startVertices = latticeCandidates(grid, s);
            const std::vector<hvg::Vertex> goalVertices = latticeCandidates(grid, g);
            if (startVertices.empty())
            {
                OMPL_ERROR("%s: the start, at (%g, %g) in cell units (%s), touches no free cell of the grid",
                           getName().c_str(), s.x, s.y, worldText(start).c_str());
                return base::PlannerStatus::INVALID_START;
            }
            if (goalVertices.empty())
            {
                OMPL_ERROR("%s: the goal, at (%g, %g) in cell units (%s), touches no free cell of the grid",
                           getName().c_str(), g.x, g.y, worldText(goal).c_str());
                return base::PlannerStatus::INVALID_GOAL;
            }

            const hvg::StopCondition stop = base::gridsupport::stopWhen(ptc);
            hvg::Path gridPath;
            const base::PlannerStatus searched = searchGrid(s, g, startVertices, goalVertices, stop, gridPath);
            if (searched != base::PlannerStatus::EXACT_SOLUTION)
                return searched;
            lastGridLength_ = hvg::pathLength(gridPath) * map_->getResolution();
            const hvg::Path finalPath = postProcess(gridPath, stop);
            return addSolution(start, goal, gridPath, finalPath);
        }

        base::PlannerStatus GridHVG::searchGrid(const hvg::Point &s, const hvg::Point &g,
                                                const std::vector<hvg::Vertex> &starts,
                                                const std::vector<hvg::Vertex> &goals, const hvg::StopCondition &stop,
                                                hvg::Path &gridPath)
        {
            // All the corners of one free cell are mutually reachable, so the first candidates
            // decide whether a path exists; later ones only matter if joining at a pinch corner
            // bends the path from one wedge into the other. The search keeps tables sized and
            // derived from its grid: rebuilt when the map was edited in place
            // (hvg::Grid::revision()) or is another one.
            const hvg::Grid &grid = map_->getGrid();
            if (stop())
            {
                lastStoppedEarly_ = true;
                return base::PlannerStatus::TIMEOUT;
            }
            if (!searcher_ || searcherGrid_ != &grid || searcherRevision_ != grid.revision())
            {
                searcher_ = hvg::makeSearch(search_, grid, weight_);
                searcherGrid_ = &grid;
                searcherRevision_ = grid.revision();
            }
            for (const hvg::Vertex &sv : starts)
                for (const hvg::Vertex &gv : goals)
                {
                    hvg::SearchResult result;
                    try
                    {
                        result = searcher_->search(sv, gv, stop);
                    }
                    catch (const hvg::Error &e)
                    {
                        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
                        return base::PlannerStatus::ABORT;
                    }
                    if (result.stopped || stop())
                    {
                        lastStoppedEarly_ = true;
                        OMPL_INFORM("%s: out of time during the grid search (%s)", getName().c_str(), search_.c_str());
                        return base::PlannerStatus::TIMEOUT;
                    }
                    if (!result.found)
                    {
                        OMPL_INFORM("%s: the start and the goal are not connected on the grid", getName().c_str());
                        return base::PlannerStatus::ABORT;
                    }
                    hvg::Path candidate = joinPath(s, result.path, g);
                    if (hvg::validatePath(grid, candidate).valid())
                    {
                        gridPath = std::move(candidate);
                        lastStartVertex_ = sv;
                        lastGoalVertex_ = gv;
                        return base::PlannerStatus::EXACT_SOLUTION;
                    }
                }
            OMPL_ERROR("%s: no valid way to join the start and goal to the grid path", getName().c_str());
            return base::PlannerStatus::ABORT;
        }

        hvg::Path GridHVG::postProcess(const hvg::Path &gridPath, const hvg::StopCondition &stop)
        {
            if (!postProcess_)
                return gridPath;
            const char *method = hvgPlus_ ? "hvgplus" : "HVG";
            if (stop())
            {
                lastStoppedEarly_ = true;
                OMPL_INFORM("%s: out of time before %s; returning the grid path, not tautened", getName().c_str(),
                            method);
                return gridPath;
            }
            try
            {
                hvg::PostResult result = engines_->run(map_->getGrid(), gridPath, stop, hvgPlus_);
                lastStats_ = result.hvg;
                lastStats_.stopped = result.stopped;
                if (result.path.size() < 2)
                    return gridPath;
                lastStoppedEarly_ = result.stopped;
                lastTautened_ = !result.stopped;
                if (result.stopped)
                    OMPL_INFORM("%s: out of time during %s; returning %s: %g m (the grid path: %g m)",
                                getName().c_str(), method,
                                result.path == gridPath ? "the grid path, not tautened" : "its best path so far",
                                result.length * map_->getResolution(), lastGridLength_);
                return std::move(result.path);
            }
            catch (const hvg::Error &e)
            {
                OMPL_WARN("%s: %s failed, returning the grid path: %s", getName().c_str(), method, e.what());
            }
            return gridPath;
        }

        base::PlannerStatus GridHVG::addSolution(const base::State *start, const base::State *goal,
                                                 const hvg::Path &gridPath, const hvg::Path &finalPath)
        {
            // The solution, re-checked in the world frame (the ends are the exact start and goal).
            auto path = std::make_shared<PathGeometric>(si_, start, goal);
            std::vector<base::State *> removed;  // none: the path has no state between its ends yet
            hvg::PathCheck check = base::gridsupport::writeCellPath(*map_, *si_, *path, finalPath, removed);
            if (!check.valid() && finalPath != gridPath)
            {
                OMPL_WARN(
                    "%s: the tautened path is invalid in the world frame (%s; cell units); returning the "
                    "grid path",
                    getName().c_str(), check.message.c_str());
                lastTautened_ = false;
                check = base::gridsupport::writeCellPath(*map_, *si_, *path, gridPath, removed);
            }
            if (!check.valid())
            {
                OMPL_ERROR("%s: the grid path is invalid in the world frame: %s (cell units)", getName().c_str(),
                           check.message.c_str());
                return base::PlannerStatus::ABORT;
            }
            for (const base::State *state : path->getStates())
                solution_.push_back(si_->cloneState(state));
            // An exact solution in OMPL's sense (it reaches the goal state exactly) even when it is
            // the grid path; getLastTautened() and the planner data say whether it was tautened.
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return base::PlannerStatus::EXACT_SOLUTION;
        }

        void GridHVG::getPlannerData(base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            // Benchmark copies these into each run's record.
            data.properties["tautened BOOLEAN"] = lastTautened_ ? "1" : "0";
            data.properties["stopped early BOOLEAN"] = lastStoppedEarly_ ? "1" : "0";
            data.properties["grid path length REAL"] = ompl::toString(lastGridLength_);
            if (solution_.empty())
                return;
            data.addStartVertex(base::PlannerDataVertex(solution_.front()));
            for (std::size_t i = 1; i < solution_.size(); ++i)
            {
                const base::PlannerDataVertex from(solution_[i - 1]);
                const base::PlannerDataVertex to(solution_[i]);
                if (i + 1 == solution_.size())
                    data.addGoalVertex(to);
                data.addEdge(from, to);
            }
        }
    }  // namespace geometric
}  // namespace ompl
