// The paper's experiments (docs/benchmarks.md), one CSV row per query and method, run by
// scripts/bench.sh. Subcommands:
//   paper_bench queries --map FILE --csv OUT (--far N | --scen N | --component N) [--label L]
//                       [--cap-ms MS]
//       every method of kMethods on N far-apart pairs (EdgePairs; unreachable pairs are skipped
//       and replaced), N queries spread over FILE.scen, or N pairs inside the largest component
//       (farQueriesInBigComponent: for dense maps, where far pairs are seldom connected)
//   paper_bench internals --map FILE --csv OUT (--far N | --scen N) [--label L]
//       HVG's statistics (HvgStats) on A*'s path, 1 and 2 threads, after one untimed run of each
//       (--scen takes the scenario's longest queries)
//   paper_bench methods
//       the method labels, one a line
//   paper_bench memory --map FILE --method LABEL [--start "X Y" --goal "X Y"]
//       one method on one query (default: the first far pair), for /usr/bin/time -v; LABEL
//       "none" only loads the map
// Times are thread CPU times (HVG runs single-threaded in `queries`); wall times are recorded too.
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hvg/engine/hvg.h"
#include "hvg/io/movingai.h"
#include "hvg/post/hvg_plus.h"
#include "hvg/search/planners.h"
#include "hvg/util/error.h"
#include "support/bench_support.h"

namespace {

using hvg::bench::CsvWriter;
using hvg::bench::Query;

/// What a method needs on one map: the grid, one HVG engine and one hvgplus (1 thread), searches
/// by name.
struct Context {
  const hvg::Grid& grid;
  hvg::HvgEngine& engine;
  hvg::HvgPlus& plus;
  std::map<std::string, std::unique_ptr<hvg::GridSearch>> searches;
  hvg::GridSearch& search(const std::string& name) {
    auto& s = searches[name];
    if (!s) s = hvg::makeSearch(name, grid, 3.0);
    return *s;
  }
};

/// A method is a search (by makeSearch name) and an optional post-processor of its path. Each
/// search runs once per query; methods sharing it reuse its path and its time.
using Post = std::function<hvg::Path(Context&, const hvg::LatticePath&)>;
struct Method {
  std::string label;
  std::string search;
  Post post;  // empty: the search's own path
};

hvg::Path hvgPost(Context& c, const hvg::LatticePath& p) { return c.engine.run(c.grid, p).path; }
hvg::Path hvgPlusPost(Context& c, const hvg::LatticePath& p) { return c.plus.run(c.grid, p).path; }

// One line per method. The plots take their order and names from here (via the CSV).
const std::vector<Method> kMethods = {
    {"A*", "astar", {}},
    {"A* + HVG", "astar", hvgPost},
    {"wA* + HVG", "wastar", hvgPost},
    {"JPS + HVG", "jps", hvgPost},
    {"Theta*", "theta", {}},
    {"Lazy Theta*", "lazytheta", {}},
    {"ANYA", "anya", {}},
    {"JPS + hvgplus", "jps", hvgPlusPost},
};

struct Args {
  std::string command, map, csv, label, method = "none", start, goal;
  size_t far = 0, scen = 0, component = 0;
  double capMs = 0.0;  // 0: no cap
};

Args parse(int argc, char** argv) {
  if (argc < 2) throw hvg::Error("usage: paper_bench queries|internals|memory --map FILE ...");
  Args a;
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) throw hvg::Error(k + " needs a value");
    const std::string v = argv[++i];
    if (k == "--map")
      a.map = v;
    else if (k == "--csv")
      a.csv = v;
    else if (k == "--label")
      a.label = v;
    else if (k == "--method")
      a.method = v;
    else if (k == "--start")
      a.start = v;
    else if (k == "--goal")
      a.goal = v;
    else if (k == "--far")
      a.far = std::stoul(v);
    else if (k == "--scen")
      a.scen = std::stoul(v);
    else if (k == "--component")
      a.component = std::stoul(v);
    else if (k == "--cap-ms")
      a.capMs = std::stod(v);
    else
      throw hvg::Error("unknown option " + k);
  }
  if (a.map.empty()) throw hvg::Error("--map FILE is required");
  if (a.label.empty()) {
    a.label = a.map.substr(a.map.find_last_of('/') + 1);
    a.label = a.label.substr(0, a.label.rfind(".map"));
  }
  return a;
}

