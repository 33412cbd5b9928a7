// Where the input path meets the lattice lines, decided exactly: integer arithmetic for segments
// between lattice points, CGAL's filtered exact orientation predicate otherwise.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "hvg/util/error.h"
#include "hvg_internal.h"

namespace hvg::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// A point in the frame (u along the lines, v across them).
struct FramePoint {
  double u;
  double v;
};

bool isInt(double x) { return std::floor(x) == x; }

int64_t pos2Of(double u) {
  const double f = std::floor(u);
  return 2 * static_cast<int64_t>(f) + (f == u ? 0 : 1);
}

Point toPlane(double u, double v, bool horizontal) {
  return horizontal ? Point{u, v} : Point{v, u};
}

// Where the segment a-b crosses the line v = k, for k strictly between a.v and b.v, when an end
// is not a lattice point (lattice segments are walked exactly by latticeSegment below).
int64_t crossingPos2(FramePoint a, FramePoint b, int64_t k) {
  if (b.v < a.v) std::swap(a, b);
  // Upward line a -> b: (X, k) is left of it (orientation > 0) iff X is before the crossing, on
  // it iff X is the crossing.
  const Kernel::Point_2 pa(a.u, a.v);
  const Kernel::Point_2 pb(b.u, b.v);
  auto side = [&](int64_t x) {
    return static_cast<int>(
        CGAL::orientation(pa, pb, Kernel::Point_2(static_cast<double>(x), static_cast<double>(k))));
  };
  int64_t c = static_cast<int64_t>(
      std::floor(a.u + (static_cast<double>(k) - a.v) * (b.u - a.u) / (b.v - a.v)));
  while (side(c) < 0) --c;       // c is after the crossing
  while (side(c + 1) >= 0) ++c;  // c + 1 is not after it
  return 2 * c + (side(c) == 0 ? 0 : 1);
}

double crossingAt(FramePoint a, FramePoint b, int64_t k, int64_t pos2) {
  const int64_t half = pos2 / 2;  // exact: even pos2 is the lattice point, odd the cell after it
  if (pos2 % 2 == 0) return static_cast<double>(half);
  const int64_t cellLo = (pos2 - 1) / 2;
  const double lo = static_cast<double>(cellLo);
  const double u = a.u + (static_cast<double>(k) - a.v) * (b.u - a.u) / (b.v - a.v);
  return std::min(std::max(u, lo + 1e-9), lo + 1 - 1e-9);  // keep the decided interval
}

// The path's bounding box in the frame: positions pos2 - 2 uLo in [0, width2), lines v - vLo in
// [0, lines).
struct FrameBox {
  int64_t uLo = 0;
  int64_t vLo = 0;
  uint64_t width2 = 0;
  uint64_t lines = 0;
};

template <class Frame>
FrameBox frameBox(const Path& path, Frame frame) {
  double uMin = frame(path.front()).u, uMax = uMin;
  double vMin = frame(path.front()).v, vMax = vMin;
  for (const Point& p : path) {
    uMin = std::min(uMin, frame(p).u);
    uMax = std::max(uMax, frame(p).u);
    vMin = std::min(vMin, frame(p).v);
    vMax = std::max(vMax, frame(p).v);
  }
  FrameBox box;
  box.uLo = static_cast<int64_t>(std::floor(uMin));
  box.vLo = static_cast<int64_t>(std::floor(vMin));
  box.width2 = static_cast<uint64_t>(2 * (static_cast<int64_t>(std::floor(uMax)) - box.uLo) + 2);
  box.lines = static_cast<uint64_t>(static_cast<int64_t>(std::floor(vMax)) - box.vLo + 1);
  return box;
}

// Which keys (line - vLo) width2 + (pos2 - 2 uLo) of the path's box were seen: a bit each.
class SeenBitmap {
 public:
  explicit SeenBitmap(uint64_t bits) : words_((bits + 63) / 64, 0) {}
  /// True if key was not seen before (it is now).
  bool insert(uint64_t key) {
    uint64_t& word = words_[key >> 6];
    const uint64_t bit = uint64_t{1} << (key & 63);
    if (word & bit) return false;
    word |= bit;
    return true;
  }

 private:
  std::vector<uint64_t> words_;
};

