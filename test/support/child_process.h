// Resource tests run their body in a forked child, so that a hang, a crash or an exhausted limit
// cannot take the test runner down: the parent waits with a timeout and reads what the child
// reported, how it ended and its peak resident set.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace hvg::test {

/// How a body run by runInChild ended.
struct ChildOutcome {
  bool timedOut = false;  ///< still running at the timeout (then killed)
  int exitCode = -1;      ///< the body's return value; -1 if the child did not exit normally
  int signal = 0;         ///< the signal that ended the child, if one did
  std::string report;     ///< what the body wrote to its report
  long maxRssKiB = 0;     ///< the child's peak resident set (getrusage), KiB
};

/// Runs body in a forked child and returns when it exits or after timeoutSeconds (it is then
/// killed). The body fills its report and returns the exit code; an exception escaping it exits
/// with 99 and its message as the report. Call from a single-threaded test only.
ChildOutcome runInChild(const std::function<int(std::string& report)>& body, double timeoutSeconds);

/// Caps this process's address space (RLIMIT_AS) at its current size plus extraBytes; false if
/// the limit could not be set. For children only: sanitizer runtimes need far more.
bool limitAddressSpace(size_t extraBytes);

/// Threads of this process now (/proc/self/status), 0 if unknown.
int threadCount();

}  // namespace hvg::test
