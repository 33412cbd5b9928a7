/* hvg OMPL plugin: an occupancy grid placed in the world frame of an OMPL state space. */
#ifndef HVG_OMPL_GRID_MAP_
#define HVG_OMPL_GRID_MAP_

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>

#include <memory>
#include <string>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/domain/inflate.h"
#include "hvg/domain/path_validator.h"
#include "hvg/engine/hvg.h"
#include "hvg/geometry/point.h"
#include "hvg/io/image.h"
#include "hvg/io/ros_map.h"
#include "hvg/post/hvg_plus.h"

namespace ompl
{
    namespace base
    {
        /// @cond IGNORE
        OMPL_CLASS_FORWARD(GridMap);
        /// @endcond

        /** \class ompl::base::GridMapPtr
            \brief A shared pointer wrapper for ompl::base::GridMap */

        /** \brief An hvg::Grid placed in the world frame of an OMPL state space.

            Cell (i, j) of the grid covers the world square
            [x0 + i r, x0 + (i + 1) r] x [y0 + j r, y0 + (j + 1) r], where (x0, y0) is the origin
            and r the resolution (metres per cell). Everything outside the map is blocked.

            States are read from a RealVectorStateSpace (its first two coordinates) or an
            SE2StateSpace (x and y; the yaw does not matter to the grid). All geometric decisions
            are taken in cell units with hvg's exact predicates. The only rounding is in the map
            from the world to cell units, relative to the origin: c = (w - x0) / r in double
            precision, then snapped to the nearest integer when it lies within getSnapTolerance()
            cells of it (by default frameTolerance(), which grows with the map's distance from the
            world origin, so that UTM-like frames work as well as frames at 0). Every class of the
            plugin reads states through toCell(), so they all see the same geometry. The snap
            makes lattice vertices (the corners that tautened paths wrap around) survive the
            round trip cell -> world -> cell exactly, whatever the resolution; without it, a corner
            written at 0.1 m resolution could come back 1e-15 cells inside its blocked cell. */
        class GridMap
        {
        public:
            /** \brief How the simplifier and the GridHVG planner set the yaw of the SE2 states
                they create. The first and last state of a path always keep their yaw. */
            enum YawMode
            {
                /** \brief Interpolate the yaw from the start's to the goal's by arc length. */
                YAW_INTERPOLATE,
                /** \brief Point each intermediate state along the segment that leaves it. */
                YAW_ALONG_SEGMENT
            };

            /** \brief A grid whose lower-left corner is at (originX, originY) in the world, with
                cells resolution metres wide. Throws ompl::Exception if resolution is not a
                positive finite number, an origin coordinate is not finite, or the frame is so far
                from the world origin that frameTolerance() exceeds MAX_FRAME_TOLERANCE (0.001 m
                cells beyond about 2e9 m, 0.05 m cells beyond about 7e10 m). */
            GridMap(hvg::Grid grid, double originX = 0.0, double originY = 0.0, double resolution = 1.0);

            /** \brief The occupancy grid (cell units). */
            const hvg::Grid &getGrid() const
            {
                return grid_;
            }

            /** \brief The world x of the grid's lower-left corner (metres). */
            double getOriginX() const
            {
                return originX_;
            }

            /** \brief The world y of the grid's lower-left corner (metres). */
            double getOriginY() const
            {
                return originY_;
            }

            /** \brief Metres per cell. */
            double getResolution() const
            {
                return resolution_;
            }

            /** \brief Cell coordinates within this distance of an integer are snapped to it. The
                default is frameTolerance() of the map's frame; 0 disables snapping. */
            double getSnapTolerance() const
            {
                return snapTolerance_;
            }

            /** \brief Throws ompl::Exception unless 0 <= tolerance < 0.5. */
            void setSnapTolerance(double tolerance);

            /** \brief The smallest default snap tolerance, in cells (frames near the world origin). */
            static constexpr double MIN_SNAP_TOLERANCE = 1e-9;

            /** \brief The largest frameTolerance() the constructor accepts, in cells: beyond it the
                world's doubles no longer resolve a thousandth of a cell. */
            static constexpr double MAX_FRAME_TOLERANCE = 1e-3;

