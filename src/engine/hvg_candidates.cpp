// The candidate structure of the graph search: V_HVG's lattice vertices in buckets and regions,
// so that an expansion skips whole boxes that cannot hold a useful candidate (docs/algorithm.md,
// "The graph phase").
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "hvg_internal.h"

namespace hvg::detail {

namespace {

void grow(CandidateBuckets::Box& b, const Vertex& v) {
  b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y)};
  b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y)};
}

double boxDistance(const CandidateBuckets::Box& b, const Point& p) {
  const double dx = std::max({static_cast<double>(b.lo.x) - p.x, 0.0, p.x - b.hi.x});
  const double dy = std::max({static_cast<double>(b.lo.y) - p.y, 0.0, p.y - b.hi.y});
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

CandidateBuckets::CandidateBuckets(const std::vector<GraphVertex>& vertices)
    : bucketOf_(vertices.size(), 0), slotOf_(vertices.size(), 0) {
  struct Keyed {
    int32_t tangent, ry, rx, by, bx;
    uint32_t vi;
    bool operator<(const Keyed& o) const {
      return std::tie(tangent, ry, rx, by, bx, vi) <
             std::tie(o.tangent, o.ry, o.rx, o.by, o.bx, o.vi);
    }
  };
  std::vector<Keyed> keyed;
  keyed.reserve(vertices.size());
  for (size_t i = 2; i < vertices.size(); ++i) {
    const Vertex& v = vertices[i].lattice;
    keyed.push_back({vertices[i].tangent, v.y / kRegionSide, v.x / kRegionSide, v.y / kBucketSide,
                     v.x / kBucketSide, static_cast<uint32_t>(i)});
  }
  std::sort(keyed.begin(), keyed.end());
  members_.reserve(keyed.size());
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < keyed.size(); ++i) {
    const Keyed& k = keyed[i];
    const Vertex& v = vertices[k.vi].lattice;
    const bool newRegion = i == 0 || k.tangent != keyed[i - 1].tangent || k.ry != keyed[i - 1].ry ||
                           k.rx != keyed[i - 1].rx;
    if (newRegion) {
      const auto at = static_cast<uint32_t>(buckets_.size());
      regions_.push_back({{v, v, 0.0}, at, at, 0, static_cast<int8_t>(k.tangent)});
    }
    if (newRegion || k.by != keyed[i - 1].by || k.bx != keyed[i - 1].bx) {
      buckets_.push_back({{v, v, 0.0},
                          inf,
                          static_cast<uint32_t>(members_.size()),
                          0,
                          static_cast<uint32_t>(regions_.size() - 1)});
      ++regions_.back().end;
    }
    Bucket& b = buckets_.back();
    grow(b.box, v);
    grow(regions_.back().box, v);
    bucketOf_[k.vi] = static_cast<uint32_t>(buckets_.size() - 1);
    slotOf_[k.vi] = static_cast<uint32_t>(members_.size());
    members_.push_back(k.vi);
    ++b.live;
    ++regions_.back().live;
  }
  const Point& g = vertices.size() > 1 ? vertices[1].pos : Point{};
  for (Bucket& b : buckets_) b.box.toGoal = boxDistance(b.box, g);
  for (Region& r : regions_) r.box.toGoal = boxDistance(r.box, g);
}

void CandidateBuckets::remove(uint32_t vi) {
  Bucket& b = buckets_[bucketOf_[vi]];
  const uint32_t last = b.begin + b.live - 1;
  const uint32_t at = slotOf_[vi];
  const uint32_t moved = members_[last];
  members_[at] = moved;
  slotOf_[moved] = at;
  members_[last] = vi;
  slotOf_[vi] = last;
  --b.live;
  --regions_[b.region].live;
}

}  // namespace hvg::detail
