#include "bench_support.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <random>
#include <sstream>
#include <thread>

#include "hvg/domain/lattice_moves.h"
#include "hvg/io/movingai.h"
#include "hvg/util/error.h"

namespace hvg::bench {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double wallMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

EdgePairs::EdgePairs(const Grid& grid, uint64_t seed)
    : grid_(grid), rng_(seed), strip_(std::max(1, grid.width() / 8)) {}

bool EdgePairs::next(Query* q, int tries) {
  const uint64_t w = static_cast<uint64_t>(grid_.width());
  const uint64_t h = static_cast<uint64_t>(grid_.height());
  const uint64_t strip = static_cast<uint64_t>(strip_);
  for (int t = 0; t < tries; ++t) {
    q->s = {static_cast<int32_t>(rng_() % strip), static_cast<int32_t>(rng_() % (h + 1))};
    q->g = {static_cast<int32_t>(w - rng_() % strip), static_cast<int32_t>(rng_() % (h + 1))};
    if (grid_.inFreeClosure(toPoint(q->s)) && grid_.inFreeClosure(toPoint(q->g))) return true;
  }
  return false;
}

namespace {
// The lattice vertices reachable from v by single moves (canMove; the pinch rule is ignored, so
// a few may still be unreachable: callers skip queries their search cannot solve).
std::vector<uint8_t> reachable(const Grid& grid, Vertex v, size_t* count) {
  const size_t w = static_cast<size_t>(grid.width()) + 1;
  std::vector<uint8_t> seen(w * (static_cast<size_t>(grid.height()) + 1), 0);
  std::vector<Vertex> stack{v};
  seen[static_cast<size_t>(v.y) * w + static_cast<size_t>(v.x)] = 1;
  *count = 0;
  while (!stack.empty()) {
    const Vertex u = stack.back();
    stack.pop_back();
    ++*count;
    for (int d = 0; d < 8; ++d) {
      if (!canMove(grid, u, d)) continue;
      const Vertex n{u.x + kDirX[d], u.y + kDirY[d]};
      uint8_t& s = seen[static_cast<size_t>(n.y) * w + static_cast<size_t>(n.x)];
      if (!s) {
        s = 1;
        stack.push_back(n);
      }
    }
  }
  return seen;
}
}  // namespace

std::vector<Query> farQueriesInBigComponent(const Grid& grid, size_t count, uint64_t seed,
                                            double minDistance, double maxDistance) {
  std::mt19937_64 rng(seed);  // its output is fixed by the standard, unlike distributions
  auto pick = [&] {
    while (true) {
      const Vertex v{static_cast<int32_t>(rng() % static_cast<uint64_t>(grid.width())),
                     static_cast<int32_t>(rng() % static_cast<uint64_t>(grid.height()))};
      if (grid.free(v.x, v.y)) return v;  // the vertex is the free cell's corner
    }
  };
  const size_t w = static_cast<size_t>(grid.width()) + 1;
  const size_t total = w * (static_cast<size_t>(grid.height()) + 1);
  std::vector<uint8_t> comp;  // the largest of 20 sampled components, or the first big one
  size_t best = 0;
  for (int tries = 0; tries < 20; ++tries) {
    size_t n = 0;
    std::vector<uint8_t> c = reachable(grid, pick(), &n);
    if (n > best) {
      best = n;
      comp = std::move(c);
    }
    if (3 * n >= total) break;
  }
  std::vector<Query> out;
  if (comp.empty()) return out;
  auto pickIn = [&] {
    while (true) {
      const Vertex v = pick();
      if (comp[static_cast<size_t>(v.y) * w + static_cast<size_t>(v.x)]) return v;
    }
  };
  if (best < 2) return out;
  double minDist = minDistance >= 0 ? minDistance : 0.5 * std::hypot(grid.width(), grid.height());
  for (size_t misses = 0; out.size() < count;) {
    const Vertex a = pickIn();
    const Vertex b = pickIn();
    const double d = distance(a, b);
    if (d >= minDist && d <= maxDistance && !(a == b)) {
      out.push_back({a, b});
    } else if (++misses % 10000 == 0) {
      minDist /= 2;  // a small component (dense maps): nearer pairs
    }
  }
  return out;
}

namespace {
std::vector<ScenarioQuery> checkedScenario(const std::string& scenFile, const Grid& grid) {
  std::vector<ScenarioQuery> all = readScenario(scenFile);
  checkScenario(all, grid, scenFile);
  return all;
}
Query toQuery(const ScenarioQuery& q) { return {{q.startX, q.startY}, {q.goalX, q.goalY}}; }
}  // namespace

std::vector<Query> spreadScenario(const std::string& scenFile, const Grid& grid, size_t count) {
  const std::vector<ScenarioQuery> all = checkedScenario(scenFile, grid);
  std::vector<Query> out;
  const size_t n = all.size();
  for (size_t k = 0; k < std::min(count, n); ++k)
    out.push_back(toQuery(all[n <= count || count < 2 ? k : (n - 1) * k / (count - 1)]));
  return out;
}

std::vector<Query> strideScenario(const std::string& scenFile, const Grid& grid, size_t stride) {
  const std::vector<ScenarioQuery> all = checkedScenario(scenFile, grid);
  std::vector<Query> out;
  for (size_t i = 0; i < all.size(); i += std::max<size_t>(stride, 1))
    out.push_back(toQuery(all[i]));
  return out;
}

std::vector<Query> longestScenario(const std::string& scenFile, const Grid& grid, size_t count) {
  const std::vector<ScenarioQuery> all = checkedScenario(scenFile, grid);
  std::vector<Query> out;
  const size_t from =
      all.size() - std::min(all.size(), std::max<size_t>(count * 5, all.size() / 4));
  const size_t step = std::max<size_t>(1, (all.size() - from) / std::max<size_t>(count, 1));
  for (size_t i = all.size(); i-- > from && out.size() < count;)
    if ((all.size() - 1 - i) % step == 0) out.push_back(toQuery(all[i]));
  return out;
}

std::vector<std::string> listMaps(const std::string& dir, const std::string& prefix) {
  namespace fs = std::filesystem;
  std::vector<std::string> maps;
  if (!fs::is_directory(dir)) return maps;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".map" && n.rfind(prefix, 0) == 0)
      maps.push_back(e.path().string());
  }
  std::sort(maps.begin(), maps.end());
  return maps;
}

