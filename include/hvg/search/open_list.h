// The open lists of every search, one ordering rule for all entry types: smaller f first, then
// larger g, then the smaller node index. OpenList is a binary min-heap with lazy deletion (an
// improved node is pushed again; its stale entries are skipped by the caller when popped);
// IndexedOpenList keeps one entry per node and moves an improved node up (decrease-key), which
// A*, weighted A* and JPS use (docs/search.md, "The open list").
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hvg/search/lattice.h"

namespace hvg::search_detail {

/// A* (weight 1) and JPS when a count reaches BoundedOctileEntry's limit: f = g + h and g as
/// exact octile counts, f also as a double to compare fast (compareOctileFiltered). `parent` is
/// the node the entry's g came from (the search's node memory keeps it once the node is closed).
struct OctileEntry {
  static constexpr int32_t kCountLimit = INT32_MAX;  ///< exact for every count (below 2^31)
  double f;
  double g;
  int32_t fs;
  int32_t fd;
  int32_t gs;
  int32_t gd;
  uint32_t node;
  uint32_t parent;

  static OctileEntry make(int32_t gs, int32_t gd, const OctileLength& h, double /*weight*/,
                          uint32_t node, uint32_t parent) {
    const int32_t fs = gs + static_cast<int32_t>(h.straight);
    const int32_t fd = gd + static_cast<int32_t>(h.diagonal);
    return {fs + fd * kSqrt2, gs + gd * kSqrt2, fs, fd, gs, gd, node, parent};
  }
  static bool sameF(const OctileEntry& a, const OctileEntry& b) {
    return a.fs == b.fs && a.fd == b.fd;
  }
  static bool before(const OctileEntry& a, const OctileEntry& b) {
    // Equal counts are the common tie (octile f is constant along many paths): test them first;
    // different counts never compare equal (sqrt2 is irrational).
    if (a.fs != b.fs || a.fd != b.fd)
      return compareOctileFiltered(a.f, b.f, {a.fs, a.fd}, {b.fs, b.fd}) < 0;
    if (a.gs != b.gs || a.gd != b.gd)
      return compareOctileFiltered(a.g, b.g, {a.gs, a.gd}, {b.gs, b.gd}) > 0;
    return a.node < b.node;
  }
};

/// Theta*, Lazy Theta* and ANYA: Euclidean f and g as doubles.
struct RealEntry {
  double f;
  double g;
  uint32_t node;

  static bool sameF(const RealEntry& a, const RealEntry& b) { return a.f == b.f; }
  static bool before(const RealEntry& a, const RealEntry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.g != b.g) return a.g > b.g;
    return a.node < b.node;
  }
};

/// A* (weight 1) and JPS while every count stays below kCountLimit: f and g as doubles, in
/// RealEntry's order, and g's exact counts. Below that bound two different octile lengths differ
/// by more than their rounding errors (docs/search.md, "Exact costs"), so comparing the doubles
/// is the exact comparison. The search checks the bound on every successor and reruns with
/// OctileEntry if it is ever exceeded. The counts live here rather than in the node memory: an
/// open node's cost is its entry's, and a closed node's is never read again.
struct BoundedOctileEntry {
  static constexpr int32_t kCountLimit = int32_t{1} << 22;  ///< for every count of g and h
  double f;
  double g;
  int32_t gs;
  int32_t gd;
  uint32_t node;
  uint32_t parent;

  static BoundedOctileEntry make(int32_t gs, int32_t gd, const OctileLength& h, double weight,
                                 uint32_t node, uint32_t parent) {
    const OctileEntry e = OctileEntry::make(gs, gd, h, weight, node, parent);
    return {e.f, e.g, gs, gd, node, parent};
  }
  static bool sameF(const BoundedOctileEntry& a, const BoundedOctileEntry& b) { return a.f == b.f; }
  static bool before(const BoundedOctileEntry& a, const BoundedOctileEntry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.g != b.g) return a.g > b.g;
    return a.node < b.node;
  }
};

/// Weighted A*: f = g + weight * h as a double (its order is a heuristic choice), g exact.
struct WeightedEntry {
  static constexpr int32_t kCountLimit = INT32_MAX;  ///< g exact for every count
  double f;
  int32_t gs;
  int32_t gd;
  uint32_t node;
  uint32_t parent;