// The same for boxes too large for a bitmap: an open-addressing hash set of the keys (linear
// probing, at most half full), a few words per distinct crossing.
class SeenHash {
 public:
  SeenHash() : slots_(kFirstSlots, kEmpty) {}
  /// True if key was not seen before (it is now).
  bool insert(uint64_t key) {
    const size_t mask = slots_.size() - 1;
    for (size_t i = slotOf(key);; i = (i + 1) & mask) {
      if (slots_[i] == key) return false;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        if (2 * ++used_ > slots_.size()) grow();
        return true;
      }
    }
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  static constexpr size_t kFirstSlots = 1024;

  size_t slotOf(uint64_t key) const {
    // Fibonacci hashing: the top bits of key * 2^64 / phi.
    const auto bits = static_cast<unsigned>(__builtin_ctzll(slots_.size()));
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ULL) >> (64 - bits));
  }

  void grow() {
    std::vector<uint64_t> old(slots_.size() * 2, kEmpty);
    old.swap(slots_);
    const size_t mask = slots_.size() - 1;
    for (const uint64_t key : old) {
      if (key == kEmpty) continue;
      size_t i = slotOf(key);
      while (slots_[i] != kEmpty) i = (i + 1) & mask;
      slots_[i] = key;
    }
  }

  std::vector<uint64_t> slots_;
  size_t used_ = 0;
};

// The distinct crossings of one family, each kept the first time it is generated: repeats are
// dropped as they come, so memory follows the distinct crossings, not the path's length.
template <class Seen>
class CrossingSet {
 public:
  CrossingSet(const FrameBox& box, bool horizontal, Seen seen)
      : vLo_(box.vLo),
        pos0_(2 * box.uLo),
        width2_(box.width2),
        lines_(box.lines),
        horizontal_(horizontal),
        seen_(std::move(seen)) {}

  /// Adds crossing (line, pos2) unless it is a repeat; u() gives its position along the line.
  template <class Position>
  void add(int64_t line, int64_t pos2, Position u) {
    const uint64_t key =
        static_cast<uint64_t>(line - vLo_) * width2_ + static_cast<uint64_t>(pos2 - pos0_);
    if (!seen_.insert(key)) return;
    out_.push_back(
        {static_cast<int32_t>(line), pos2, toPlane(u(), static_cast<double>(line), horizontal_)});
  }

  /// The crossings in (line, pos2) order: a bucket per line, each sorted by position, when the
  /// lines are few for the crossings; else one sort (the keys are distinct).
  std::vector<LineCrossing> sorted() {
    if (lines_ > 4 * out_.size() + 64) {
      std::sort(out_.begin(), out_.end());
      return std::move(out_);
    }
    std::vector<LineCrossing> sorted;
    const std::vector<uint32_t> start =
        countingPass(out_, sorted, vLo_, lines_, [](const LineCrossing& c) { return c.line; });
    auto byPos = [](const LineCrossing& a, const LineCrossing& b) { return a.pos2 < b.pos2; };
    for (uint64_t k = 0; k < lines_; ++k)
      if (start[k + 1] - start[k] > 1)
        std::sort(sorted.begin() + start[k], sorted.begin() + start[k + 1], byPos);
    return sorted;
  }

 private:
  int64_t vLo_;
  int64_t pos0_;
  uint64_t width2_;
  uint64_t lines_;
  bool horizontal_;
  Seen seen_;
  std::vector<LineCrossing> out_;
};

// The crossings of lattice segment a-b (integer ends, a.v != b.v) with the lines strictly between
// its ends, in exact integer steps: on line k the crossing is at au + (k - av) du / dv.
template <class Set>
void latticeSegment(FramePoint a, FramePoint b, Set& set) {
  const FramePoint lo = b.v < a.v ? b : a;  // positions are computed from a, b as given
  const FramePoint hi = b.v < a.v ? a : b;
  const auto au = static_cast<int64_t>(lo.u);
  const auto av = static_cast<int64_t>(lo.v);
  const int64_t du = static_cast<int64_t>(hi.u) - au;
  const int64_t dv = static_cast<int64_t>(hi.v) - av;  // > 0
  // (k - av) du = q dv + r with 0 <= r < dv, advanced by du each line.
  int64_t step = du / dv;
  int64_t stepRem = du % dv;
  if (stepRem < 0) {
    --step;
    stepRem += dv;
  }
  int64_t q = 0;
  int64_t r = 0;
  for (int64_t k = av + 1; k < av + dv; ++k) {
    q += step;
    r += stepRem;
    if (r >= dv) {
      ++q;
      r -= dv;
    }
    const int64_t pos2 = 2 * (au + q) + (r == 0 ? 0 : 1);
    set.add(k, pos2, [&] { return crossingAt(a, b, k, pos2); });
  }
}

