#include "output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "hvg/util/error.h"

namespace hvg::cli {

namespace {

std::string reason(int error) { return std::strerror(error); }

// The permissions a file created now gets: 0666 less the process's umask.
mode_t newFileMode() {
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

}  // namespace

OutputFiles::~OutputFiles() {
  for (const auto& [temporary, target] : staged_) std::remove(temporary.c_str());
}

std::string OutputFiles::stage(const std::string& target) {
  // A device, pipe or socket (/dev/stdout, /dev/null) is written directly; an existing regular
  // file (through its symbolic links) is replaced where it is.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(target, ec);
  const bool exists = std::filesystem::exists(status);
  if (exists && !std::filesystem::is_regular_file(status)) return target;
  std::filesystem::path path(target);
  if (exists) path = std::filesystem::canonical(target, ec);
  if (exists && ec) throw Error("cannot write " + target + ": " + ec.message());
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::string name = (folder / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw Error("cannot write " + target + ": " + reason(errno));
  close(fd);
  staged_.emplace_back(name, path.string());
  return name;
}

std::ofstream OutputFiles::open(const std::string& target) {
  std::ofstream out(stage(target), std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write " + target + ": " + reason(errno));
  return out;
}

void OutputFiles::commit() {
  const mode_t mode = newFileMode();
  while (!staged_.empty()) {
    const auto [temporary, target] = staged_.front();
    if (chmod(temporary.c_str(), mode) != 0 || std::rename(temporary.c_str(), target.c_str()) != 0)
      throw Error("cannot write " + target + ": " + reason(errno));
    staged_.erase(staged_.begin());
  }
}

void closeWritten(std::ofstream& out, const std::string& target) {
  errno = 0;
  out.close();
  if (!out) throw Error("cannot write " + target + ": " + reason(errno ? errno : EIO));
}

void checkStandardOutput() {
  errno = 0;
  std::cout.flush();
  const int flushError = std::fflush(stdout) != 0 ? errno : 0;
  if (!std::cout || flushError != 0 || std::ferror(stdout))
    throw Error("cannot write standard output: " +
                reason(flushError != 0 ? flushError : (errno ? errno : EIO)));
}

}  // namespace hvg::cli
