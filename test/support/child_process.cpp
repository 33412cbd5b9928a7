#include "support/child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <fstream>

namespace hvg::test {

namespace {

void writeAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

[[noreturn]] void runBody(const std::function<int(std::string&)>& body, int fd) {
  std::string report;
  int code = 99;
  try {
    code = body(report);
  } catch (const std::exception& e) {
    report = e.what();
  } catch (...) {
    report = "an exception that is not a std::exception";
  }
  writeAll(fd, report);
  _exit(code);
}

// Reads the child's report until it closes the pipe or the deadline passes; true on EOF.
bool readReport(int fd, std::chrono::steady_clock::time_point deadline, std::string& report) {
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0) continue;  // EINTR
    if (ready == 0) return false;
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) return true;
    report.append(buffer, static_cast<size_t>(n));
  }
}

}  // namespace

ChildOutcome runInChild(const std::function<int(std::string& report)>& body,
                        double timeoutSeconds) {
  ChildOutcome out;
  int fds[2];
  if (pipe(fds) != 0) {
    out.report = "pipe failed";
    return out;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    runBody(body, fds[1]);
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    out.report = "fork failed";
    return out;
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeoutSeconds));
  if (!readReport(fds[0], deadline, out.report)) {
    out.timedOut = true;
    kill(pid, SIGKILL);
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0) {
  }
  if (WIFEXITED(status)) out.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  out.maxRssKiB = usage.ru_maxrss;
  return out;
}

bool limitAddressSpace(size_t extraBytes) {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0;
  if (!(statm >> pages)) return false;
  const auto bytes = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE));
  const rlimit limit{bytes + extraBytes, bytes + extraBytes};
  return setrlimit(RLIMIT_AS, &limit) == 0;
}

int threadCount() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Threads:") {
      int n = 0;
      status >> n;
      return n;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

}  // namespace hvg::test
