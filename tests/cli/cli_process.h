#pragma once
// Running the built `squashpose` (SQUASHPOSE_CLI) as a user would, from a
// chosen folder, with stdout and stderr captured.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace squashpose::clitest {

struct CliResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `squashpose ARGS...` in `cwd`; the captured streams go through files
/// outside `cwd`, so a test can check that nothing else appeared there.
inline CliResult runSquashpose(const std::vector<std::string>& args,
                               const std::filesystem::path& cwd) {
  const std::filesystem::path capture =
      std::filesystem::temp_directory_path() / ("squashpose_cli_capture_" + std::to_string(::getpid()));
  // Appended piece by piece: GCC 12 misreports `"literal" + std::string` chains (-Wrestrict).
  std::string command = "cd ";
  command += quoted(cwd.string());
  command += " && ";
  command += quoted(SQUASHPOSE_CLI);
  for (const std::string& a : args) {
    command += ' ';
    command += quoted(a);
  }
  command += " > ";
  command += quoted(capture.string() + ".out");
  command += " 2> ";
  command += quoted(capture.string() + ".err");
  command += " < /dev/null";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(capture.string() + ".out");
  r.err = slurp(capture.string() + ".err");
  std::filesystem::remove(capture.string() + ".out");
  std::filesystem::remove(capture.string() + ".err");
  return r;
}

/// A fresh folder for one test, removed afterwards.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("squashpose_" + name + "_" + std::to_string(::getpid()))) {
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

}  // namespace squashpose::clitest

namespace squashpose::clitest {
inline void writeFileForTest(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace squashpose::clitest
