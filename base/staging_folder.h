#pragma once
// All-or-nothing output of several files (a bake's, a scene and its sculpts):
// every file goes into a staging folder inside the output folder (same file
// system, so moving is a rename), and is moved to its final name only when
// every file has been written. A write that fails leaves the output folder as
// it was: the staging folder, and the output folder itself when it was created
// for this write, are removed.
//
// The moves of several files are journalled: before the first one, commit()
// writes the list of files to move into the staging folder
// (kStagingJournalName). A process killed before the journal leaves a staging
// folder that the next write of the name (or `squashpose clean`) removes;
// killed after it, one that they complete, moving the rest into place. Either
// way what a reader finds once the leftovers are dealt with is all the old
// files or all the new ones. A single file needs no journal: its one rename
// is all or nothing by itself. A final name that is a device or a pipe is
// written in place rather than renamed over (placeFile, atomic_file.h).
#include <filesystem>
#include <string>
#include <vector>

namespace squashpose {

class StagingFolder {
 public:
  /// Creates `outDir` when missing, deals with the leftovers of earlier writes
  /// of `name` whose process is gone (removeStaleLeftovers), then creates
  /// `outDir/NAME.staging.<pid>`. Throws InputError naming the folder.
  StagingFolder(const std::filesystem::path& outDir, const std::string& name);
  /// Without commit(): removes the staging folder and the folders the
  /// constructor created (if empty).
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  /// Where the files are written until commit().
  const std::filesystem::path& path() const { return staging_; }
  /// Leftovers the constructor removed or completed.
  const std::vector<std::string>& removedLeftovers() const { return removed_; }

  /// Where the staged file `staged` (a path inside path()) ends up: the same
  /// path relative to the output folder.
  std::string finalPath(const std::string& staged) const;
  /// `message` with every path inside the staging folder replaced by its final
  /// path, so an error names the file the user asked for.
  std::string inFinalTerms(std::string message) const;

  /// Writes the journal (for more than one file), then moves each of
  /// `staged` (paths inside path(), possibly in subfolders of it) to
  /// finalPath(), in order, removes the staging folder and returns the final
  /// paths. Throws InputError naming the final path of a file that cannot be
  /// moved.
  std::vector<std::string> commit(const std::vector<std::string>& staged);

 private:
  void writeJournal(const std::vector<std::string>& staged);

  std::filesystem::path outDir_;
  std::filesystem::path staging_;
  std::filesystem::path createdTop_;  ///< highest folder the constructor created, or empty
  std::vector<std::string> removed_;
  bool committed_ = false;
};

/// The points of a staged write at which a process can be stopped, in order.
enum class StagingStep {
  Created,     ///< the staging folder exists, nothing is written in it yet
  Staged,      ///< every file is in the staging folder, no journal yet
  Journalled,  ///< the journal is written, nothing is moved yet (several files only)
  Moved,       ///< one more file moved into place (once per file)
};
/// Called at every StagingStep of every staged write of this process (nullptr:
/// none). For tests that stop the process at each point and kill it there.
using StagingStepObserver = void (*)(StagingStep);
void setStagingStepObserver(StagingStepObserver observer);

}  // namespace squashpose
