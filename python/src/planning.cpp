// Searches, post-processors, validation and batches for Python. Every long call releases the
// GIL; each object keeps its own C++ search or post-processor (one call at a time, guarded), and
// reads its grid under the grid's shared lock.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "convert.h"
#include "hvg/batch/plan_many.h"
#include "hvg/domain/path_validator.h"
#include "hvg/search/planners.h"
#include "module.h"

namespace hvg::python {

namespace {

using Clock = std::chrono::steady_clock;

/// hvg._Search: one search bound to one grid.
class PySearch {
 public:
  PySearch(GridPtr grid, const std::string& name, double weight)
      : grid_(std::move(grid)), name_(name) {
    const std::shared_lock<std::shared_mutex> lock(grid_->mutex);
    search_ = makeSearch(name, grid_->grid, weight);
  }
  py::dict search(const py::handle& start, const py::handle& goal) {
    const Vertex s = toVertex(start, "start");
    const Vertex g = toVertex(goal, "goal");
    SearchResult r;
    double micros = 0.0;
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> own(mutex_);
      const std::shared_lock<std::shared_mutex> reading(grid_->mutex);
      const auto t0 = Clock::now();
      r = search_->search(s, g);
      micros = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    }
    return searchDict(r, micros);
  }
  const std::string& name() const { return name_; }
  const GridPtr& grid() const { return grid_; }

 private:
  GridPtr grid_;
  std::string name_;
  std::unique_ptr<GridSearch> search_;
  std::mutex mutex_;
};

/// hvg._PostProcessor: one post-processor (an HVG engine keeps its threads), any grid.
class PyPost {
 public:
  PyPost(const std::string& name, const PostOptions& options)
      : post_(makePostProcessor(name, options)) {}
  py::dict run(const PyGrid& grid, const py::handle& path) {
    const Path input = toPath(path, "path");
    PostResult r;
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> own(mutex_);
      const std::shared_lock<std::shared_mutex> reading(grid.mutex);
      r = post_->run(grid.grid, input);
    }
    return postDict(r);
  }
  std::string name() const { return post_->name(); }

 private:
  std::unique_ptr<PostProcessor> post_;
  std::mutex mutex_;
};

PostOptions postOptions(unsigned threads, bool validateInput, int corridor) {
  PostOptions o;
  o.hvg.threads = threads;
  o.hvg.validateInput = validateInput;
  o.plus.corridor = corridor;
  return o;
}

py::tuple validate(const PyGrid& grid, const py::handle& path) {
  const Path p = toPath(path, "path");
  PathCheck c;
  {
    const py::gil_scoped_release release;
    const std::shared_lock<std::shared_mutex> reading(grid.mutex);
    c = validatePath(grid.grid, p);
  }
  return py::make_tuple(c.valid(), c.message);
}

// Ctrl-C during a batch: the calling thread looks at Python's signals every 50 ms (taking the
// GIL for it); once one raised, every worker stops before its next query.
struct Interrupt {
  std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> raised{false};
  std::mutex mutex;
  Clock::time_point last = Clock::now();  // guarded by mutex
  bool operator()() {
    if (raised) return true;
    if (std::this_thread::get_id() != caller) return false;
    const std::lock_guard<std::mutex> lock(mutex);
    if (Clock::now() - last < std::chrono::milliseconds(50)) return false;
    last = Clock::now();
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) raised = true;
    return raised;
  }
};

template <class T>
py::array_t<T> column(const std::vector<PlanResult>& rs, T (*field)(const PlanResult&)) {
  py::array_t<T> a(static_cast<py::ssize_t>(rs.size()));
  T* p = a.mutable_data();
  for (const PlanResult& r : rs) *p++ = field(r);
  return a;
}

// Paths as one (M, 2) array of points and N + 1 offsets: path i is points[offsets[i]:offsets[i+1]].
template <class PathOf>
std::pair<py::array_t<int64_t>, py::array_t<double>> packPaths(const std::vector<PlanResult>& rs,
                                                               PathOf pathOf) {
  py::array_t<int64_t> offsets(static_cast<py::ssize_t>(rs.size() + 1));
  int64_t* o = offsets.mutable_data();
  int64_t total = 0;
  *o++ = 0;
  for (const PlanResult& r : rs) *o++ = total += static_cast<int64_t>(pathOf(r).size());
  py::array_t<double> points({static_cast<py::ssize_t>(total), py::ssize_t{2}});
  double* p = points.mutable_data();
  for (const PlanResult& r : rs)
    for (const auto& q : pathOf(r)) {
      *p++ = q.x;
      *p++ = q.y;
    }
  return {offsets, points};
}