/// Draws queries lazily: far pairs (as many as asked, skipping those `solvable` rejects) or the
/// scenario's spread queries.
class QuerySource {
 public:
  QuerySource(const hvg::Grid& grid, const Args& a, bool longest = false)
      : far_(grid), farCount_(a.far) {
    if (a.scen)
      fixed_ = longest ? hvg::bench::longestScenario(a.map + ".scen", grid, a.scen)
                       : hvg::bench::spreadScenario(a.map + ".scen", grid, a.scen);
    if (a.component) {
      // Spares, nearer and nearer: the pinch rule cuts the (pinch-blind) component of a dense
      // map into small pieces, so far pairs may all be unconnected. The CSV keeps the ends.
      double d = 0.5 * std::hypot(grid.width(), grid.height());
      for (int level = 0; level < 8; ++level, d /= 2) {
        const auto more = hvg::bench::farQueriesInBigComponent(grid, 20 * a.component, 7 + level, d,
                                                               level ? 2 * d : HUGE_VAL);
        fixed_.insert(fixed_.end(), more.begin(), more.end());
      }
      wanted_ = a.component;
    }
  }
  std::optional<Query> next() {
    if (farCount_ == 0) {
      if (index_ >= fixed_.size()) return std::nullopt;
      return fixed_[index_++];
    }
    Query q;
    if (draws_++ > 64 * farCount_ || !far_.next(&q)) return std::nullopt;
    return q;
  }
  size_t wanted() const { return farCount_ ? farCount_ : wanted_ ? wanted_ : fixed_.size(); }

 private:
  hvg::bench::EdgePairs far_;
  size_t farCount_;
  std::vector<Query> fixed_;
  size_t index_ = 0;
  size_t draws_ = 0;
  size_t wanted_ = 0;
};

hvg::Vertex parseVertex(const std::string& text) {
  int x = 0, y = 0;
  if (std::sscanf(text.c_str(), "%d %d", &x, &y) != 2)
    throw hvg::Error("expected a vertex \"x y\", got '" + text + "'");
  return {x, y};
}

std::string vertex(const hvg::Vertex& v) { return std::to_string(v.x) + " " + std::to_string(v.y); }

int runQueries(const Args& a) {
  const hvg::Grid grid = hvg::readMovingAiMap(a.map);
  hvg::HvgOptions options;
  options.threads = 1;
  hvg::HvgEngine engine(options);
  hvg::HvgPlus plus(options);
  Context ctx{grid, engine, plus, {}};
  CsvWriter csv(a.csv,
                {"map", "width", "height", "query", "start", "goal", "method", "search_cpu_ms",
                 "post_cpu_ms", "cpu_ms", "wall_ms", "length", "found", "capped"},
                "paper_bench queries on " + a.map +
                    (a.capMs > 0 ? ", cap ms " + std::to_string(a.capMs) : ""));
  QuerySource source(grid, a);
  std::map<std::string, bool> capped;  // searches that exceeded the cap on this map
  size_t done = 0;
  const double start = hvg::bench::wallMs();
  while (done < source.wanted()) {
    const std::optional<Query> q = source.next();
    if (!q) break;
    struct Ran {
      hvg::SearchResult r;
      hvg::bench::Timing t;
    };
    std::map<std::string, Ran> ran;
    bool solvable = true;
    for (const Method& m : kMethods) {
      if (ran.count(m.search) || capped[m.search]) continue;
      Ran x;
      x.t = hvg::bench::timed([&] { x.r = ctx.search(m.search).search(q->s, q->g); });
      if (!x.r.found) {
        solvable = false;  // the far pair is not connected: draw another
        break;
      }
      if (a.capMs > 0 && x.t.cpuMs > a.capMs) capped[m.search] = true;
      ran[m.search] = std::move(x);
    }
    if (!solvable) continue;
    for (const Method& m : kMethods) {
      std::vector<std::string> row = {a.label,
                                      std::to_string(grid.width()),
                                      std::to_string(grid.height()),
                                      std::to_string(done),
                                      vertex(q->s),
                                      vertex(q->g),
                                      m.label};
      auto it = ran.find(m.search);
      if (it == ran.end()) {  // capped on an earlier query of this map: not run
        row.insert(row.end(), {"", "", "", "", "", "0", "1"});
        csv.row(row);
        continue;
      }
      const Ran& x = it->second;
      double length = x.r.length;
      hvg::bench::Timing post;
      if (m.post) {
        hvg::Path p;
        post = hvg::bench::timed([&] { p = m.post(ctx, x.r.path); });
        length = hvg::pathLength(p);
      }
      row.insert(row.end(),
                 {CsvWriter::num(x.t.cpuMs), CsvWriter::num(post.cpuMs),
                  CsvWriter::num(x.t.cpuMs + post.cpuMs), CsvWriter::num(x.t.wallMs + post.wallMs),
                  CsvWriter::num(length), "1", capped[m.search] ? "1" : "0"});
      csv.row(row);
    }
    ++done;
    std::fprintf(stderr, "  %s: query %zu of %zu (%.0f s)\n", a.label.c_str(), done,
                 source.wanted(), (hvg::bench::wallMs() - start) / 1000.0);
  }
  if (done < source.wanted())
    std::fprintf(stderr, "paper_bench: only %zu of %zu queries were solvable on %s\n", done,
                 source.wanted(), a.label.c_str());
  return done > 0 ? 0 : 1;
}

