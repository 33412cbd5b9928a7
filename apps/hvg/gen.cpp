// hvg gen: deterministic random maps like the HVG paper's.
#include <cmath>
#include <iostream>
#include <memory>

#include "cli.h"
#include "hvg/domain/random_map.h"
#include "hvg/io/movingai.h"
#include "output.h"

namespace hvg::cli {

namespace {

struct GenArgs {
  int size = 0;
  int width = 0;
  int height = 0;
  double density = -1.0;
  uint64_t seed = 0;
  std::string out;
};

int runGen(const GenArgs& a, bool haveSize, bool haveWidth, bool haveHeight) {
  if (haveSize && (haveWidth || haveHeight))
    throw UsageError("give either --size or --width and --height, not both");
  if (!haveSize && !(haveWidth && haveHeight))
    throw UsageError("give --size N (a square map) or both --width W and --height H");
  const int width = haveSize ? a.size : a.width;
  const int height = haveSize ? a.size : a.height;
  if (static_cast<double>(width) * height > 4e8)
    throw UsageError("a " + std::to_string(width) + " x " + std::to_string(height) +
                     " map is too large (at most 4e8 cells)");
  const double pct = a.density;
  if (!std::isfinite(pct) || pct < 0 || pct > 100)
    throw UsageError("--density: expected a percentage 0..100, got " + exact(pct));
  const bool integralPct = std::floor(pct) == pct;

  std::string out = a.out;
  if (out.empty()) {
    if (width == height && integralPct)
      out = randomMapName(width, static_cast<int>(pct), a.seed);
    else
      out = "random" + std::to_string(width) + "x" + std::to_string(height) + "-" + exact(pct) +
            "-" + std::to_string(a.seed);
    out += ".map";
  }
  const Grid grid = randomMap(width, height, pct / 100.0, a.seed);
  OutputFiles files;
  writeMovingAiMap(grid, files.stage(out));
  files.commit();
  const size_t cells = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::cout << "wrote " << out << ": " << width << " x " << height << ", "
            << cells - grid.freeCount() << " of " << cells << " cells blocked (" << exact(pct)
            << "%), seed " << a.seed << "\n";
  return 0;
}

}  // namespace

void addGenCommand(CLI::App& app, Action* action) {
  auto args = std::make_shared<GenArgs>();
  CLI::App* sub = app.add_subcommand(
      "gen", "Write a deterministic random MovingAI map (the same bytes on every machine).");
  CLI::Option* size = sub->add_option("--size", args->size, "Width and height N of a square map")
                          ->check(CLI::Range(1, 100000));
  CLI::Option* width =
      sub->add_option("--width", args->width, "Width W")->check(CLI::Range(1, 100000));
  CLI::Option* height =
      sub->add_option("--height", args->height, "Height H")->check(CLI::Range(1, 100000));
  sub->add_option("--density", args->density, "Blocked cells in percent, 0..100 (e.g. 40)")
      ->required()
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--seed", args->seed, "Random seed (default 0)");
  sub->add_option("--out", args->out,
                  "Output .map file (default: the paper's name, e.g. random2000-40-0.map)");
  sub->callback([args, action, size, width, height] {
    const bool s = size->count() > 0;
    const bool w = width->count() > 0;
    const bool h = height->count() > 0;
    *action = [args, s, w, h] { return runGen(*args, s, w, h); };
  });
}

}  // namespace hvg::cli
