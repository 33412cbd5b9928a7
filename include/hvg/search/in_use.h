// One call at a time per search object: every search() marks its object busy for the call and
// throws hvg::Error if another call on the same object is running (docs/concurrency.md), instead
// of two threads corrupting the object's reused memory.
#pragma once

#include <atomic>
#include <string>

#include "hvg/util/error.h"

namespace hvg::search_detail {

/// Whether a search object is inside search(); one per object.
class InUseFlag {
 public:
  InUseFlag() = default;
  InUseFlag(const InUseFlag&) = delete;
  InUseFlag& operator=(const InUseFlag&) = delete;

 private:
  friend class InUseGuard;
  std::atomic<bool> busy_{false};
};

/// Sets the flag for its lifetime (one search() call); throws hvg::Error naming the search if
/// the flag was already set, leaving it to the call that set it.
class InUseGuard {
 public:
  InUseGuard(InUseFlag& flag, const char* searchName) : flag_(flag) {
    if (flag_.busy_.exchange(true, std::memory_order_acquire))
      throw Error(std::string(searchName) +
                  ": search() called while another call on the same search object is running; "
                  "a search object serves one call at a time (one object per thread, "
                  "docs/concurrency.md)");
  }
  ~InUseGuard() { flag_.busy_.store(false, std::memory_order_release); }
  InUseGuard(const InUseGuard&) = delete;
  InUseGuard& operator=(const InUseGuard&) = delete;

 private:
  InUseFlag& flag_;
};

}  // namespace hvg::search_detail