int runInternals(const Args& a) {
  const hvg::Grid grid = hvg::readMovingAiMap(a.map);
  hvg::HvgOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  hvg::HvgEngine one(o1), two(o2);
  hvg::HvgEngine* engines[] = {&one, &two};
  auto astar = hvg::makeSearch("astar", grid);
  CsvWriter csv(
      a.csv,
      {"map",          "query",      "threads",       "input_points", "scan_origins",   "vh",
       "vv",           "vhvg",       "los_tests",     "edges_kept",   "edges_shadowed", "expanded",
       "scan_ms",      "graph_ms",   "search_ms",     "total_ms",     "wall_ms",        "cpu_ms",
       "astar_length", "hvg_length", "returned_input"},
      "paper_bench internals on " + a.map);
  QuerySource source(grid, a, true);  // HVG matters on long paths: the longest queries
  size_t done = 0;
  while (done < source.wanted()) {
    const std::optional<Query> q = source.next();
    if (!q) break;
    const hvg::SearchResult r = astar->search(q->s, q->g);
    if (!r.found) continue;
    for (hvg::HvgEngine* e : engines) e->run(grid, r.path);  // warm: the timed runs are alike
    for (int t = 0; t < 2; ++t) {
      hvg::HvgResult h;
      const hvg::bench::Timing tm = hvg::bench::timed([&] { h = engines[t]->run(grid, r.path); });
      const hvg::HvgStats& s = h.stats;
      csv.row({a.label,
               std::to_string(done),
               std::to_string(t + 1),
               std::to_string(s.inputPoints),
               std::to_string(s.scanOrigins),
               std::to_string(s.horizontalCorners),
               std::to_string(s.verticalCorners),
               std::to_string(s.graphVertices),
               std::to_string(s.edgesTested),
               std::to_string(s.edgesKept),
               std::to_string(s.edgesShadowed),
               std::to_string(s.expanded),
               CsvWriter::num(s.scanMicros / 1000),
               CsvWriter::num(s.graphMicros / 1000),
               CsvWriter::num(s.searchMicros / 1000),
               CsvWriter::num(s.totalMicros / 1000),
               CsvWriter::num(tm.wallMs),
               CsvWriter::num(tm.cpuMs),
               CsvWriter::num(r.length),
               CsvWriter::num(h.length),
               s.returnedInput ? "1" : "0"});
    }
    ++done;
  }
  std::fprintf(stderr, "  %s: %zu of %zu queries\n", a.label.c_str(), done, source.wanted());
  return done > 0 ? 0 : 1;
}

int runMemory(const Args& a) {
  const hvg::Grid grid = hvg::readMovingAiMap(a.map);
  if (a.method == "none") return 0;
  const Method* method = nullptr;
  for (const Method& m : kMethods)
    if (m.label == a.method) method = &m;
  if (!method) throw hvg::Error("unknown method '" + a.method + "' (see kMethods)");
  hvg::HvgOptions options;
  options.threads = 1;
  hvg::HvgEngine engine(options);
  hvg::HvgPlus plus(options);
  Context ctx{grid, engine, plus, {}};
  // The pair given (bench.sh passes a pair the queries run solved), else the first far pair. No
  // other search runs in this process: the peak is the method's own.
  Query q;
  if (!a.start.empty()) {
    q = {parseVertex(a.start), parseVertex(a.goal)};
  } else if (!hvg::bench::EdgePairs(grid).next(&q)) {
    throw hvg::Error("no far pair on " + a.map);
  }
  const hvg::SearchResult r = ctx.search(method->search).search(q.s, q.g);
  double length = r.length;
  if (method->post && r.found) length = hvg::pathLength(method->post(ctx, r.path));
  std::printf("%s,%s,%d,%.6f\n", a.label.c_str(), method->label.c_str(), r.found ? 1 : 0, length);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 2 && std::string(argv[1]) == "methods") {
      for (const Method& m : kMethods) std::printf("%s\n", m.label.c_str());
      return 0;
    }
    const Args a = parse(argc, argv);
    if ((a.command == "queries" || a.command == "internals") &&
        (a.csv.empty() || (!a.far && !a.scen && !a.component)))
      throw hvg::Error(a.command + " needs --csv OUT and one of --far N, --scen N, --component N");
    if (a.command == "queries") return runQueries(a);
    if (a.command == "internals") return runInternals(a);
    if (a.command == "memory") return runMemory(a);
    throw hvg::Error("unknown command '" + a.command + "' (queries, internals, memory)");
  } catch (const std::exception& e) {
    std::cerr << "paper_bench: " << e.what() << "\n";
    return 2;
  }
}
