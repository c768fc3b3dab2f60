#pragma once
// A file written in pieces with writeFileAtomically's guarantees (file_io.h),
// so a large file need not first be assembled in memory: the pieces go to a
// temporary beside the destination as they come, and commit() flushes it and
// renames it over the destination. A file destroyed before commit() (an
// exception while the pieces were being made) removes its temporary and leaves
// the destination as it was.
#include <cstdint>
#include <string>
#include <string_view>

namespace squashpose {

class AtomicFile {
 public:
  /// Opens the temporary. Throws InputError naming `path` if it cannot.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends `bytes`. Throws InputError naming the path (disk full, …); the
  /// temporary is then removed and the file cannot be written further.
  void write(std::string_view bytes);
  /// Replaces bytes already written, from `offset` on (a header whose content
  /// is known only once the rest is written). Throws std::logic_error when the
  /// range goes past bytesWritten(), InputError as write() does.
  void writeAt(std::uint64_t offset, std::string_view bytes);
  /// Asks the disk to start writing the bytes so far, without waiting (write()
  /// does so by itself every few megabytes): a caller that commits later, or
  /// on another thread, has less left to wait for.
  void startWriteback();
  /// Flushes the temporary to disk and renames it over the destination.
  /// Throws InputError naming the path; the temporary is removed.
  void commit();
  std::uint64_t bytesWritten() const { return written_; }

 private:
  [[noreturn]] void fail(int error);
  void putBytes(std::uint64_t offset, std::string_view bytes);
  void startWritebackEvery(std::uint64_t bytes);
  std::string path_;
  std::string temp_;
  int fd_ = -1;
  std::uint64_t written_ = 0;
  std::uint64_t writebackFrom_ = 0;  ///< bytes before this were handed to the disk
};

}  // namespace squashpose
