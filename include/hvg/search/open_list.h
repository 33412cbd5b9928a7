// The open list of every search: a 4-ary min-heap with lazy deletion (an improved node is pushed
// again; its stale entries are skipped by the caller when popped). One ordering rule for all
// entry types: smaller f first, then larger g, then the smaller node index.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hvg/search/lattice.h"

namespace hvg::search_detail {

/// A* (weight 1) and JPS: f = g + h and g as exact octile counts, f also as a double to compare
/// fast (compareOctileFiltered).
struct OctileEntry {
  double f;
  double g;
  int32_t fs;
  int32_t fd;
  int32_t gs;
  int32_t gd;
  uint32_t node;

  static OctileEntry make(int32_t gs, int32_t gd, const OctileLength& h, double /*weight*/,
                          uint32_t node) {
    const int32_t fs = gs + static_cast<int32_t>(h.straight);
    const int32_t fd = gd + static_cast<int32_t>(h.diagonal);
    return {fs + fd * kSqrt2, gs + gd * kSqrt2, fs, fd, gs, gd, node};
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

/// Weighted A*: f = g + weight * h as a double (its order is a heuristic choice), g exact.
struct WeightedEntry {
  double f;
  int32_t gs;
  int32_t gd;
  uint32_t node;

  static WeightedEntry make(int32_t gs, int32_t gd, const OctileLength& h, double weight,
                            uint32_t node) {
    return {gs + gd * kSqrt2 + weight * h.value(), gs, gd, node};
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

/// A 4-ary min-heap of entries in Entry::before order.
template <class Entry>
class EntryHeap {
 public:
  const Entry& top() const { return heap_.front(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }

  void push(const Entry& e) {
    size_t i = heap_.size();
    heap_.push_back(e);
    siftUp(i, e);
  }

  /// Removes and returns the first entry (the list must not be empty). The hole left at the
  /// root moves down to a leaf along the better children, then the last entry fills it and
  /// moves up (few steps: it came from the bottom).
  Entry pop() {
    const Entry top = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return top;
    size_t i = 0;
    while (true) {
      const size_t first = kArity * i + 1;
      if (first >= n) break;
      const size_t end = first + kArity < n ? first + kArity : n;
      size_t best = first;
      for (size_t k = first + 1; k < end; ++k)
        if (Entry::before(heap_[k], heap_[best])) best = k;
      heap_[i] = heap_[best];
      i = best;
    }
    siftUp(i, last);
    return top;
  }

 private:
  static constexpr size_t kArity = 4;
  void siftUp(size_t i, const Entry& e) {
    while (i > 0) {
      const size_t parent = (i - 1) / kArity;
      if (!Entry::before(e, heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = e;
  }
  std::vector<Entry> heap_;
};

/// The open list: Entry::before order, with entries whose f equals the f last popped (the
/// common case in A* on a lattice: moving towards the goal keeps f) kept in a second, small
/// heap. pop() takes the better of the two tops, so the order is exactly one heap's.
template <class Entry>
class OpenList {
 public:
  bool empty() const { return level_.empty() && rest_.empty(); }
  size_t size() const { return level_.size() + rest_.size(); }
  void clear() {
    level_.clear();
    rest_.clear();
    havePopped_ = false;
  }
  void push(const Entry& e) {
    if (havePopped_ && Entry::sameF(e, last_))
      level_.push(e);
    else
      rest_.push(e);
  }
  /// Removes and returns the first entry (the list must not be empty).
  Entry pop() {
    const bool fromLevel =
        !level_.empty() && (rest_.empty() || !Entry::before(rest_.top(), level_.top()));
    last_ = fromLevel ? level_.pop() : rest_.pop();
    havePopped_ = true;
    return last_;
  }

 private:
  EntryHeap<Entry> level_;  // f == f of last_
  EntryHeap<Entry> rest_;
  Entry last_{};
  bool havePopped_ = false;
};

}  // namespace hvg::search_detail
