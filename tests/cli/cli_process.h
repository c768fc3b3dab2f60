#pragma once
// Running the built `squashpose` (SQUASHPOSE_CLI) as a user would, from a
// chosen folder, with stdout and stderr captured (tests/support/process.h).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace squashpose::test {

using CliResult = ProcessResult;
inline std::string quoted(const std::string& s) { return shellQuote(s); }
inline std::string slurp(const std::filesystem::path& p) { return fileText(p); }

/// Runs `squashpose ARGS...` in `cwd`; the captured streams go through files
/// outside `cwd`, so a test can check that nothing else appeared there.
inline CliResult runSquashpose(const std::vector<std::string>& args, const std::filesystem::path& cwd) {
  return runProgram(SQUASHPOSE_CLI, args, cwd);
}

/// A fresh folder for one test, removed afterwards.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("squashpose_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_))
      out.push_back(std::filesystem::relative(e.path(), path_).string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::filesystem::path path_;
};

inline void writeFileForTest(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace squashpose::test
