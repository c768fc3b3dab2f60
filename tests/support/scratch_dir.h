#pragma once
// A test's scratch folder, for a test whose folder outlives a scope (a
// fixture's, a helper's return value; tests/cli's ScratchFolder is the scoped
// one): under the system temp folder, named for the test and for the process,
// so that two suites running at once on one machine (two checkouts, two build
// types) never share one. Emptied when made; removed when the process ends,
// unless a test of the process failed, so that its files are there to look at.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace squashpose::test {

namespace detail {

/// The folders this process made, removed when it ends.
class ScratchFolders {
 public:
  ~ScratchFolders() {
    const ::testing::UnitTest* run = ::testing::UnitTest::GetInstance();
    if (run != nullptr && run->Failed()) return;
    std::error_code ignored;
    for (const auto& dir : made_) std::filesystem::remove_all(dir, ignored);
  }
  void add(const std::filesystem::path& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    made_.push_back(dir);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> made_;
};

inline ScratchFolders& scratchFolders() {
  static ScratchFolders folders;
  return folders;
}

}  // namespace detail

/// An empty folder of this process's own for the scratch files of `name`.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("squashpose-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  detail::scratchFolders().add(dir);
  return dir;
}

}  // namespace squashpose::test
