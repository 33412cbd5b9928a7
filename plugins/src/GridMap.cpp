/* hvg OMPL plugin: GridMap. */
#include "hvg_ompl/GridMap.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "GridSupport.h"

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
            snapTolerance_ = frameTolerance(grid_.width(), grid_.height(), originX, originY, resolution);
            if (!(snapTolerance_ <= MAX_FRAME_TOLERANCE))
                throw Exception(
                    "GridMap: the frame is too far from the world origin for its resolution: at " +
                    ompl::toString(farthestCoordinate(grid_.width(), grid_.height(), originX, originY, resolution)) +
                    " m, doubles are " + ompl::toString(snapTolerance_) + " cells of " + ompl::toString(resolution) +
                    " m apart (at most " + ompl::toString(MAX_FRAME_TOLERANCE) +
                    " allowed); move the origin nearer to the map or use coarser cells");
        }

        double GridMap::farthestCoordinate(int width, int height, double originX, double originY, double resolution)
        {
            const double x1 = originX + width * resolution;
            const double y1 = originY + height * resolution;
            return std::max({std::fabs(originX), std::fabs(originY), std::fabs(x1), std::fabs(y1)});
        }

        double GridMap::frameTolerance(int width, int height, double originX, double originY, double resolution)
        {
            // The conversions' rounding, in cells: the spacing of doubles at the farthest world
            // coordinate, plus the division's relative error at the farthest cell coordinate.
            const double far = farthestCoordinate(width, height, originX, originY, resolution);
            const double spacing = std::nextafter(far, std::numeric_limits<double>::infinity()) - far;
            const double cells = std::max(width, height);
            const double rounding = spacing / resolution + cells * std::numeric_limits<double>::epsilon();
            return std::max(MIN_SNAP_TOLERANCE, 4.0 * rounding);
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

        namespace
        {
            // Probe motions inside the space's x-y bounds (a unit square if they are empty): from
            // the centre sideways, straight ahead turning nearly round, and backwards at an angle.
            struct Probe
            {
                double x0, y0, yaw0, x1, y1, yaw1;
            };

            std::vector<Probe> probes(const RealVectorBounds &bounds)
            {
                double cx = 0.0;
                double cy = 0.0;
                double h = 1.0;
                if (bounds.low.size() >= 2 && bounds.high.size() >= 2)
                {
                    const double w = bounds.high[0] - bounds.low[0];
                    const double d = bounds.high[1] - bounds.low[1];
                    if (std::isfinite(w) && std::isfinite(d) && w > 0.0 && d > 0.0)
                    {
                        cx = bounds.low[0] + w / 2;
                        cy = bounds.low[1] + d / 2;
                        h = std::min(w, d) / 4;
                    }
                }
                return {{cx, cy, 0.0, cx, cy + h, 0.0},
                        {cx, cy, 0.0, cx + h, cy, 3.0},
                        {cx, cy, 0.5, cx - h, cy + h / 2, 1.5}};
            }

            // "" if the space's own interpolate() follows the straight x-y segment and its
            // distance() is that of Base (the class whose interpolation is straight) on every probe,
            // else which of the two differs. Base::interpolate is called without virtual dispatch.
            template <class Base, class Set, class XY>
            std::string curvedMotions(const Base *space, const char *baseName, const RealVectorBounds &bounds, Set set,
                                      XY xy)
            {
                State *a = space->allocState();
                State *b = space->allocState();
                State *own = space->allocState();
                State *straight = space->allocState();
                std::string why;
                for (const Probe &p : probes(bounds))
                {
                    set(a, p.x0, p.y0, p.yaw0);
                    set(b, p.x1, p.y1, p.yaw1);
                    const double scale = std::hypot(p.x1 - p.x0, p.y1 - p.y0) + std::fabs(p.x0) + std::fabs(p.y0);
                    const double d = space->distance(a, b);
                    const double base = space->Base::distance(a, b);
                    if (!(std::fabs(d - base) <= 1e-9 * std::max(1.0, std::fabs(base))))
                        why = std::string("its distance() is not its base class ") + baseName + "'s";
                    for (const double t : {0.25, 0.5, 0.75})
                    {
                        space->interpolate(a, b, t, own);
                        space->Base::interpolate(a, b, t, straight);
                        const auto [ox, oy] = xy(own);
                        const auto [sx, sy] = xy(straight);
                        if (!(std::hypot(ox - sx, oy - sy) <= 1e-9 * scale))
                            why = "its interpolate() leaves the straight x-y segment between two states";
                    }
                }
                for (State *s : {a, b, own, straight})
                    space->freeState(s);
                return why;
            }
        }  // namespace

        std::string GridMap::whyUnsupported(const StateSpace *space)
        {
            if (space == nullptr)
                return "there is no state space";
            const std::string name = "state space '" + space->getName() + "'";
            std::string curved;
            if (const auto *se2 = dynamic_cast<const SE2StateSpace *>(space))
            {
                curved = curvedMotions<SE2StateSpace>(
                    se2, "SE2StateSpace", se2->getBounds(),
                    [](State *s, double x, double y, double yaw)
                    {
                        s->as<SE2StateSpace::StateType>()->setXY(x, y);
                        s->as<SE2StateSpace::StateType>()->setYaw(yaw);
                    },
                    [](const State *s)
                    {
                        const auto *q = s->as<SE2StateSpace::StateType>();
                        return std::pair<double, double>(q->getX(), q->getY());
                    });
            }
            else if (const auto *rv = dynamic_cast<const RealVectorStateSpace *>(space);
                     rv != nullptr && rv->getDimension() >= 2)
            {
                curved = curvedMotions<RealVectorStateSpace>(
                    rv, "RealVectorStateSpace", rv->getBounds(),
                    [rv](State *s, double x, double y, double)
                    {
                        auto *q = s->as<RealVectorStateSpace::StateType>();
                        for (unsigned k = 0; k < rv->getDimension(); ++k)
                            q->values[k] = 0.0;
                        q->values[0] = x;
                        q->values[1] = y;
                    },
                    [](const State *s)
                    {
                        const auto *q = s->as<RealVectorStateSpace::StateType>();
                        return std::pair<double, double>(q->values[0], q->values[1]);
                    });
            }
            else
                return name + " is neither RealVector (dimension >= 2) nor SE2";
            if (curved.empty())
                return "";
            return name + " is car-like: " + curved +
                   " (as Dubins and Reeds-Shepp spaces do). The grid's motion validator, hvg() and GridHVG "
                   "check and write straight segments, which such a robot cannot drive. Plan in an "
                   "SE2StateSpace or RealVectorStateSpace(2) for a holonomic robot (og::HVGPathSimplifier "
                   "tautens holonomic paths); a car needs its own steering: a GridValidityChecker with OMPL's "
                   "DubinsMotionValidator or ReedsSheppMotionValidator checks states along its curves";
        }

        bool GridMap::isSupportedSpace(const StateSpace *space)
        {
            return whyUnsupported(space).empty();
        }

        bool GridMap::readsPoints(const StateSpace *space)
        {
            if (dynamic_cast<const SE2StateSpace *>(space) != nullptr)
                return true;
            const auto *rv = dynamic_cast<const RealVectorStateSpace *>(space);
            return rv != nullptr && rv->getDimension() >= 2;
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

        // ---- Deprecated forwarders to the plugin's private support (GridSupport.h).

        hvg::PathCheck GridMap::writeCellPath(const SpaceInformation &si, geometric::PathGeometric &path,
                                              const std::vector<hvg::Point> &cells, std::vector<State *> &removed) const
        {
            return gridsupport::writeCellPath(*this, si, path, cells, removed);
        }

        GridMapPtr GridMap::find(const GridMapPtr &given, const SpaceInformation &si)
        {
            return gridsupport::findMap(given, si);
        }

        std::unique_ptr<hvg::HvgEngine> GridMap::makeEngine(unsigned threads, bool validateInput)
        {
            return gridsupport::makeEngine(threads, validateInput);
        }

        std::unique_ptr<hvg::HvgPlus> GridMap::makeHvgPlus(unsigned threads, bool validateInput)
        {
            return gridsupport::makeHvgPlus(threads, validateInput);
        }
    }  // namespace base
}  // namespace ompl
