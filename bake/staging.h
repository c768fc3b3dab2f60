#pragma once
// All-or-nothing output for a bake: every file goes into a staging folder
// inside the output folder (same file system, so moving is a rename), and is
// moved to its final name only when every file has been written. A bake that
// fails leaves the output folder as it was: the staging folder, and the output
// folder itself when the bake created it, are removed.
#include <filesystem>
#include <string>
#include <vector>

namespace squashpose::bake {

class StagingFolder {
 public:
  /// Creates `outDir` when missing, removes the stale leftovers of earlier
  /// bakes of `name` whose process is gone (removeStaleLeftovers), then creates
  /// `outDir/NAME.staging.<pid>`. Throws InputError naming the folder.
  StagingFolder(const std::filesystem::path& outDir, const std::string& name);
  /// Without commit(): removes the staging folder and the folders the
  /// constructor created (if empty).
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  /// Where the files are written until commit().
  const std::filesystem::path& path() const { return staging_; }
  /// Leftovers the constructor removed.
  const std::vector<std::string>& removedLeftovers() const { return removed_; }

  /// Moves each of `staged` (paths inside path()) into the output folder under
  /// the same file name, in order, removes the staging folder and returns the
  /// final paths. Throws InputError naming a file that cannot be moved.
  std::vector<std::string> commit(const std::vector<std::string>& staged);

 private:
  std::filesystem::path outDir_;
  std::filesystem::path staging_;
  std::filesystem::path createdTop_;  ///< highest folder the constructor created, or empty
  std::vector<std::string> removed_;
  bool committed_ = false;
};

}  // namespace squashpose::bake
