#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "base/error.h"

namespace squashpose {

namespace {

[[noreturn]] void cannotWrite(const std::string& path, int error) {
  throw InputError(path + ": cannot write: " + std::strerror(error));
}

// The descriptor of this process a path names, or -1: /dev/stdout is a link
// to /proc/self/fd/1, /dev/fd/1 a name inside it. Whatever the descriptor is
// open on, the link must stay, and the bytes go through the descriptor itself
// so that they land where the process's other output goes, in order.
int descriptorOf(const std::string& path) {
  namespace fs = std::filesystem;
  // The number of a name inside this process's descriptor folder, or -1.
  auto numberIn = [](const fs::path& named) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(named.parent_path(), ec);
    if (ec || folder != fs::path("/proc/" + std::to_string(::getpid()) + "/fd")) return -1;
    const std::string name = named.filename().string();
    int fd = 0;
    const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), fd);
    return error == std::errc() && end == name.data() + name.size() && fd >= 0 ? fd : -1;
  };
  if (const int fd = numberIn(path); fd >= 0) return fd;
  std::error_code ec;
  if (!fs::is_symlink(path, ec)) return -1;
  const fs::path target = fs::read_symlink(path, ec);
  return !ec && target.is_absolute() ? numberIn(target) : -1;
}

// Where an in-place target's bytes go: a duplicate of the descriptor it
// names, or the device or pipe opened as it is (no truncation, no creation).
int openInPlace(const std::string& path) {
  const int fd = descriptorOf(path);
  return fd >= 0 ? ::fcntl(fd, F_DUPFD_CLOEXEC, 0) : ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
}

// A temporary without a name, for a target written in place: its folder
// (/dev) is no place for a file. Closing it frees it.
int anonymousTemporary() {
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  int fd = ec ? -1 : ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd < 0) fd = ::memfd_create("squashpose-output", MFD_CLOEXEC);
  return fd;
}

// Every byte of `bytes` to `fd` at its current position.
bool writeAll(int fd, const char* data, std::size_t left) {
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Copies the first `size` bytes of `from` into the in-place target `to`.
void copyInto(int from, std::uint64_t size, const std::string& to) {
  const int out = openInPlace(to);
  if (out < 0) cannotWrite(to, errno);
  static constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::string buffer(kChunk, '\0');
  for (std::uint64_t at = 0; at < size;) {
    const ssize_t n = ::pread(from, buffer.data(), std::min<std::uint64_t>(kChunk, size - at), static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || !writeAll(out, buffer.data(), static_cast<std::size_t>(n))) {
      const int error = n == 0 ? EIO : errno;
      ::close(out);
      cannotWrite(to, error);
    }
    at += static_cast<std::uint64_t>(n);
  }
  if (::close(out) != 0) cannotWrite(to, errno);
}

}  // namespace

OutputTarget outputTarget(const std::string& path) {
  if (descriptorOf(path) >= 0) return OutputTarget::InPlace;
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return OutputTarget::Replace;  // missing: created by the rename
  if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return OutputTarget::InPlace;
  if (S_ISBLK(info.st_mode))
    throw InputError(path + ": is a block device; an output is written to a file, a character device or a pipe");
  if (S_ISSOCK(info.st_mode))
    throw InputError(path + ": is a socket; an output is written to a file, a character device or a pipe");
  return OutputTarget::Replace;
}

void placeFile(const std::string& staged, const std::string& target) {
  if (outputTarget(target) == OutputTarget::Replace) {
    if (std::rename(staged.c_str(), target.c_str()) != 0) cannotWrite(target, errno);
    return;
  }
  const int from = ::open(staged.c_str(), O_RDONLY | O_CLOEXEC);
  if (from < 0) cannotWrite(target, errno);
  struct stat info {};
  const bool sized = ::fstat(from, &info) == 0;
  try {
    if (!sized) cannotWrite(target, errno);
    copyInto(from, static_cast<std::uint64_t>(info.st_size), target);
  } catch (...) {
    ::close(from);
    throw;
  }
  ::close(from);
  ::unlink(staged.c_str());
}

// The temporary lives in the destination's directory so rename() stays on
// one file system and is atomic; the pid keeps concurrent writers apart. A
// target written in place gets a temporary without a name instead.
AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (outputTarget(path_) == OutputTarget::InPlace) {
    fd_ = anonymousTemporary();
  } else {
    temp_ = path_ + ".tmp." + std::to_string(::getpid());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) cannotWrite(path_, errno);
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  cannotWrite(path_, error);
}

// Every byte of `bytes` at `offset`: the file is written sequentially by
// write(), so appending and replacing are the same positioned write.
void AtomicFile::putBytes(std::uint64_t offset, std::string_view bytes) {
  if (fd_ < 0) throw InputError(path_ + ": cannot write: the file was already closed");
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::pwrite(fd_, data, left, static_cast<off_t>(offset));
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    data += n;
    offset += static_cast<std::uint64_t>(n);
    left -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::write(std::string_view bytes) {
  putBytes(written_, bytes);
  written_ += bytes.size();
  // Every 8 MB the disk starts on what has come so far, so the writes of a
  // large file overlap the making of its next bytes and commit()'s fsync has
  // only the tail left to wait for.
  startWritebackEvery(std::uint64_t(8) << 20);
}

void AtomicFile::writeAt(std::uint64_t offset, std::string_view bytes) {
  if (offset > written_ || bytes.size() > written_ - offset)
    throw std::logic_error(path_ + ": writeAt past the bytes written");
  putBytes(offset, bytes);
}

void AtomicFile::startWritebackEvery(std::uint64_t bytes) {
  if (fd_ < 0 || written_ - writebackFrom_ < std::max<std::uint64_t>(bytes, 1)) return;
  // A failure here is only a missed head start: fsync reports real errors.
  ::sync_file_range(fd_, static_cast<off_t>(writebackFrom_), static_cast<off_t>(written_ - writebackFrom_),
                    SYNC_FILE_RANGE_WRITE);
  writebackFrom_ = written_;
}

void AtomicFile::startWriteback() { startWritebackEvery(1); }

void AtomicFile::commitInPlace() {
  const int fd = fd_;
  fd_ = -1;
  try {
    copyInto(fd, written_, path_);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

void AtomicFile::commit() {
  if (fd_ < 0) throw InputError(path_ + ": cannot write: the file was already closed");
  if (temp_.empty()) return commitInPlace();
  if (::fsync(fd_) != 0) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 || ::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    throw InputError(path_ + ": cannot write: " + std::strerror(err));
  }
}

}  // namespace squashpose
