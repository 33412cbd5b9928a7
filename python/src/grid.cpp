// hvg.Grid: from numpy arrays and map files, its cells as numpy, edits, inflation, pickling.
#include <pybind11/stl.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <utility>

#include "convert.h"
#include "hvg/domain/inflate.h"
#include "hvg/io/image.h"
#include "hvg/io/ros_map.h"
#include "module.h"

namespace hvg::python {

namespace {

// A 2-D bool or integer array as blocked cells (nonzero = blocked), row 0 = y 0.
GridPtr gridFromArray(const py::handle& obj) {
  const py::object numpy = py::module_::import("numpy");
  py::array a = numpy.attr("asarray")(obj);
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u')
    throw ArrayError(
        "hvg.Grid: expected a 2-D bool or integer array (nonzero = blocked), got "
        "dtype " +
        py::str(a.dtype()).cast<std::string>());
  if (a.ndim() != 2)
    throw ArrayError("hvg.Grid: expected a 2-D array (rows = y, columns = x), got " +
                     std::to_string(a.ndim()) + " dimensions");
  if (kind != 'b') a = numpy.attr("not_equal")(a, 0);  // wider integers: not a cast to uint8
  const auto cells = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto height = static_cast<int>(cells.shape(0));
  const auto width = static_cast<int>(cells.shape(1));
  std::vector<uint8_t> blocked(cells.data(), cells.data() + cells.size());
  auto g = std::make_shared<PyGrid>();
  g->grid = Grid(width, height, blocked);
  return g;
}

GridPtr gridFromFile(const std::string& path, int threshold, bool invert, bool unknownIsFree) {
  auto g = std::make_shared<PyGrid>();
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    RosMapOptions ros;
    ros.unknownIsFree = unknownIsFree;
    RosMapInfo info;
    g->grid = readRosMap(path, ros, &info);
    g->frame = Frame{info.originX, info.originY, info.resolution};
    return g;
  }
  ImageOptions image;
  image.threshold = threshold;
  image.darkIsBlocked = !invert;
  g->grid = readMap(path, image);
  return g;
}

py::array_t<bool> blockedArray(const PyGrid& g) {
  const std::shared_lock<std::shared_mutex> lock(g.mutex);
  const Grid& grid = g.grid;
  py::array_t<bool> a(
      {static_cast<py::ssize_t>(grid.height()), static_cast<py::ssize_t>(grid.width())});
  bool* p = a.mutable_data();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) *p++ = grid.blocked(x, y);
  return a;
}

// Pickle state: width, height, the cells as bits (row-major, 8 a byte), the frame or None.
py::tuple gridState(const PyGrid& g) {
  const std::shared_lock<std::shared_mutex> lock(g.mutex);
  const Grid& grid = g.grid;
  const size_t cells = static_cast<size_t>(grid.width()) * static_cast<size_t>(grid.height());
  std::string bits((cells + 7) / 8, '\0');
  size_t i = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x, ++i)
      if (grid.blocked(x, y)) bits[i >> 3] = static_cast<char>(bits[i >> 3] | (1 << (i & 7)));
  py::object frame = py::none();
  if (g.frame) frame = py::make_tuple(g.frame->originX, g.frame->originY, g.frame->resolution);
  return py::make_tuple(grid.width(), grid.height(), py::bytes(bits), frame);
}

GridPtr gridFromState(const py::tuple& t) {
  if (t.size() != 4) throw Error("hvg.Grid: bad pickle state");
  const int width = t[0].cast<int>();
  const int height = t[1].cast<int>();
  const std::string bits = t[2].cast<std::string>();
  auto g = std::make_shared<PyGrid>();
  const size_t cells = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (bits.size() != (cells + 7) / 8) throw Error("hvg.Grid: bad pickle state (cell bits)");
  std::vector<uint8_t> blocked(cells);
  for (size_t i = 0; i < cells; ++i) blocked[i] = (bits[i >> 3] >> (i & 7)) & 1;
  g->grid = Grid(width, height, blocked);
  if (!t[3].is_none()) {
    const auto f = t[3].cast<py::tuple>();
    g->frame = Frame{f[0].cast<double>(), f[1].cast<double>(), f[2].cast<double>()};
  }
  return g;
}

const Frame& requireFrame(const PyGrid& g) {
  if (!g.frame)
    throw Error(
        "hvg.Grid: this grid has no world frame (only maps read from a ROS map.yaml have one)");
  return *g.frame;
}

py::array_t<double> toWorld(const PyGrid& g, const py::handle& points) {
  const Frame& f = requireFrame(g);
  Path p = toPath(points, "points");
  for (Point& q : p) q = {f.originX + q.x * f.resolution, f.originY + q.y * f.resolution};
  return pathArray(p);
}

py::array_t<double> fromWorld(const PyGrid& g, const py::handle& points) {
  const Frame& f = requireFrame(g);
  Path p = toPath(points, "points");
  for (Point& q : p) q = {(q.x - f.originX) / f.resolution, (q.y - f.originY) / f.resolution};
  return pathArray(p);
}

// An edit of g, once no search, post-processor or batch reads it (waiting without the GIL).
template <class Edit>
void edit(PyGrid& g, Edit e) {
  const py::gil_scoped_release release;
  const std::unique_lock<std::shared_mutex> lock(g.mutex);
  e(g.grid);
}

void setCell(PyGrid& g, int x, int y, bool value) {
  edit(g, [&](Grid& grid) { grid.setBlocked(x, y, value); });
}

void setCells(PyGrid& g, int x0, int y0, int x1, int y1, bool value) {
  edit(g, [&](Grid& grid) { grid.setBlockedRect(x0, y0, x1, y1, value); });
}

}  // namespace

