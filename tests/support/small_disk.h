#pragma once
// A small tmpfs mounted for one test, to make a disk fill up or turn
// read-only under a writer. Mounting needs root; a test checks mounted() and
// skips when it could not mount.
#include <sys/mount.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace squashpose::test {

/// A tmpfs of `bytes` at `where` (created if missing), unmounted when the
/// object goes.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& where, std::size_t bytes, bool readOnly = false) : where_(where) {
    std::filesystem::create_directories(where);
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    mounted_ = ::mount("tmpfs", where.c_str(), "tmpfs", readOnly ? MS_RDONLY : 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount(where_.c_str());
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  void remountReadOnly() { ::mount("tmpfs", where_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr); }

 private:
  std::filesystem::path where_;
  bool mounted_ = false;
};

}  // namespace squashpose::test
