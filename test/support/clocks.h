// CPU time of the calling thread and wall time, for tests that bound how soon a call returns. A
// bound on the thread's CPU time holds on a loaded machine (which delays only the wall clock);
// a wall-clock bound far above it catches a call that waits instead of working.
#pragma once

#include <time.h>

#include <chrono>

namespace hvg {
namespace test {

/// CPU time of this thread and wall time, in milliseconds, from construction.
class Clocks {
 public:
  Clocks() : cpu0_(cpu()), wall0_(std::chrono::steady_clock::now()) {}
  double cpuMs() const { return cpu() - cpu0_; }
  double wallMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0_)
        .count();
  }

 private:
  static double cpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
  double cpu0_;
  std::chrono::steady_clock::time_point wall0_;
};

/// How much slower the sanitizer builds run (bounds on CPU time are multiplied by it).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kSanitizerSlowdown = 4.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr double kSanitizerSlowdown = 4.0;
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif

/// Far above any bound of these tests: a call that takes longer waits instead of working.
constexpr double kHangMs = 5000.0;

}  // namespace test
}  // namespace hvg