void bindGrid(py::module_& m) {
  py::class_<Frame>(m, "Frame",
                    "The world frame of a ROS map: lattice point (x, y) is the world "
                    "point (origin_x + x * resolution, origin_y + y * resolution).")
      .def_readonly("origin_x", &Frame::originX, "metres")
      .def_readonly("origin_y", &Frame::originY, "metres")
      .def_readonly("resolution", &Frame::resolution, "metres per cell")
      .def("__repr__", [](const Frame& f) {
        return "hvg.Frame(origin_x=" + std::to_string(f.originX) +
               ", origin_y=" + std::to_string(f.originY) +
               ", resolution=" + std::to_string(f.resolution) + ")";
      });

  py::class_<PyGrid, GridPtr>(
      m, "Grid",
      "An occupancy grid: cell (x, y) is the square [x, x+1] x [y, y+1]; paths run between "
      "lattice points (cell corners, 0..width, 0..height). As numpy arrays, blocked[y, x]: row 0 "
      "is y = 0, the top of an image drawn with matplotlib's imshow (y grows downwards). Picklable "
      "(the cells as bits). Reading it is safe from several threads; set_blocked waits for the "
      "readers.")
      .def(py::init(&gridFromArray), py::arg("blocked"),
           "A grid from a 2-D bool or integer array: blocked[y, x] nonzero blocks cell (x, y).")
      .def(py::init([](int width, int height) {
             auto g = std::make_shared<PyGrid>();
             g->grid = Grid(width, height);
             return g;
           }),
           py::arg("width"), py::arg("height"), "A width x height grid, every cell free.")
      .def_static("from_file", &gridFromFile, py::arg("path"), py::arg("threshold") = 128,
                  py::arg("invert") = false, py::arg("unknown_is_free") = false,
                  "Reads a MovingAI .map, a ROS map.yaml (with its frame; unknown cells blocked "
                  "unless unknown_is_free) or a PNG/PGM/PPM image (pixels darker than threshold "
                  "are obstacles, or lighter ones with invert; image row 0 is y = 0).")
      .def_static(
          "from_rows",
          [](const std::vector<std::string>& rows) {
            auto g = std::make_shared<PyGrid>();
            g->grid = gridFromRows(rows);
            return g;
          },
          py::arg("rows"), "A grid from text rows, '@' blocked and '.' free; row 0 is y = 0.")
      .def_property_readonly(
          "width", [](const PyGrid& g) { return g.grid.width(); }, "cells per row")
      .def_property_readonly(
          "height", [](const PyGrid& g) { return g.grid.height(); }, "rows")
      .def_property_readonly(
          "shape", [](const PyGrid& g) { return py::make_tuple(g.grid.height(), g.grid.width()); },
          "(height, width), as blocked.shape")
      .def_property_readonly("blocked", &blockedArray,
                             "The cells as a new (height, width) bool array, blocked[y, x]; a copy "
                             "(the grid is bit-packed): edit the grid with set_blocked.")
      .def_property_readonly(
          "free_count",
          [](const PyGrid& g) {
            const std::shared_lock<std::shared_mutex> lock(g.mutex);
            return g.grid.freeCount();
          },
          "the number of free cells")
      .def_property_readonly(
          "frame", [](const PyGrid& g) { return g.frame; },
          "The world frame (hvg.Frame) of a map read from a map.yaml, else None.")
      .def(
          "is_blocked",
          [](const PyGrid& g, int x, int y) {
            const std::shared_lock<std::shared_mutex> lock(g.mutex);
            return g.grid.blocked(x, y);
          },
          py::arg("x"), py::arg("y"), "Cell (x, y) is blocked (cells outside the map are).")
      .def("set_blocked", &setCell, py::arg("x"), py::arg("y"), py::arg("blocked") = true,
           "Blocks (or frees) cell (x, y); hvg.Error outside the map.")
      .def(
          "set_blocked_rect", &setCells, py::arg("x0"), py::arg("y0"), py::arg("x1"), py::arg("y1"),
          py::arg("blocked") = true,
          "Blocks (or frees) the cells of [x0, x1] x [y0, y1], inclusive; hvg.Error unless inside.")
      .def(
          "inflated",
          [](const PyGrid& g, double radius) {
            auto out = std::make_shared<PyGrid>();
            {
              const py::gil_scoped_release release;
              const std::shared_lock<std::shared_mutex> lock(g.mutex);
              out->grid = inflateGrid(g.grid, radius);
            }
            out->frame = g.frame;
            return out;
          },
          py::arg("radius"),
          "A new grid for a disc robot of this radius in cells: a cell is blocked if it is closer "
          "than radius to an obstacle or to the map's edge (exact). Keeps the frame.")
      .def("to_world", &toWorld, py::arg("points"),
           "(N, 2) lattice coordinates to metres (the frame's).")
      .def("from_world", &fromWorld, py::arg("points"),
           "(N, 2) points in metres to lattice coordinates.")
      .def("__eq__",
           [](const PyGrid& a, const PyGrid& b) {
             return a.grid.width() == b.grid.width() && a.grid.height() == b.grid.height() &&
                    gridState(a).equal(gridState(b));
           })
      .def("__repr__",
           [](const PyGrid& g) {
             return "hvg.Grid(" + std::to_string(g.grid.width()) + " x " +
                    std::to_string(g.grid.height()) + ", " + std::to_string(g.grid.freeCount()) +
                    " free cells" + (g.frame ? ", with a frame" : "") + ")";
           })
      .def(py::pickle(&gridState, &gridFromState));
}

}  // namespace hvg::python
