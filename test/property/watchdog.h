// A watchdog for the property suite: if one check runs longer than the limit (a hang in the
// engine or an oracle), it prints the instance being checked, whole, and aborts the process.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace hvg::test {

class Watchdog {
 public:
  explicit Watchdog(std::chrono::seconds limit);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  /// A check starts; instance is printed if it does not finish in time.
  void start(std::string instance);
  /// The check finished.
  void done();

 private:
  void watch();
  std::chrono::seconds limit_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string instance_;
  std::chrono::steady_clock::time_point since_;
  bool busy_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace hvg::test
