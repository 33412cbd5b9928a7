#include "convert.h"

#include <cmath>
#include <limits>
#include <string>

namespace hvg::python {

namespace {

// obj as a C-contiguous float64 array (a copy when it is transposed, sliced or another dtype).
py::array_t<double, py::array::c_style> asDoubles(const py::handle& obj, const char* what) {
  const py::object numpy = py::module_::import("numpy");
  py::array any;
  try {
    any = numpy.attr("asarray")(obj);
  } catch (const py::error_already_set&) {
    throw ArrayError(std::string(what) + ": expected an array of numbers");
  }
  const char kind = any.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
    throw ArrayError(std::string(what) + ": expected numbers, got an array of dtype " +
                     py::str(any.dtype()).cast<std::string>());
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(any);
}

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The (N, 2) array of obj, checked: finite values.
py::array_t<double, py::array::c_style> pointsArray(const py::handle& obj, const char* what) {
  py::array_t<double, py::array::c_style> a = asDoubles(obj, what);
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw ArrayError(std::string(what) + ": expected an (N, 2) array of x, y points, got shape " +
                     shapeText(a));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i]))
      throw ArrayError(std::string(what) + ": point " + std::to_string(i / 2) + " is not finite (" +
                       std::to_string(p[i]) + ")");
  return a;
}

int latticeCoordinate(double v, const char* what, py::ssize_t index) {
  if (v != std::floor(v) || v < std::numeric_limits<int32_t>::min() ||
      v > std::numeric_limits<int32_t>::max())
    throw ArrayError(std::string(what) + (index >= 0 ? " " + std::to_string(index) : "") +
                     ": expected a lattice point (two integers), got a coordinate " +
                     std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace

Path toPath(const py::handle& obj, const char* what) {
  const auto a = pointsArray(obj, what);
  Path path;
  path.reserve(static_cast<size_t>(a.shape(0)));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) path.push_back({p[2 * i], p[2 * i + 1]});
  return path;
}

Vertex toVertex(const py::handle& obj, const char* what) {
  const auto a = asDoubles(obj, what);
  if (a.ndim() != 1 || a.shape(0) != 2)
    throw ArrayError(std::string(what) + ": expected a lattice point (x, y), got shape " +
                     shapeText(a));
  return {latticeCoordinate(a.data()[0], what, -1), latticeCoordinate(a.data()[1], what, -1)};
}

std::vector<Vertex> toVertices(const py::handle& obj, const char* what) {
  const auto a = pointsArray(obj, what);
  std::vector<Vertex> out;
  out.reserve(static_cast<size_t>(a.shape(0)));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out.push_back({latticeCoordinate(p[2 * i], what, i), latticeCoordinate(p[2 * i + 1], what, i)});
  return out;
}

py::array_t<double> pathArray(const Path& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  double* p = a.mutable_data();
  for (const Point& q : path) {
    *p++ = q.x;
    *p++ = q.y;
  }
  return a;
}

py::array_t<double> pathArray(const LatticePath& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  double* p = a.mutable_data();
  for (const Vertex& v : path) {
    *p++ = v.x;
    *p++ = v.y;
  }
  return a;
}

py::dict searchDict(const SearchResult& r, double micros) {
  py::dict d;
  d["found"] = r.found;
  d["path"] = pathArray(r.path);
  d["length"] = r.found ? r.length : std::numeric_limits<double>::quiet_NaN();
  d["expanded"] = r.expanded;
  d["generated"] = r.generated;
  d["line_of_sight_tests"] = r.lineOfSightTests;
  d["micros"] = micros;
  return d;
}

namespace {

py::dict hvgStatsDict(const HvgStats& s) {
  py::dict d;
  d["input_points"] = s.inputPoints;
  d["scan_origins"] = s.scanOrigins;
  d["path_corners"] = s.pathCorners;
  d["horizontal_corners"] = s.horizontalCorners;
  d["vertical_corners"] = s.verticalCorners;
  d["graph_vertices"] = s.graphVertices;
  d["edges_tested"] = s.edgesTested;
  d["edges_kept"] = s.edgesKept;
  d["edges_shadowed"] = s.edgesShadowed;
  d["edges_hidden"] = s.edgesHidden;
  d["expanded"] = s.expanded;
  d["candidates"] = s.candidates;
  d["table_micros"] = s.tableMicros;
  d["scans_from_tables"] = s.scansFromTables;
  d["scan_micros"] = s.scanMicros;
  d["graph_micros"] = s.graphMicros;
  d["search_micros"] = s.searchMicros;
  d["total_micros"] = s.totalMicros;
  d["returned_input"] = s.returnedInput;
  d["graph_length"] = s.graphLength;
  d["output_rejected"] = s.outputRejected;
  d["stopped"] = s.stopped;
  return d;
}

py::dict plusStatsDict(const HvgPlusStats& s) {
  py::dict d;
  d["hvg_length"] = s.hvgLength;
  d["corridor_length"] = s.corridorLength;
  d["corridor"] = s.corridor;
  d["corridor_cells"] = s.corridorCells;
  d["corridor_expanded"] = s.corridorExpanded;
  d["corridor_micros"] = s.corridorMicros;
  d["improved"] = s.improved;
  return d;
}

}  // namespace

py::dict postDict(const PostResult& r) {
  py::dict d;
  d["path"] = pathArray(r.path);
  d["length"] = r.length;
  d["input_length"] = r.inputLength;
  d["micros"] = r.micros;
  d["hvg"] = r.hasHvgStats ? py::object(hvgStatsDict(r.hvg)) : py::none();
  d["plus"] = r.hasPlusStats ? py::object(plusStatsDict(r.plus)) : py::none();
  return d;
}

}  // namespace hvg::python
