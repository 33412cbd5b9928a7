// inflateGrid's time by map size and radius: random square maps (hvg::randomMap, seed 0), each
// inflated at every radius, the best of --reps runs (thread CPU time and wall time). The time is
// linear in the cells for every radius (docs/limits.md, "Inflation").
// Usage: inflate_bench [--csv FILE] [--sizes 2048,4096,8192] [--radii 1,3,10,100,1000,1e6]
//                      [--density 0.1] [--reps 3]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/domain/inflate.h"
#include "hvg/domain/random_map.h"
#include "hvg/util/error.h"
#include "support/bench_support.h"

namespace {

namespace bench = hvg::bench;

std::vector<double> numbers(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  return out;
}

struct Args {
  std::string csv;
  std::vector<double> sizes = {2048, 4096, 8192};
  std::vector<double> radii = {1, 3, 10, 100, 1000, 10000, 1e6};
  double density = 0.1;
  int reps = 3;
};

// The arguments, or exits with the usage (0 for --help, 2 for a bad argument).
Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const bool hasValue = i + 1 < argc;
    if (flag == "--csv" && hasValue)
      a.csv = argv[++i];
    else if (flag == "--sizes" && hasValue)
      a.sizes = numbers(argv[++i]);
    else if (flag == "--radii" && hasValue)
      a.radii = numbers(argv[++i]);
    else if (flag == "--density" && hasValue)
      a.density = std::stod(argv[++i]);
    else if (flag == "--reps" && hasValue)
      a.reps = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: inflate_bench [--csv FILE] [--sizes 2048,4096,8192] "
                   "[--radii 1,3,10,100,1000,1e6] [--density 0.1] [--reps 3]\n";
      std::exit(flag == "--help" ? 0 : 2);
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) try {
  const Args a = parse(argc, argv);
  std::unique_ptr<bench::CsvWriter> csv;
  if (!a.csv.empty())
    csv = std::make_unique<bench::CsvWriter>(
        a.csv, std::vector<std::string>{"size", "density", "radius", "cpu_ms", "wall_ms",
                                        "free_before", "free_after"});
  std::printf("%6s %8s %10s %10s %10s %12s\n", "size", "density", "radius", "cpu_ms", "wall_ms",
              "free_after");
  for (const double size : a.sizes) {
    const int side = static_cast<int>(size);
    const hvg::Grid grid = hvg::randomMap(side, side, a.density, 0);
    for (const double radius : a.radii) {
      bench::Timing best{1e300, 1e300};
      size_t freeAfter = 0;
      for (int rep = 0; rep < a.reps; ++rep) {
        const bench::Timing t =
            bench::timed([&] { freeAfter = hvg::inflateGrid(grid, radius).freeCount(); });
        best.cpuMs = std::min(best.cpuMs, t.cpuMs);
        best.wallMs = std::min(best.wallMs, t.wallMs);
      }
      std::printf("%6d %8.3f %10g %10.1f %10.1f %12zu\n", side, a.density, radius, best.cpuMs,
                  best.wallMs, freeAfter);
      std::fflush(stdout);
      if (csv)
        csv->row({std::to_string(side), bench::CsvWriter::num(a.density),
                  bench::CsvWriter::num(radius), bench::CsvWriter::num(best.cpuMs),
                  bench::CsvWriter::num(best.wallMs), std::to_string(grid.freeCount()),
                  std::to_string(freeAfter)});
    }
  }
  return 0;
} catch (const hvg::Error& e) {
  std::cerr << "inflate_bench: error: " << e.what() << "\n";
  return 1;
}