py::dict batchDict(const std::vector<PlanResult>& rs, bool gridPaths) {
  py::dict d;
  d["ok"] = column<bool>(rs, [](const PlanResult& r) { return r.ok; });
  d["found"] = column<bool>(rs, [](const PlanResult& r) { return r.search.found; });
  d["length"] = column<double>(rs, [](const PlanResult& r) {
    return r.search.found ? r.post.length : std::numeric_limits<double>::quiet_NaN();
  });
  d["grid_length"] = column<double>(rs, [](const PlanResult& r) {
    return r.search.found ? r.search.length : std::numeric_limits<double>::quiet_NaN();
  });
  d["search_micros"] = column<double>(rs, [](const PlanResult& r) { return r.searchMicros; });
  d["post_micros"] = column<double>(rs, [](const PlanResult& r) { return r.post.micros; });
  d["expanded"] = column<int64_t>(
      rs, [](const PlanResult& r) { return static_cast<int64_t>(r.search.expanded); });
  d["returned_input"] = column<bool>(
      rs, [](const PlanResult& r) { return r.post.hasHvgStats && r.post.hvg.returnedInput; });
  py::list errors;
  for (const PlanResult& r : rs) errors.append(r.error);
  d["errors"] = errors;
  const auto [offsets, points] =
      packPaths(rs, [](const PlanResult& r) -> const Path& { return r.post.path; });
  d["path_offsets"] = offsets;
  d["path_points"] = points;
  if (gridPaths) {
    const auto [go, gp] =
        packPaths(rs, [](const PlanResult& r) -> const LatticePath& { return r.search.path; });
    d["grid_path_offsets"] = go;
    d["grid_path_points"] = gp;
  }
  return d;
}

py::dict planMany(const PyGrid& grid, const py::handle& starts, const py::handle& goals,
                  const std::string& planner, const std::string& post, double weight, unsigned jobs,
                  unsigned threads, bool gridPaths) {
  const std::vector<Vertex> s = toVertices(starts, "starts");
  const std::vector<Vertex> g = toVertices(goals, "goals");
  if (s.size() != g.size())
    throw ArrayError("plan_many: " + std::to_string(s.size()) + " starts but " +
                     std::to_string(g.size()) + " goals");
  std::vector<PlanQuery> queries;
  queries.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) queries.push_back({s[i], g[i]});
  PlanManyOptions o;
  o.search = planner;
  o.post = post;
  o.weight = weight;
  o.jobs = jobs;
  o.postOptions.hvg.threads = threads;
  o.keepSearchPath = gridPaths;
  auto interrupt = std::make_shared<Interrupt>();
  o.stop = StopCondition([interrupt] { return (*interrupt)(); });
  std::vector<PlanResult> results;
  {
    const py::gil_scoped_release release;
    const std::shared_lock<std::shared_mutex> reading(grid.mutex);
    results = hvg::planMany(grid.grid, queries, o);
  }
  if (interrupt->raised) throw py::error_already_set();
  return batchDict(results, gridPaths);
}

}  // namespace

void bindPlanning(py::module_& m) {
  m.def("search_names", &searchNames, "The names search() and plan() take, in a fixed order.");
  m.def("post_processor_names", &postProcessorNames,
        "The names of the post-processors, in a fixed order.");
  m.def("is_any_angle_search", &isAnyAngleSearch, py::arg("name"),
        "Whether the search returns an any-angle path rather than a grid path.");

  py::class_<PySearch>(m, "_Search")
      .def(py::init<GridPtr, const std::string&, double>(), py::arg("grid"), py::arg("planner"),
           py::arg("weight"))
      .def("search", &PySearch::search, py::arg("start"), py::arg("goal"))
      .def_property_readonly("name", &PySearch::name)
      .def_property_readonly("grid", &PySearch::grid);

  py::class_<PyPost>(m, "_PostProcessor")
      .def(
          py::init([](const std::string& name, unsigned threads, bool validateInput, int corridor) {
            return std::make_unique<PyPost>(name, postOptions(threads, validateInput, corridor));
          }),
          py::arg("name"), py::arg("threads"), py::arg("validate_input"), py::arg("corridor"))
      .def("run", &PyPost::run, py::arg("grid"), py::arg("path"))
      .def_property_readonly("name", &PyPost::name);

  m.def("_validate", &validate, py::arg("grid"), py::arg("path"));
  m.def("_plan_many", &planMany, py::arg("grid"), py::arg("starts"), py::arg("goals"),
        py::arg("planner"), py::arg("post"), py::arg("weight"), py::arg("jobs"), py::arg("threads"),
        py::arg("grid_paths"));
}

}  // namespace hvg::python