// Every crossing of the path with the lines of its family, in the order generated, into set.
template <class Frame, class Set>
void addCrossings(const Path& path, Frame frame, Set& set) {
  for (size_t i = 0; i < path.size(); ++i) {
    const FramePoint a = frame(path[i]);
    if (isInt(a.v)) set.add(static_cast<int64_t>(a.v), pos2Of(a.u), [&] { return a.u; });
    if (i + 1 == path.size()) continue;
    const FramePoint b = frame(path[i + 1]);
    if (a.v == b.v) {
      if (!isInt(a.v)) continue;
      // Along the line: every lattice point strictly inside the segment.
      const double lo = std::min(a.u, b.u);
      const double hi = std::max(a.u, b.u);
      for (int64_t x = static_cast<int64_t>(std::floor(lo)) + 1; static_cast<double>(x) < hi; ++x)
        set.add(static_cast<int64_t>(a.v), 2 * x, [&] { return static_cast<double>(x); });
      continue;
    }
    const double lo = std::min(a.v, b.v);
    const double hi = std::max(a.v, b.v);
    const int64_t first = static_cast<int64_t>(std::floor(lo)) + 1;  // the first line crossed
    if (static_cast<double>(first) >= hi) continue;
    if (isInt(a.u) && isInt(a.v) && isInt(b.u) && isInt(b.v)) {
      latticeSegment(a, b, set);
      continue;
    }
    for (int64_t k = first; static_cast<double>(k) < hi; ++k) {
      const int64_t pos2 = crossingPos2(a, b, k);
      set.add(k, pos2, [&] { return crossingAt(a, b, k, pos2); });
    }
  }
}

template <class Frame, class Seen>
std::vector<LineCrossing> distinctCrossings(const Path& path, Frame frame, const FrameBox& box,
                                            bool horizontal, Seen seen) {
  CrossingSet<Seen> set(box, horizontal, std::move(seen));
  addCrossings(path, frame, set);
  return set.sorted();
}

// Crossings with the lines of one family (horizontal = lines y = k), sorted, without repeats: a
// bitmap of the path's box when it has at most maxSeenBits positions, else a hash set.
std::vector<LineCrossing> crossings(const Path& path, bool horizontal, uint64_t maxSeenBits) {
  if (path.empty()) return {};
  auto frame = [&](const Point& p) {
    return horizontal ? FramePoint{p.x, p.y} : FramePoint{p.y, p.x};
  };
  const FrameBox box = frameBox(path, frame);
  const uint64_t bits = box.lines * box.width2;
  if (bits <= maxSeenBits) return distinctCrossings(path, frame, box, horizontal, SeenBitmap(bits));
  return distinctCrossings(path, frame, box, horizontal, SeenHash());
}

}  // namespace

double rawCrossings(const Path& path) {
  double n = static_cast<double>(path.size());
  for (size_t i = 1; i < path.size(); ++i) {
    const Point& a = path[i - 1];
    const Point& b = path[i];
    n += std::abs(std::floor(b.x) - std::floor(a.x)) + std::abs(std::floor(b.y) - std::floor(a.y)) +
         2;
  }
  return n;
}

void checkCrossingLimit(double raw) {
  if (!(raw <= static_cast<double>(kMaxRawCrossings)))
    throw Error("HVG input: the path meets the lattice lines about " +
                (std::isfinite(raw) ? std::to_string(static_cast<uint64_t>(raw))
                                    : std::string("infinitely many")) +
                " times (more than " + std::to_string(kMaxRawCrossings) +
                ", the engine's limit; shorten or simplify the path first)");
}

PathCrossings pathCrossings(const Path& path, uint64_t maxSeenBits) {
  PathCrossings pc;
  pc.horizontal = crossings(path, true, maxSeenBits);
  pc.vertical = crossings(path, false, maxSeenBits);
  for (const LineCrossing& c : pc.horizontal)
    if (c.pos2 % 2 == 0)
      pc.latticePoints.push_back(Vertex{static_cast<int32_t>(c.pos2 / 2), c.line});
  return pc;  // horizontal is sorted by (y, x): so are the lattice points
}

std::vector<Vertex> pathCorners(const Grid& grid, const PathCrossings& crossings) {
  std::vector<Vertex> corners;
  for (const Vertex& v : crossings.latticePoints)
    if (grid.isConvexCorner(v.x, v.y) || grid.isPinch(v.x, v.y)) corners.push_back(v);
  return corners;
}

}  // namespace hvg::detail
