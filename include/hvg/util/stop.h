// When a long call should give up early: never (the default), at a deadline, or when a caller's
// callback says so (an OMPL PlannerTerminationCondition, a flag set by another thread).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <utility>

#include "hvg/util/cxx_standard.h"

namespace hvg {

/// A stop condition, checked by searches and the HVG engine between their steps, so that a call
/// returns soon after it fires. Once it has fired it stays fired. Not thread-safe: one call (one
/// thread) uses it at a time; the callback itself may read state that other threads set.
class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;  ///< the clock of deadlines

  /// Never fires.
  StopCondition() = default;
  /// Fires once \p fired returns true (an empty function never fires).
  explicit StopCondition(std::function<bool()> fired) : fired_(std::move(fired)) {}

  /// Fires at \p deadline.
  static StopCondition at(Clock::time_point deadline) {
    StopCondition s;
    s.deadline_ = deadline;
    s.hasDeadline_ = true;
    return s;
  }
  /// Fires \p seconds from now (at once if seconds <= 0).
  static StopCondition after(double seconds) {
    return at(Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }

  /// This condition can never fire (the default): callers may skip their checks.
  bool never() const { return !hasDeadline_ && !fired_; }

  /// Whether the condition has fired (asks the clock and the callback).
  bool operator()() const {
    if (stopped_) return true;
    if (never()) return false;
    stopped_ = (hasDeadline_ && Clock::now() >= deadline_) || (fired_ && fired_());
    return stopped_;
  }

  /// As operator(), but asks the clock and the callback only on the first call and every
  /// \p every calls after it (a power of two), for loops whose steps take well under a
  /// microsecond.
  bool poll(uint32_t every = 64) const {
    if (stopped_) return true;
    if (never() || (calls_++ & (every - 1)) != 0) return false;
    return (*this)();
  }

  /// Whether the condition was found fired by an earlier check (no new check).
  bool stopped() const { return stopped_; }

 private:
  std::function<bool()> fired_;
  Clock::time_point deadline_{};
  bool hasDeadline_ = false;
  mutable bool stopped_ = false;
  mutable uint32_t calls_ = 0;
};

}  // namespace hvg
