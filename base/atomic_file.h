#pragma once
// A file written in pieces with writeFileAtomically's guarantees (file_io.h),
// so a large file need not first be assembled in memory: the pieces go to a
// temporary beside the destination as they come, and commit() flushes it and
// renames it over the destination. A file destroyed before commit() (an
// exception while the pieces were being made) removes its temporary and leaves
// the destination as it was.
//
// An existing destination that is not a regular file is never renamed over
// (as root that would turn /dev/null into a file): a character device or a
// named pipe (/dev/null, /dev/stdout, a FIFO) is written in place at commit(),
// as cp does, from a temporary outside its folder; a block device or a socket
// is refused by name. outputTarget() says which, for every writer of files.
#include <cstdint>
#include <string>
#include <string_view>

namespace squashpose {

/// How a file is put at an output path. Replace: the path is missing, a
/// regular file, a folder (the rename then fails and says so) or a link to
/// one of them; the complete file is renamed over it. InPlace: a character
/// device or a FIFO, or a descriptor of this process (/dev/stdout, /dev/fd/N,
/// /proc/self/fd/N, whatever they are open on); the complete file is written
/// into it, a descriptor's bytes through the descriptor itself.
enum class OutputTarget { Replace, InPlace };
/// What `path` is now. Throws InputError "PATH: is a block device (…)" or
/// "… a socket …" for a target no file may be written to.
OutputTarget outputTarget(const std::string& path);

/// Puts the complete file `staged` at `target` as outputTarget(target) says:
/// renamed over it, or copied into it and then removed. Throws InputError
/// naming `target`.
void placeFile(const std::string& staged, const std::string& target);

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
  void commitInPlace();
  std::string path_;
  std::string temp_;  ///< empty for an in-place target: the temporary has no name
  int fd_ = -1;
  std::uint64_t written_ = 0;
  std::uint64_t writebackFrom_ = 0;  ///< bytes before this were handed to the disk
};

}  // namespace squashpose
