/* hvg OMPL plugin: GridMap. */
#include "hvg_ompl/GridMap.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "hvg_ompl/GridValidityChecker.h"

namespace ompl
{
    namespace base
    {
        GridMap::GridMap(hvg::Grid grid, double originX, double originY, double resolution)
            : grid_(std::move(grid)), originX_(originX), originY_(originY), resolution_(resolution)
        {
            if (!std::isfinite(resolution) || resolution <= 0.0)
                throw Exception("GridMap: the resolution must be a positive finite number of metres per cell, got " +
                                std::to_string(resolution));
            if (!std::isfinite(originX) || !std::isfinite(originY))
                throw Exception("GridMap: the origin must be finite");
            if (grid_.empty())
                throw Exception("GridMap: the grid is empty");
        }

        void GridMap::setSnapTolerance(double tolerance)
        {
            if (!(tolerance >= 0.0 && tolerance < 0.5))
                throw Exception("GridMap: the snap tolerance must be in [0, 0.5) cells");
            snapTolerance_ = tolerance;
        }

        double GridMap::toCellCoordinate(double w, double origin) const
        {
            const double c = (w - origin) / resolution_;
            const double nearest = std::nearbyint(c);
            return std::fabs(c - nearest) <= snapTolerance_ ? nearest : c;
        }

        hvg::Point GridMap::toCell(double x, double y) const
        {
            return {toCellCoordinate(x, originX_), toCellCoordinate(y, originY_)};
        }

