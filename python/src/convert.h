// The Python module's shared pieces: hvg.Grid's C++ side, numpy arguments checked into hvg's
// types, hvg's results turned into numpy arrays and dicts. See docs/python.md.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <shared_mutex>
#include <vector>

#include "hvg/domain/grid.h"
#include "hvg/geometry/point.h"
#include "hvg/post/post_processor.h"
#include "hvg/search/grid_search.h"
#include "hvg/util/error.h"

namespace hvg::python {

namespace py = pybind11;

/// A numpy argument of the wrong shape, type or values (hvg.ArrayError).
class ArrayError : public Error {
 public:
  using Error::Error;
};

/// The world frame of a ROS map: the lattice point (x, y) is the world point
/// (originX + x * resolution, originY + y * resolution), in metres.
struct Frame {
  double originX = 0.0;     ///< metres
  double originY = 0.0;     ///< metres
  double resolution = 1.0;  ///< metres per cell
};

/// hvg.Grid: the grid, its world frame (ROS maps), and a lock that the searches, post-processors
/// and batches share while they read it (with the GIL released) and an edit takes alone.
struct PyGrid {
  Grid grid;                   ///< the occupancy
  std::optional<Frame> frame;  ///< set for maps read from a map.yaml
  mutable std::shared_mutex mutex;
};
using GridPtr = std::shared_ptr<PyGrid>;

/// A path argument: an (N, 2) array-like of finite numbers, N >= 1. Throws ArrayError naming
/// `what` otherwise.
Path toPath(const py::handle& obj, const char* what);
/// A lattice point argument: two integers (or integral numbers) in int32 range. Throws ArrayError.
Vertex toVertex(const py::handle& obj, const char* what);
/// An (N, 2) array-like of lattice points. Throws ArrayError.
std::vector<Vertex> toVertices(const py::handle& obj, const char* what);

/// An (N, 2) float64 array of the path's points.
py::array_t<double> pathArray(const Path& path);
/// The same for lattice points.
py::array_t<double> pathArray(const LatticePath& path);
/// The search's result as the keyword arguments of hvg.SearchResult.
py::dict searchDict(const SearchResult& r, double micros);
/// The post-processor's result as the keyword arguments of hvg.PostResult.
py::dict postDict(const PostResult& r);

}  // namespace hvg::python
