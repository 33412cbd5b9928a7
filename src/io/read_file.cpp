#include "read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <istream>

#include "hvg/util/error.h"

namespace hvg::io_detail {

namespace {

constexpr size_t kBlock = size_t{1} << 16;

std::string capText(uint64_t maxBytes) {
  return std::to_string(maxBytes) + " bytes, the most a " +
         std::string(maxBytes == kMaxYamlFileBytes ? "map_server YAML file"
                                                   : "map, image or scenario file") +
         " may have";
}

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

// Reads the next block into out, within its capacity when it has room (a regular file is read
// into its reserved size), else growing it, but never past `most` bytes; returns how many bytes
// were read, 0 at the end of the file.
size_t readSome(int fd, std::string& out, size_t most, const std::string& path) {
  const size_t old = out.size();
  if (out.capacity() == old) out.reserve(std::min(std::max(2 * old, kBlock), most));
  const size_t n = std::min(out.capacity() - old, kBlock);
  out.resize(old + n);
  ssize_t got = 0;
  do {
    got = read(fd, out.data() + old, n);
  } while (got < 0 && errno == EINTR);
  if (got < 0) {
    const int e = errno;
    out.resize(old);
    throw ParseError(path, 0, std::string("cannot read file: ") + std::strerror(e));
  }
  out.resize(old + static_cast<size_t>(got));
  return static_cast<size_t>(got);
}

}  // namespace

std::string readWholeFile(const std::string& path, uint64_t maxBytes, RefusesStart refusesStart) {
  Descriptor file{open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0)
    throw ParseError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  struct stat info {};
  if (fstat(file.fd, &info) != 0)
    throw ParseError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw ParseError(path, 0, "cannot open file: it is a directory");
  const bool regular = S_ISREG(info.st_mode);
  if (regular && static_cast<uint64_t>(info.st_size) > maxBytes)
    throw ParseError(path, 0,
                     "file of " + std::to_string(info.st_size) + " bytes is larger than " +
                         capText(maxBytes) + "; refused before reading it");
  // One byte more than the cap is enough to know a file is too large.
  const size_t most = static_cast<size_t>(maxBytes) + 1;
  std::string bytes;
  if (regular) bytes.reserve(static_cast<size_t>(info.st_size) + 1);  // + 1: the end is seen
  // The first block, at least 8 bytes unless the file is shorter, shows what the file is.
  while (bytes.size() < 8 && readSome(file.fd, bytes, most, path) > 0) {
  }
  if (refusesStart && refusesStart(bytes)) return bytes;
  while (readSome(file.fd, bytes, most, path) > 0)
    if (bytes.size() > maxBytes)
      throw ParseError(path, 0,
                       "more than " + capText(maxBytes) + " read from this " +
                           (regular ? "growing file" : "pipe or device") + "; refused");
  return bytes;
}

std::string readWholeStream(std::istream& in, const std::string& sourceName, uint64_t maxBytes) {
  std::string bytes;
  char block[kBlock];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    bytes.append(block, static_cast<size_t>(in.gcount()));
    if (bytes.size() > maxBytes)
      throw ParseError(sourceName, 0, "more than " + capText(maxBytes) + " read; refused");
  }
  if (in.bad()) throw ParseError(sourceName, 0, "cannot read stream");
  return bytes;
}

}  // namespace hvg::io_detail
