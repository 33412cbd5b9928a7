#include "property_check.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <vector>

#include "hvg/domain/path_validator.h"
#include "hvg/geometry/length.h"
#include "hvg/util/error.h"
#include "path_gen.h"

namespace hvg::test {

namespace {

constexpr double kTol = 1e-9;

HvgOptions engineOptions(unsigned threads) {
  HvgOptions o;
  o.threads = threads;
  o.parallelThreshold = threads > 1 ? 0 : o.parallelThreshold;
  return o;
}

HvgPlusOptions narrowCorridor() {
  HvgPlusOptions o;
  o.corridor = 1;
  o.tile = 1;
  return o;
}

}  // namespace

Engines::Engines()
    : one(engineOptions(1)),
      two(engineOptions(2)),
      eight(engineOptions(8)),
      plusOne(engineOptions(1)),
      plusEight(engineOptions(8)),
      plusNarrow(engineOptions(1), narrowCorridor()),
      watchdog(std::chrono::seconds(60)) {}

std::string PropertyStats::summary() const {
  std::ostringstream os;
  os.precision(6);
  os << "instances " << instances << " (unreachable skipped " << unreachable << "), paths " << paths
     << ", failures " << failures << ", HVG < homotopic " << hvgShorter << ", HVG == global "
     << hvgOptimal << ", HVG in another class " << hvgOtherClass << ", class undecided "
     << wordUndecided << ", hvgplus < HVG " << plusShorter << ", hvgplus == global " << plusOptimal;
  if (ratioCount)
    os << ", mean HVG/global " << sumHvgOverGlobal / ratioCount << ", mean homotopic/global "
       << sumHomOverGlobal / ratioCount << ", mean input/global "
       << sumInputOverGlobal / ratioCount;
  return os.str();
}

std::string checkPath(const Grid& grid, const Path& path, const exact::ExactPath& global,
                      exact::HomotopicOracle& homotopic, const exact::HomotopyWord& words,
                      Engines& engines, PropertyStats& stats, const std::string& label) {
  ++stats.paths;
  if (std::getenv("HVG_PROPERTY_TRACE"))
    std::cerr << "checking " << label << ": map " << gridText(grid) << " P = " << pathText(path)
              << std::endl;
  {
    std::ostringstream os;
    os.precision(17);
    os << label << "\nmap " << grid.width() << "x" << grid.height() << " = " << gridText(grid)
       << "\nP = " << pathText(path);
    engines.watchdog.start(os.str());
  }
  std::ostringstream why;
  exact::ExactPath hom;
  HvgResult r1, r2, r8, p1, p8, pn;
  try {
    hom = homotopic.shortest(path);
  } catch (const Error& e) {
    why << "homotopic oracle threw: " << e.what() << "\n";
  }
  try {
    r1 = engines.one.run(grid, path);
    r2 = engines.two.run(grid, path);
    r8 = engines.eight.run(grid, path);
  } catch (const Error& e) {
    why << "HVG threw: " << e.what() << "\n";
  }
  try {
    p1 = engines.plusOne.run(grid, path);
    p8 = engines.plusEight.run(grid, path);
    pn = engines.plusNarrow.run(grid, path);
  } catch (const Error& e) {
    why << "hvgplus threw: " << e.what() << "\n";
  }
  engines.watchdog.done();
  const double len = pathLength(path);
  if (why.str().empty()) {
    const PathCheck check = validatePath(grid, r1.path);
    std::string exactWhy;
    if (!check.valid()) why << "HVG path invalid (validatePath): " << check.message << "\n";
    if (!exact::pathValid(grid, r1.path, &exactWhy))
      why << "HVG path invalid (independent check): " << exactWhy << "\n";
    if (r1.path.empty() || r1.path.front() != path.front() || r1.path.back() != path.back())
      why << "HVG path does not join the input's ends exactly\n";
    if (r1.path != r2.path || r1.path != r8.path) why << "HVG differs between 1, 2 and 8 threads\n";
    if (std::abs(r1.length - pathLength(r1.path)) > kTol) why << "HVG length misreported\n";
    if (!(global.length <= r1.length + kTol)) why << "HVG shorter than the global optimum\n";
    if (!(r1.length <= hom.length + kTol)) why << "HVG longer than the homotopic optimum\n";
    if (!(hom.length <= len + kTol)) why << "homotopic optimum longer than the input\n";
    // hvgplus: valid, the input's ends, never longer than HVG (exactly), never below the optimum.
    for (const HvgResult* p : {&p1, &pn}) {
      const char* which = p == &p1 ? "hvgplus" : "hvgplus (corridor 1)";
      if (!validatePath(grid, p->path).valid() || !exact::pathValid(grid, p->path, &exactWhy))
        why << which << " path invalid: " << exactWhy << "\n";
      if (p->path.empty() || p->path.front() != path.front() || p->path.back() != path.back())
        why << which << " path does not join the input's ends exactly\n";
      if (!isNotLonger(p->path, r1.path)) why << which << " longer than HVG\n";
      if (!(global.length <= p->length + kTol))
        why << which << " shorter than the global optimum\n";
      if (std::abs(p->length - pathLength(p->path)) > kTol) why << which << " length misreported\n";
    }
    if (p1.path != p8.path) why << "hvgplus differs between 1 and 8 threads\n";
    if (!(global.length <= hom.length + kTol)) why << "homotopic optimum below the global one\n";
    // The oracle itself, checked independently: valid, same ends, same class as the input.
    if (!exact::pathValid(grid, hom.path, &exactWhy) || !validatePath(grid, hom.path).valid())
      why << "ORACLE: homotopic path invalid: " << exactWhy << "\n";
    if (!exact::isTaut(grid, hom.path, &exactWhy))
      why << "ORACLE: homotopic path not locally shortest: " << exactWhy << "\n";
    if (!exact::isTaut(grid, global.path, &exactWhy))
      why << "ORACLE: global path not locally shortest: " << exactWhy << "\n";
    if (hom.path.front() != path.front() || hom.path.back() != path.back())
      why << "ORACLE: homotopic path does not join the input's ends\n";
    std::vector<int> wp, wh, wr;
    if (words.word(path, wp) && words.word(hom.path, wh) && words.word(r1.path, wr)) {
      if (wp != wh) why << "ORACLE: homotopic path in another class than the input\n";
      if (wp != wr) ++stats.hvgOtherClass;
    } else {
      ++stats.wordUndecided;
    }
  }
  if (!why.str().empty()) {
    ++stats.failures;
    std::ostringstream os;
    os.precision(17);
    os << "PROPERTY FAILURE (" << label << "): " << why.str() << "map " << grid.width() << "x"
       << grid.height() << " = " << gridText(grid) << "\ns = {" << path.front().x << ", "
       << path.front().y << "}, g = {" << path.back().x << ", " << path.back().y << "}"
       << "\nP = " << pathText(path) << "  (length " << len << ")"
       << "\nHVG(1) = " << pathText(r1.path) << "  (length " << r1.length << ")"
       << "\nHVG(2) = " << pathText(r2.path) << "\nHVG(8) = " << pathText(r8.path)
       << "\nhvgplus = " << pathText(p1.path) << "  (length " << p1.length << ")"
       << "\nhvgplus (corridor 1) = " << pathText(pn.path) << "  (length " << pn.length << ")"
       << "\nhomotopic = " << pathText(hom.path) << "  (length " << hom.length << ")"
       << "\nglobal = " << pathText(global.path) << "  (length " << global.length << ")\n";
    return os.str();
  }
  if (r1.length < hom.length - kTol) ++stats.hvgShorter;
  if (r1.length <= global.length + kTol) ++stats.hvgOptimal;
  if (p1.length < r1.length - kTol) ++stats.plusShorter;
  if (p1.length <= global.length + kTol) ++stats.plusOptimal;
  if (global.length > 0) {
    stats.sumHvgOverGlobal += r1.length / global.length;
    stats.sumHomOverGlobal += hom.length / global.length;
    stats.sumInputOverGlobal += len / global.length;
    ++stats.ratioCount;
  }
  return "";
}

}  // namespace hvg::test