        double GridMap::toWorldCoordinate(double c, double origin) const
        {
            // Look, among the doubles next to origin + c * r, for one that maps back to exactly c
            // (the division is monotone, so a few steps towards c suffice when one exists).
            const double first = origin + c * resolution_;
            double w = first;
            for (int step = 0; step < 8; ++step)
            {
                const double back = toCellCoordinate(w, origin);
                if (back == c)
                    return w;
                w = std::nextafter(
                    w, back < c ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
            }
            return first;
        }

        void GridMap::toWorld(const hvg::Point &p, double &x, double &y) const
        {
            x = toWorldCoordinate(p.x, originX_);
            y = toWorldCoordinate(p.y, originY_);
        }

        bool GridMap::isSupportedSpace(const StateSpace *space)
        {
            if (space == nullptr)
                return false;
            if (space->getType() == STATE_SPACE_SE2)
                return true;
            return space->getType() == STATE_SPACE_REAL_VECTOR && space->getDimension() >= 2;
        }

        hvg::Point GridMap::cellPoint(const StateSpace *space, const State *state) const
        {
            if (space->getType() == STATE_SPACE_SE2)
            {
                const auto *s = state->as<SE2StateSpace::StateType>();
                return toCell(s->getX(), s->getY());
            }
            if (space->getType() == STATE_SPACE_REAL_VECTOR && space->getDimension() >= 2)
            {
                const auto *s = state->as<RealVectorStateSpace::StateType>();
                return toCell(s->values[0], s->values[1]);
            }
            throw Exception("GridMap: state space '" + space->getName() +
                            "' is neither RealVector (dimension >= 2) nor SE2");
        }

        void GridMap::setCellPoint(const StateSpace *space, State *state, const hvg::Point &p) const
        {
            double x = 0.0;
            double y = 0.0;
            toWorld(p, x, y);
            if (space->getType() == STATE_SPACE_SE2)
            {
                state->as<SE2StateSpace::StateType>()->setXY(x, y);
                return;
            }
            if (space->getType() == STATE_SPACE_REAL_VECTOR && space->getDimension() >= 2)
            {
                auto *s = state->as<RealVectorStateSpace::StateType>();
                s->values[0] = x;
                s->values[1] = y;
                return;
            }
            throw Exception("GridMap: state space '" + space->getName() +
                            "' is neither RealVector (dimension >= 2) nor SE2");
        }

        std::vector<hvg::Point> GridMap::cellPath(const geometric::PathGeometric &path) const
        {
            const StateSpace *space = path.getSpaceInformation()->getStateSpace().get();
            std::vector<hvg::Point> points;
            points.reserve(path.getStateCount());
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                points.push_back(cellPoint(space, path.getState(static_cast<unsigned int>(i))));
            return points;
        }

        double GridMap::planarLength(const geometric::PathGeometric &path) const
        {
            const std::vector<hvg::Point> points = cellPath(path);
            return hvg::pathLength(points) * resolution_;
        }

        StateSpacePtr GridMap::makeRealVectorStateSpace() const
        {
            auto space = std::make_shared<RealVectorStateSpace>(2);
            RealVectorBounds bounds(2);
            bounds.setLow(0, originX_);
            bounds.setHigh(0, originX_ + grid_.width() * resolution_);
            bounds.setLow(1, originY_);
            bounds.setHigh(1, originY_ + grid_.height() * resolution_);
            space->setBounds(bounds);
            return space;
        }

        StateSpacePtr GridMap::makeSE2StateSpace() const
        {
            auto space = std::make_shared<SE2StateSpace>();
            RealVectorBounds bounds(2);
            bounds.setLow(0, originX_);
            bounds.setHigh(0, originX_ + grid_.width() * resolution_);
            bounds.setLow(1, originY_);
            bounds.setHigh(1, originY_ + grid_.height() * resolution_);
            space->setBounds(bounds);
            return space;
        }

        void GridMap::assignYaw(const StateSpace *space, geometric::PathGeometric &path) const
        {
            if (space->getType() != STATE_SPACE_SE2 || path.getStateCount() < 3)
                return;
            std::vector<State *> &states = path.getStates();
            const std::size_t n = states.size();
            if (yawMode_ == YAW_ALONG_SEGMENT)
            {
                for (std::size_t i = 1; i + 1 < n; ++i)
                {
                    auto *s = states[i]->as<SE2StateSpace::StateType>();
                    const auto *t = states[i + 1]->as<SE2StateSpace::StateType>();
                    const double dx = t->getX() - s->getX();
                    const double dy = t->getY() - s->getY();
                    if (dx != 0.0 || dy != 0.0)
                        s->setYaw(std::atan2(dy, dx));
                    else
                        s->setYaw(states[i - 1]->as<SE2StateSpace::StateType>()->getYaw());
                }
                return;
            }
            // Arc-length interpolation of the yaw between the ends, the shorter way round.
            const double yaw0 = states.front()->as<SE2StateSpace::StateType>()->getYaw();
            const double yaw1 = states.back()->as<SE2StateSpace::StateType>()->getYaw();
            const double turn = std::remainder(yaw1 - yaw0, 2.0 * M_PI);
            std::vector<double> along(n, 0.0);
            for (std::size_t i = 1; i < n; ++i)
            {
                const auto *a = states[i - 1]->as<SE2StateSpace::StateType>();
                const auto *b = states[i]->as<SE2StateSpace::StateType>();
                along[i] = along[i - 1] + std::hypot(b->getX() - a->getX(), b->getY() - a->getY());
            }
            const double total = along.back();
            for (std::size_t i = 1; i + 1 < n; ++i)
            {
                const double f = total > 0.0 ? along[i] / total : static_cast<double>(i) / static_cast<double>(n - 1);
                states[i]->as<SE2StateSpace::StateType>()->setYaw(std::remainder(yaw0 + f * turn, 2.0 * M_PI));
            }
        }

        // ---- Robot maps: ROS map files, maps that change, inflation for a disc robot.

        GridMapPtr GridMap::fromRosMap(const std::string &yamlPath, const hvg::RosMapOptions &options,
                                       hvg::RosMapInfo *info)
        {
            hvg::RosMapInfo read;
            hvg::Grid grid = hvg::readRosMap(yamlPath, options, &read);
            if (info != nullptr)
                *info = read;
            return std::make_shared<GridMap>(std::move(grid), read.originX, read.originY, read.resolution);
        }

        GridMapPtr GridMap::fromImage(const std::string &path, hvg::ImageRowOrder rowOrder, double originX,
                                      double originY, double resolution, hvg::ImageOptions options)
        {
            options.rowOrder = rowOrder;
            return std::make_shared<GridMap>(hvg::readImageMap(path, options), originX, originY, resolution);
        }

        void GridMap::setBlocked(int x, int y, bool value)
        {
            grid_.setBlocked(x, y, value);
        }

        void GridMap::setBlockedRect(int x0, int y0, int x1, int y1, bool value)
        {
            grid_.setBlockedRect(x0, y0, x1, y1, value);
        }

        std::size_t GridMap::setBlockedWorldRect(double x0, double y0, double x1, double y1, bool value)
        {
            if (!(x0 <= x1 && y0 <= y1))
                throw Exception("GridMap: setBlockedWorldRect needs x0 <= x1 and y0 <= y1 (finite)");
            const hvg::Point lo = toCell(x0, y0);
            const hvg::Point hi = toCell(x1, y1);
            // The open square (i, i + 1) meets [lo, hi] iff floor(lo) <= i <= ceil(hi) - 1.
            const auto clampCell = [](double c, int size)
            { return static_cast<int>(std::max(-1.0, std::min(static_cast<double>(size), c))); };
            const int cx0 = std::max(0, clampCell(std::floor(lo.x), grid_.width()));
            const int cy0 = std::max(0, clampCell(std::floor(lo.y), grid_.height()));
            const int cx1 = std::min(grid_.width() - 1, clampCell(std::ceil(hi.x) - 1.0, grid_.width()));
            const int cy1 = std::min(grid_.height() - 1, clampCell(std::ceil(hi.y) - 1.0, grid_.height()));
            if (cx0 > cx1 || cy0 > cy1)
                return 0;
            grid_.setBlockedRect(cx0, cy0, cx1, cy1, value);
            return static_cast<std::size_t>(cx1 - cx0 + 1) * static_cast<std::size_t>(cy1 - cy0 + 1);
        }

        GridMapPtr GridMap::inflated(double radius, hvg::InflateBorder border) const
        {
            if (!std::isfinite(radius) || radius < 0.0)
                throw Exception("GridMap: the inflation radius must be a finite number >= 0 of metres, got " +
                                std::to_string(radius));
            auto map =
                std::make_shared<GridMap>(hvg::inflateGrid(grid_, hvg::radiusInCells(radius, resolution_), border),
                                          originX_, originY_, resolution_);
            map->snapTolerance_ = snapTolerance_;
            map->yawMode_ = yawMode_;
            return map;
        }

        // ---- Shared by HVGPathSimplifier and GridHVG: writing cell paths, map, engine ----

        void GridMap::interpolateOtherCoordinates(const StateSpace *space, geometric::PathGeometric &path) const
        {
            if (space->getType() != STATE_SPACE_REAL_VECTOR || space->getDimension() <= 2 || path.getStateCount() < 3)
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
                const double f =
                    along.back() > 0.0 ? along[i] / along.back() : static_cast<double>(i) / static_cast<double>(n - 1);
                auto *s = states[i]->as<RealVectorStateSpace::StateType>();
                for (unsigned k = 2; k < space->getDimension(); ++k)
                    s->values[k] = first->values[k] + f * (last->values[k] - first->values[k]);
            }
        }