            /** \brief The default snap tolerance of a width x height grid at (originX, originY) with
                \e resolution metres per cell: four times the rounding of the world <-> cell
                conversion, in cells (the spacing of doubles at the farthest coordinate of the map,
                divided by the resolution, plus the division's relative error, 2^-52, times the
                longer side in cells), and at least MIN_SNAP_TOLERANCE. 1e-9 near the origin;
                7.5e-8 at 5e6 m with 0.05 m cells; 7.5e-6 at 1e7 m with 0.001 m cells. */
            static double frameTolerance(int width, int height, double originX, double originY, double resolution);

            /** \brief The largest absolute world coordinate (metres) of a width x height grid's
                corners at (originX, originY) with \e resolution metres per cell. */
            static double farthestCoordinate(int width, int height, double originX, double originY, double resolution);

            /** \brief How new SE2 states get their yaw. */
            YawMode getYawMode() const
            {
                return yawMode_;
            }

            /** \brief Sets how new SE2 states get their yaw. */
            void setYawMode(YawMode mode)
            {
                yawMode_ = mode;
            }

            /** \brief A world point in cell units (see the class comment on snapping). */
            hvg::Point toCell(double x, double y) const;

            /** \brief A cell point in world coordinates (see the class comment on rounding). */
            void toWorld(const hvg::Point &p, double &x, double &y) const;

            /** \brief The point of a state of \e space, in cell units. Throws ompl::Exception if the
                space is neither RealVector (dimension >= 2) nor SE2. */
            hvg::Point cellPoint(const StateSpace *space, const State *state) const;

            /** \brief Sets the position of a state of \e space to the cell point \e p (the yaw of an
                SE2 state is left as it is). */
            void setCellPoint(const StateSpace *space, State *state, const hvg::Point &p) const;

            /** \brief The points of a path, in cell units. */
            std::vector<hvg::Point> cellPath(const geometric::PathGeometric &path) const;

            /** \brief The Euclidean length of a path in the world's x-y plane (metres). Unlike
                PathGeometric::length(), it ignores the yaw of SE2 states. */
            double planarLength(const geometric::PathGeometric &path) const;

            /** \brief True if every class of the plugin works on \e space: a RealVectorStateSpace
                (dimension >= 2) or an SE2StateSpace whose motions are the straight x-y segments
                between states (whyUnsupported() is empty). */
            static bool isSupportedSpace(const StateSpace *space);

            /** \brief "" if isSupportedSpace(space), else why not and what to use instead: the
                space is neither RealVector (dimension >= 2) nor SE2, or it is car-like (Dubins,
                Reeds-Shepp, or any subclass whose interpolate() leaves the straight x-y segment, or
                whose distance() is not its base class's, on probe motions inside its bounds). The
                classes that check or write motions throw ompl::Exception with this text. */
            static std::string whyUnsupported(const StateSpace *space);

            /** \brief True if this class reads x-y points from the states of \e space (RealVector of
                dimension >= 2, or any SE2StateSpace, car-like ones included): what
                GridValidityChecker needs, since a state's validity is its point's. */
            static bool readsPoints(const StateSpace *space);

            /** \brief A RealVectorStateSpace(2) whose bounds are the map's extent. */
            StateSpacePtr makeRealVectorStateSpace() const;

            /** \brief An SE2StateSpace whose x-y bounds are the map's extent. */
            StateSpacePtr makeSE2StateSpace() const;

            /** \brief Sets the yaw of the states of \e path (SE2 only; other spaces are left alone)
                following getYawMode(); the first and last state are not changed. */
            void assignYaw(const StateSpace *space, geometric::PathGeometric &path) const;

            // ---- Robot maps: ROS map files, maps that change, inflation for a disc robot
            // (docs/ompl.md, "Robot maps").

            /** \brief A map_server map: the YAML's image (relative to the YAML's folder), with the
                image's lower-left pixel as cell (0, 0) at the YAML's origin (y up) and its
                resolution. Throws hvg::ParseError (naming the file, line and key) for a bad file,
                including an origin yaw other than 0. Fills *info (the YAML's fields) if given. */
            static GridMapPtr fromRosMap(const std::string &yamlPath, const hvg::RosMapOptions &options = {},
                                         hvg::RosMapInfo *info = nullptr);

