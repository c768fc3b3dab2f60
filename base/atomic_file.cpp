#include "base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "base/error.h"

namespace squashpose {

// The temporary lives in the destination's directory so rename() stays on
// one file system and is atomic; the pid keeps concurrent writers apart.
AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_(path_ + ".tmp." + std::to_string(::getpid())) {
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFile::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temp_.c_str());
  throw InputError(path_ + ": cannot write: " + std::strerror(error));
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

void AtomicFile::commit() {
  if (fd_ < 0) throw InputError(path_ + ": cannot write: the file was already closed");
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
