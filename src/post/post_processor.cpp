#include "hvg/post/post_processor.h"

#include <chrono>
#include <utility>

#include "hvg/post/greedy.h"
#include "hvg/post/string_pull.h"
#include "hvg/util/error.h"

namespace hvg {

namespace {

using Clock = std::chrono::steady_clock;

double microsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

void requireNonEmpty(const Path& path, const char* name) {
  if (path.empty()) throw Error(std::string(name) + ": the input path is empty");
}

// The fields every post-processor fills, around its own result path.
PostResult finish(Path out, const Path& input, Clock::time_point t0) {
  PostResult r;
  r.path = std::move(out);
  r.length = pathLength(r.path);
  r.inputLength = pathLength(input);
  r.micros = microsSince(t0);
  return r;
}

class NoPost final : public PostProcessor {
 public:
  using PostProcessor::run;
  PostResult run(const Grid& grid, const Path& path, const StopCondition&) override {
    const auto t0 = Clock::now();
    requireNonEmpty(path, name());
    post_detail::requireValid(grid, path, name());
    return finish(path, path, t0);
  }
  const char* name() const override { return "none"; }
};

// greedy and stringpull: a free function of (grid, path, stop).
class FunctionPost final : public PostProcessor {
 public:
  using Function = Path (*)(const Grid&, const Path&, const StopCondition&);
  FunctionPost(const char* name, Function f) : name_(name), f_(f) {}
  using PostProcessor::run;
  PostResult run(const Grid& grid, const Path& path, const StopCondition& stop) override {
    const auto t0 = Clock::now();
    requireNonEmpty(path, name_);
    Path out = f_(grid, path, stop);
    PostResult r = finish(std::move(out), path, t0);
    r.stopped = stop.stopped();
    return r;
  }
  const char* name() const override { return name_; }

 private:
  const char* name_;
  Function f_;
};

PostResult fromHvg(HvgResult h, Clock::time_point t0) {
  PostResult r;
  r.path = std::move(h.path);
  r.length = h.length;
  r.inputLength = h.inputLength;
  r.hasHvgStats = true;
  r.hvg = h.stats;
  r.stopped = h.stats.stopped;
  r.graph = std::move(h.graph);
  r.micros = microsSince(t0);
  return r;
}

class HvgPost final : public PostProcessor {
 public:
  explicit HvgPost(const HvgOptions& options) : engine_(options) {}
  using PostProcessor::run;
  PostResult run(const Grid& grid, const Path& path, const StopCondition& stop) override {
    const auto t0 = Clock::now();
    requireNonEmpty(path, name());
    return fromHvg(engine_.run(grid, path, stop), t0);
  }
  const char* name() const override { return "hvg"; }

 private:
  HvgEngine engine_;
};

class HvgPlusPost final : public PostProcessor {
 public:
  HvgPlusPost(const HvgOptions& options, const HvgPlusOptions& plus) : plus_(options, plus) {}
  using PostProcessor::run;
  PostResult run(const Grid& grid, const Path& path, const StopCondition& stop) override {
    const auto t0 = Clock::now();
    requireNonEmpty(path, name());
    PostResult r = fromHvg(plus_.run(grid, path, stop), t0);
    r.hasPlusStats = true;
    r.plus = plus_.lastStats();
    return r;
  }
  const char* name() const override { return "hvgplus"; }

 private:
  HvgPlus plus_;
};

struct PostEntry {
  const char* name;
  std::unique_ptr<PostProcessor> (*make)(const PostOptions& options);
  bool needsGridPath;
};

// The registry: one line per post-processor, in the order postProcessorNames() lists them.
const std::vector<PostEntry>& registry() {
  static const std::vector<PostEntry> entries = {
      {"none",
       [](const PostOptions&) -> std::unique_ptr<PostProcessor> {
         return std::make_unique<NoPost>();
       },
       false},
      {"hvg",
       [](const PostOptions& o) -> std::unique_ptr<PostProcessor> {
         return std::make_unique<HvgPost>(o.hvg);
       },
       false},
      {"hvgplus",
       [](const PostOptions& o) -> std::unique_ptr<PostProcessor> {
         return std::make_unique<HvgPlusPost>(o.hvg, o.plus);
       },
       false},
      {"greedy",
       [](const PostOptions&) -> std::unique_ptr<PostProcessor> {
         return std::make_unique<FunctionPost>("greedy", &post_detail::greedySmoothUntil);
       },
       false},
      {"stringpull",
       [](const PostOptions&) -> std::unique_ptr<PostProcessor> {
         return std::make_unique<FunctionPost>("stringpull", &post_detail::stringPullUntil);
       },
       true},
  };
  return entries;
}

const PostEntry& entry(const std::string& name) {
  for (const PostEntry& e : registry())
    if (name == e.name) return e;
  std::string valid;
  for (const PostEntry& e : registry()) valid += (valid.empty() ? "" : ", ") + std::string(e.name);
  throw Error("unknown post-processor \"" + name + "\"; valid post-processors: " + valid);
}

}  // namespace

std::unique_ptr<PostProcessor> makePostProcessor(const std::string& name,
                                                 const PostOptions& options) {
  return entry(name).make(options);
}

std::vector<std::string> postProcessorNames() {
  std::vector<std::string> names;
  for (const PostEntry& e : registry()) names.emplace_back(e.name);
  return names;
}

bool postProcessorNeedsGridPath(const std::string& name) { return entry(name).needsGridPath; }

}  // namespace hvg