  static WeightedEntry make(int32_t gs, int32_t gd, const OctileLength& h, double weight,
                            uint32_t node, uint32_t parent) {
    return {gs + gd * kSqrt2 + weight * h.value(), gs, gd, node, parent};
  }
  static bool sameF(const WeightedEntry& a, const WeightedEntry& b) { return a.f == b.f; }
  static bool before(const WeightedEntry& a, const WeightedEntry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.gs != b.gs || a.gd != b.gd)
      return compareOctileFiltered(a.gs + a.gd * kSqrt2, b.gs + b.gd * kSqrt2, {a.gs, a.gd},
                                   {b.gs, b.gd}) > 0;
    return a.node < b.node;
  }
};

/// A 4-ary min-heap in Entry::before order holding at most one entry per node, with
/// decrease-key. Where each node's entry sits is kept in the node's slot (the payload's `heap`
/// field), which the caller's node memory passes in as `nodes`. Pops the same sequence as
/// OpenList with its stale entries skipped (the order is total), without pushing or popping
/// those stale entries.
template <class Entry>
class IndexedOpenList {
 public:
  const Entry& top() const { return heap_.front(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }
  /// The entry at a position (a node's `heap` field while it is in the list).
  const Entry& at(uint32_t position) const { return heap_[position]; }

  /// Adds the entry of a node that is not in the list.
  template <class Nodes>
  void push(const Entry& e, Nodes& nodes) {
    heap_.push_back(e);
    siftUp(heap_.size() - 1, e, nodes);
  }
  /// Replaces the entry of a node in the list (e.node's) by e, usually a better one (a shorter
  /// g); with weighted f in doubles it may compare after the old entry, so it may move down.
  template <class Nodes>
  void update(const Entry& e, Nodes& nodes) {
    const size_t i = nodes[e.node].heap;
    if (i > 0 && Entry::before(e, heap_[(i - 1) / kArity]))
      siftUp(i, e, nodes);
    else
      siftDown(i, e, nodes);
  }
  /// Removes and returns the first entry (the list must not be empty): the last entry takes
  /// the root's place and moves down.
  template <class Nodes>
  Entry pop(Nodes& nodes) {
    const Entry top = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) siftDown(0, last, nodes);
    return top;
  }

 private:
  static constexpr size_t kArity = 4;
  template <class Nodes>
  void place(size_t i, Entry e, Nodes& nodes) {
    heap_[i] = e;
    nodes[e.node].heap = static_cast<uint32_t>(i);
  }
  template <class Nodes>
  void siftDown(size_t i, Entry e, Nodes& nodes) {
    const size_t n = heap_.size();
    while (true) {
      const size_t first = kArity * i + 1;
      if (first >= n) break;
      const size_t end = first + kArity < n ? first + kArity : n;
      size_t best = first;
      for (size_t k = first + 1; k < end; ++k)
        if (Entry::before(heap_[k], heap_[best])) best = k;
      if (!Entry::before(heap_[best], e)) break;
      place(i, heap_[best], nodes);
      i = best;
    }
    place(i, e, nodes);
  }
  template <class Nodes>
  void siftUp(size_t i, Entry e, Nodes& nodes) {
    while (i > 0) {
      const size_t parent = (i - 1) / kArity;
      if (!Entry::before(e, heap_[parent])) break;
      place(i, heap_[parent], nodes);
      i = parent;
    }
    place(i, e, nodes);
  }
  std::vector<Entry> heap_;
};

/// The open list with lazy deletion (ANYA's: an improved node is pushed again and its stale
/// entries are skipped by the caller): a binary min-heap of entries in Entry::before order, several
/// entries per node allowed. Pops take the hole at the root down to a leaf by the better child
/// and move the last entry up from there (std::pop_heap), about log2 n comparisons a level
/// fewer than sifting the last entry down; with Euclidean keys, ties of f are rare, so one heap
/// serves them.
template <class Entry>
class OpenList {
 public:
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }
  void push(const Entry& e) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  }
  /// Removes and returns the first entry (the list must not be empty).
  Entry pop() {
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    const Entry top = heap_.back();
    heap_.pop_back();
    return top;
  }

 private:
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const { return Entry::before(b, a); }
  };
  std::vector<Entry> heap_;
};

}  // namespace hvg::search_detail