std::vector<Point> holeMarkers(const Grid& grid) {
  const int w = grid.width();
  const int h = grid.height();
  const auto index = [w](int x, int y) {
    return static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
  };
  std::vector<uint8_t> seen(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  std::vector<Point> markers;
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (grid.free(x, y) || seen[index(x, y)]) continue;
      markers.push_back({x + 0.5, y + 0.5});
      seen[index(x, y)] = 1;
      stack.assign(1, {x, y});
      while (!stack.empty()) {
        const auto [cx, cy] = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx;
            const int ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || grid.free(nx, ny) || seen[index(nx, ny)])
              continue;
            seen[index(nx, ny)] = 1;
            stack.emplace_back(nx, ny);
          }
      }
    }
  return markers;
}

namespace {
// Winding number of the closed polygon `loop` around p (p on no edge).
int winding(const Path& loop, const Point& p) {
  int wn = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Point& a = loop[i];
    const Point& b = loop[(i + 1) % loop.size()];
    const double cross = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y) {
      if (b.y > p.y && cross > 0) ++wn;
    } else if (b.y <= p.y && cross < 0) {
      --wn;
    }
  }
  return wn;
}
}  // namespace

bool homologyChanged(const Path& before, const Path& after, const std::vector<Point>& holes) {
  Path loop(before);
  loop.insert(loop.end(), after.rbegin(), after.rend());
  for (const Point& hole : holes)
    if (winding(loop, hole) != 0) return true;
  return false;
}

namespace {
std::string firstLine(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    std::array<char, 256> buf{};
    if (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) out = buf.data();
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}
}  // namespace

std::vector<std::pair<std::string, std::string>> machineDescription() {
  std::vector<std::pair<std::string, std::string>> d;
  d.emplace_back("cores", std::to_string(std::thread::hardware_concurrency()));
  d.emplace_back("cpu", cpuModel());
#if defined(__clang__)
  d.emplace_back("compiler", std::string("clang ") + __clang_version__);
#elif defined(__GNUC__)
  d.emplace_back("compiler", std::string("gcc ") + __VERSION__);
#else
  d.emplace_back("compiler", "unknown");
#endif
  d.emplace_back("build_type", HVG_BUILD_TYPE);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::ostringstream date;
  date << std::put_time(&utc, "%Y-%m-%dT%H:%M:%SZ");
  d.emplace_back("date", date.str());
  std::ifstream load("/proc/loadavg");
  std::string l1, l5, l15;
  load >> l1 >> l5 >> l15;
  d.emplace_back("loadavg", l1 + " " + l5 + " " + l15);
  std::string commit;
  if (const char* env = std::getenv("HVG_GIT_COMMIT")) commit = env;
  if (commit.empty())
    commit = firstLine("git -C '" HVG_SOURCE_DIR "' rev-parse --short HEAD 2>/dev/null");
  d.emplace_back("git_commit", commit.empty() ? "unknown" : commit);
  return d;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns,
                     const std::string& comment)
    : out_(path), path_(path), columns_(columns.size()) {
  if (!out_) throw Error("cannot write " + path);
  if (!comment.empty()) out_ << "# " << comment << "\n";
  for (const auto& [key, value] : machineDescription())
    out_ << "# " << key << ": " << value << "\n";
  for (size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << "\n";
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  if (fields.size() != columns_)
    throw Error(path_ + ": a row of " + std::to_string(fields.size()) + " fields, the header has " +
                std::to_string(columns_));
  for (size_t i = 0; i < fields.size(); ++i) out_ << (i ? "," : "") << fields[i];
  out_ << "\n";
  out_.flush();
}

std::string CsvWriter::num(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

}  // namespace hvg::bench
