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

}  // namespace

std::string readWholeFile(const std::string& path, std::uint64_t maxBytes) {
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw InputError(path + ": is a folder, not a file");
  // A regular file says its size; a pipe or device says 0 and is read in chunks.
  const std::uint64_t expected = S_ISREG(info.st_mode) ? static_cast<std::uint64_t>(info.st_size) : 0;
  if (expected > maxBytes) tooBig(path, expected, maxBytes);
  checkMemoryEstimate("reading " + path, expected);
  std::string bytes(expected, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == bytes.size()) {
      // Grown since fstat, or not a regular file: the limit still holds.
      if (bytes.size() >= maxBytes) tooBig(path, bytes.size() + 1, maxBytes);
      bytes.resize(std::min<std::uint64_t>(maxBytes, std::max<std::size_t>(4096, 2 * bytes.size())));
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
