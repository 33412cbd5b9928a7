// The per-query node memory of every search: one slot per node, sized once per grid, marked with
// a generation stamp so that a new query starts without touching the slots of the last one.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "hvg/util/cxx_standard.h"

namespace hvg::search_detail {

/// Slots of Payload, each unseen, open or closed in the current query, with a 4-bit tag the search
/// may use (A* keeps the direction a node was entered by there). The memory comes zeroed from
/// calloc, so pages of nodes a query never reaches are never made resident.
template <class Payload>
class StampedNodes {
  static_assert(std::is_trivially_copyable<Payload>::value, "slots are zero-initialised memory");

 public:
  /// n slots, all unseen; the memory of the previous size is released.
  void resize(size_t n) {
    slots_.reset(static_cast<Slot*>(std::calloc(n == 0 ? 1 : n, sizeof(Slot))));
    if (!slots_) throw std::bad_alloc();
    size_ = n;
    generation_ = 0;
  }
  size_t size() const { return size_; }

  /// Starts a query: every slot becomes unseen.
  void nextQuery() {
    if (generation_ + 1 >= kMaxGeneration) {
      std::memset(static_cast<void*>(slots_.get()), 0, size_ * sizeof(Slot));
      generation_ = 0;
    }
    ++generation_;
  }

  Payload& operator[](uint32_t id) { return slots_[id].payload; }
  const Payload& operator[](uint32_t id) const { return slots_[id].payload; }
  bool isOpen(uint32_t id) const { return (slots_[id].word >> 4) == 2 * generation_; }
  bool isClosed(uint32_t id) const { return (slots_[id].word >> 4) == 2 * generation_ + 1; }
  bool isSeen(uint32_t id) const { return (slots_[id].word >> 5) == generation_; }
  uint8_t tag(uint32_t id) const { return static_cast<uint8_t>(slots_[id].word & 15U); }
  void setOpen(uint32_t id, uint8_t tag) { slots_[id].word = (2 * generation_) << 4 | (tag & 15U); }
  void setClosed(uint32_t id) {
    slots_[id].word = (2 * generation_ + 1) << 4 | (slots_[id].word & 15U);
  }

 private:
  struct Slot {
    Payload payload;
    uint32_t word;  // (2 * generation, + 1 when closed) << 4 | tag; 0: never seen
  };
  struct Free {
    void operator()(Slot* p) const { std::free(p); }
  };
  static constexpr uint32_t kMaxGeneration = uint32_t{1} << 27;  // 2 * generation + 1 < 2^28

  std::unique_ptr<Slot[], Free> slots_;
  size_t size_ = 0;
  uint32_t generation_ = 0;
};

/// A double per slot, each unset or set in the current query, 12 bytes a slot (the value and a
/// generation stamp, packed without padding; StampedNodes<double> takes 16). Zeroed by calloc, so
/// pages of slots a query never reaches are never made resident. ANYA's root history.
class StampedDoubles {
 public:
  /// n slots, all unset; the memory of the previous size is released.
  void resize(size_t n) {
    bytes_.reset(static_cast<unsigned char*>(std::calloc(n == 0 ? 1 : n, kSlot)));
    if (!bytes_) throw std::bad_alloc();
    size_ = n;
    generation_ = 0;
  }
  size_t size() const { return size_; }
  /// Starts a query: every slot becomes unset.
  void nextQuery() {
    if (++generation_ == 0) {
      std::memset(bytes_.get(), 0, size_ * kSlot);
      generation_ = 1;
    }
  }
  bool isSet(size_t i) const { return stamp(i) == generation_; }
  /// The value of a set slot.
  double get(size_t i) const {
    double v;
    std::memcpy(&v, bytes_.get() + i * kSlot, sizeof v);
    return v;
  }
  void set(size_t i, double v) {
    std::memcpy(bytes_.get() + i * kSlot, &v, sizeof v);
    std::memcpy(bytes_.get() + i * kSlot + sizeof v, &generation_, sizeof generation_);
  }

 private:
  static constexpr size_t kSlot = sizeof(double) + sizeof(uint32_t);
  uint32_t stamp(size_t i) const {
    uint32_t g;
    std::memcpy(&g, bytes_.get() + i * kSlot + sizeof(double), sizeof g);
    return g;
  }
  struct Free {
    void operator()(unsigned char* p) const { std::free(p); }
  };
  std::unique_ptr<unsigned char[], Free> bytes_;
  size_t size_ = 0;
  uint32_t generation_ = 0;
};

/// Append-only storage in blocks of 2^kLog2Block elements: growing never copies (a vector's
/// doubling keeps the old and the new array at once), and clear() keeps the blocks for the next
/// query.
template <class T, int kLog2Block = 14>
class BlockPool {
 public:
  size_t size() const { return size_; }
  void clear() { size_ = 0; }
  void push(const T& value) {
    if ((size_ >> kLog2Block) == blocks_.size()) blocks_.emplace_back(new T[kBlock]);
    (*this)[size_++] = value;
  }
  T& operator[](size_t i) { return blocks_[i >> kLog2Block][i & (kBlock - 1)]; }
  const T& operator[](size_t i) const { return blocks_[i >> kLog2Block][i & (kBlock - 1)]; }

 private:
  static constexpr size_t kBlock = size_t{1} << kLog2Block;
  std::vector<std::unique_ptr<T[]>> blocks_;
  size_t size_ = 0;
};

}  // namespace hvg::search_detail
