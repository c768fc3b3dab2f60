#include "base/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/memory_limit.h"

namespace squashpose {

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

namespace {

// Closes the descriptor on every way out of readWholeFile.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void tooBig(const std::string& path, std::uint64_t size, std::uint64_t maxBytes) {
  throw InputError(path + ": " + byteSizeText(size) + ", more than such a file can plausibly hold (at most " +
                   byteSizeText(maxBytes) + ")");
}

// A file that grew past the limit while it was read, or a pipe that gives more.
[[noreturn]] void streamTooBig(const std::string& path, std::uint64_t maxBytes, bool pipe) {
  throw InputError(path + ": more than " + byteSizeText(maxBytes) + (pipe ? " from a pipe" : " (it grew while read)") +
                   ", the most such a file can plausibly hold");
}

std::string kindProblem(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISCHR(mode)) return "is a character device, not a file";
  if (S_ISBLK(mode)) return "is a block device, not a file";
  if (S_ISSOCK(mode)) return "is a socket, not a file";
  return "";
}

}  // namespace

std::string notAnInputFile(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return "";
  return kindProblem(info.st_mode);
}

std::string readWholeFile(const std::string& path, std::uint64_t maxBytes) {
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
  if (const std::string problem = kindProblem(info.st_mode); !problem.empty()) throw InputError(path + ": " + problem);
  // A regular file says its size; a pipe says 0 and is read in chunks.
  const bool pipe = !S_ISREG(info.st_mode);
  const std::uint64_t expected = pipe ? 0 : static_cast<std::uint64_t>(info.st_size);
  if (expected > maxBytes) tooBig(path, expected, maxBytes);
  checkMemoryEstimate("reading " + path, expected);
  std::string bytes(expected, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == bytes.size()) {
      // Grown since fstat, or a pipe: both limits still hold.
      if (bytes.size() >= maxBytes) streamTooBig(path, maxBytes, pipe);
      const std::uint64_t grown = std::min<std::uint64_t>(maxBytes, std::max<std::size_t>(4096, 2 * bytes.size()));
      checkMemoryEstimate("reading " + path, grown);
      bytes.resize(grown);
    }
    const ssize_t n = ::read(file.fd, bytes.data() + used, bytes.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": cannot read: " + std::strerror(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  bytes.resize(used);
  return bytes;
}

}  // namespace squashpose