        hvg::PathCheck GridMap::writeCellPath(const SpaceInformation &si, geometric::PathGeometric &path,
                                              const std::vector<hvg::Point> &cells, std::vector<State *> &removed) const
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
                setCellPoint(space, s, cells[i]);
                written.push_back(s);
            }
            written.push_back(states.back());

            std::vector<State *> old;
            old.swap(states);
            states = written;
            interpolateOtherCoordinates(space, path);
            assignYaw(space, path);
            hvg::PathCheck check = hvg::validatePath(grid_, cellPath(path));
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

        GridMapPtr GridMap::find(const GridMapPtr &given, const SpaceInformation &si)
        {
            if (given)
                return given;
            auto checker = std::dynamic_pointer_cast<GridValidityChecker>(si.getStateValidityChecker());
            return checker ? checker->getGridMap() : nullptr;
        }

        namespace
        {
            hvg::HvgOptions engineOptions(const char *caller, unsigned threads, bool validateInput)
            {
                if (threads > GridMap::MAX_THREADS)
                    throw Exception(std::string(caller) + ": " + std::to_string(threads) +
                                    " threads requested; the range is 0 (one per hardware thread) to " +
                                    std::to_string(GridMap::MAX_THREADS));
                hvg::HvgOptions options;
                options.threads = threads;
                options.validateInput = validateInput;
                return options;
            }
        }  // namespace

        std::unique_ptr<hvg::HvgEngine> GridMap::makeEngine(unsigned threads, bool validateInput)
        {
            return std::make_unique<hvg::HvgEngine>(engineOptions("GridMap::makeEngine", threads, validateInput));
        }

        std::unique_ptr<hvg::HvgPlus> GridMap::makeHvgPlus(unsigned threads, bool validateInput)
        {
            return std::make_unique<hvg::HvgPlus>(engineOptions("GridMap::makeHvgPlus", threads, validateInput));
        }
    }  // namespace base
}  // namespace ompl