            /** \brief An image map placed at (originX, originY) with \e resolution metres per cell.
                \e rowOrder says which image row is y = 0, and has no default on purpose: a
                world map (y up) wants hvg::ImageRowOrder::kBottomRowIsY0, as ROS; readImageMap()'s
                default is the top row. options.rowOrder is ignored. */
            static GridMapPtr fromImage(const std::string &path, hvg::ImageRowOrder rowOrder, double originX,
                                        double originY, double resolution, hvg::ImageOptions options = {});

            /** \brief Blocks (\e value true) or frees cell (x, y) in place (hvg::Grid::setBlocked).
                Every class holding this map (validity checker, motion validator, simplifier,
                GridHVG) sees the edit at its next call. Not safe while a planner is running. */
            void setBlocked(int x, int y, bool value);

            /** \brief setBlocked on the cells [x0, x1] x [y0, y1] (inclusive, all in the map; else
                hvg::Error and no change). */
            void setBlockedRect(int x0, int y0, int x1, int y1, bool value);

            /** \brief Blocks or frees every cell whose open square meets the world rectangle
                [x0, x1] x [y0, y1] (metres, through toCell(); clipped to the map). Returns the number of cells in
                the clipped rectangle (0 if it misses the map). */
            std::size_t setBlockedWorldRect(double x0, double y0, double x1, double y1, bool value);

            /** \brief Counts the edits that changed a cell (hvg::Grid::revision()). */
            std::uint64_t getRevision() const
            {
                return grid_.revision();
            }

            /** \brief A new map, same origin and resolution, inflated for a disc robot of radius
                \e radius metres: hvg::inflateGrid with hvg::radiusInCells(radius, resolution) cells
                (the division, rounded up to an integer within 1e-9 cells below it). Every point of a free cell's
               closure is then at distance
                >= radius from every blocked cell of this map (and from the outside with
                hvg::InflateBorder::kOutsideIsObstacle). Throws ompl::Exception unless radius is
                finite and >= 0. */
            GridMapPtr inflated(double radius,
                                hvg::InflateBorder border = hvg::InflateBorder::kOutsideIsObstacle) const;

            /** \brief The largest thread count the plugin's classes accept (0 means one per hardware
                thread): GridHVG::setThreads(), HVGPathSimplifier::setThreads(). */
            static constexpr unsigned MAX_THREADS = 1024;

            // ---- Plumbing of HVGPathSimplifier and GridHVG, kept for programs written against
            // earlier versions; the plugin itself no longer calls these.

            /** \brief Writes the cell path \e cells into \e path, whose first and last state objects are
                kept (cells.front() and cells.back() must be their points), and re-checks it in the
                world frame: on failure \e path is left as it was and the failed check is returned,
                else the replaced states are appended to \e removed (docs/ompl.md, "HVGPathSimplifier").
                \deprecated Plumbing of HVGPathSimplifier and GridHVG; call HVGPathSimplifier::hvg(). */
            hvg::PathCheck writeCellPath(const SpaceInformation &si, geometric::PathGeometric &path,
                                         const std::vector<hvg::Point> &cells, std::vector<State *> &removed) const;

            /** \brief \e given if not null, else the map of the GridValidityChecker of \e si (null if
                it has none).
                \deprecated Plumbing; HVGPathSimplifier::getGridMap() says which map hvg() uses. */
            static GridMapPtr find(const GridMapPtr &given, const SpaceInformation &si);

            /** \brief An HVG engine with \e threads workers (0 = one per hardware thread); with
                \e validateInput false, the caller has validated the paths. Throws ompl::Exception if
                threads > MAX_THREADS.
                \deprecated Plumbing; construct an hvg::HvgEngine. */
            static std::unique_ptr<hvg::HvgEngine> makeEngine(unsigned threads, bool validateInput);

            /** \brief As makeEngine(), an hvg::HvgPlus (HVG, then ANYA) whose HVG engine has the
                same options. Throws ompl::Exception if threads > MAX_THREADS.
                \deprecated Plumbing; construct an hvg::HvgPlus. */
            static std::unique_ptr<hvg::HvgPlus> makeHvgPlus(unsigned threads, bool validateInput);

        private:
            double toWorldCoordinate(double c, double origin) const;
            double toCellCoordinate(double w, double origin) const;

            hvg::Grid grid_;
            double originX_;
            double originY_;
            double resolution_;
            double snapTolerance_{MIN_SNAP_TOLERANCE};
            YawMode yawMode_{YAW_INTERPOLATE};
        };
    }  // namespace base
}  // namespace ompl

#endif
