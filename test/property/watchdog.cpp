#include "watchdog.h"

#include <cstdlib>
#include <iostream>

namespace hvg::test {

Watchdog::Watchdog(std::chrono::seconds limit) : limit_(limit), thread_([this] { watch(); }) {}

Watchdog::~Watchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Watchdog::start(std::string instance) {
  std::lock_guard<std::mutex> lock(mutex_);
  instance_ = std::move(instance);
  since_ = std::chrono::steady_clock::now();
  busy_ = true;
}

void Watchdog::done() {
  std::lock_guard<std::mutex> lock(mutex_);
  busy_ = false;
}

void Watchdog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(500));
    if (busy_ && std::chrono::steady_clock::now() - since_ > limit_) {
      std::cerr << "WATCHDOG: a check did not finish within " << limit_.count()
                << " s (a hang); the instance:\n"
                << instance_ << std::endl;
      std::abort();
    }
  }
}

}  // namespace hvg::test
