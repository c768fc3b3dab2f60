#include "base/stale_files.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/number_text.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;

// The pid after `marker` at the end of `name`, or 0 when the name is not a leftover's.
pid_t leftoverPid(std::string_view name, std::string_view marker) {
  const std::size_t at = name.rfind(marker);
  if (at == std::string_view::npos || at == 0) return 0;
  const std::string_view digits = name.substr(at + marker.size());
  return static_cast<pid_t>(parseInteger(digits, 1, INT_MAX).value_or(0));
}

// EPERM: the process exists but belongs to someone else, so it is running.
bool isRunning(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

// The journal's paths, or nothing when there is no journal or a line could
// leave the folder (absolute, "..": a journal this project did not write).
std::vector<fs::path> journalOf(const fs::path& staging) {
  std::vector<fs::path> files;
  std::ifstream in(staging / kStagingJournalName);
  for (std::string line; in && std::getline(in, line);) {
    const fs::path rel = fs::path(line).lexically_normal();
    if (line.empty() || rel.is_absolute() || rel.empty() || *rel.begin() == "..") return {};
    files.push_back(rel);
  }
  return files;
}

// Moves into `dir` what a dead process's journalled staging folder still holds.
void completeMoves(const fs::path& staging, const fs::path& dir) {
  for (const fs::path& rel : journalOf(staging)) {
    std::error_code ec;
    if (!fs::exists(staging / rel, ec)) continue;  // moved before the process died
    fs::create_directories((dir / rel).parent_path(), ec);
    try {
      placeFile((staging / rel).string(), (dir / rel).string());
    } catch (const InputError&) {
      // Left in the staging folder, which is removed: the old file stays.
    }
  }
}

}  // namespace

std::string stagingFolderName(const std::string& name) { return name + ".staging." + std::to_string(::getpid()); }

std::vector<std::string> removeStaleLeftovers(const std::string& dir, const std::string& prefix) {
  // Found first, dealt with after: completing a staging folder adds files to `dir`.
  std::vector<std::pair<fs::path, bool>> stale;  // path, is a staging folder
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const bool folder = it->is_directory(ec) && !it->is_symlink(ec);
    const pid_t pid = leftoverPid(name, folder ? ".staging." : ".tmp.");
    if (pid != 0 && !isRunning(pid)) stale.emplace_back(it->path(), folder);
  }
  std::vector<std::string> removed;
  for (const auto& [path, folder] : stale) {
    std::error_code removeError;
    if (folder) {
      completeMoves(path, dir);
      fs::remove_all(path, removeError);
    } else {
      fs::remove(path, removeError);
    }
    if (!removeError) removed.push_back(path.string());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace squashpose
