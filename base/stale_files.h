#pragma once
// Leftovers of interrupted writes. writeFileAtomically writes NAME.tmp.<pid>
// beside its destination and a bake stages its files in a folder
// NAME.staging.<pid>; a process killed in the middle leaves them behind. They
// carry the writer's process id, so a later run can tell a dead writer's
// leftovers (removed) from a running one's (left alone). Process ids are of
// this machine: a folder shared by several machines that bake into it at once
// should be cleaned only while none of them runs.
#include <string>
#include <vector>

namespace squashpose {

/// The staging folder name of `name` for this process: "NAME.staging.<pid>".
std::string stagingFolderName(const std::string& name);

/// The journal a staging folder holds once every file in it is complete (see
/// StagingFolder::commit): the files to move into the folder above, one path
/// relative to the staging folder per line.
inline constexpr const char* kStagingJournalName = ".squashpose-commit";

/// Removes from `dir` (not its subfolders) every file NAME.tmp.<pid> and every
/// folder NAME.staging.<pid> whose NAME starts with `prefix` and whose <pid> is
/// no running process, and returns their paths, sorted. A staging folder with
/// a journal was killed while moving its files into place: the files it still
/// holds are moved into `dir` first, so the write is complete. A missing or
/// unreadable `dir` has no leftovers.
std::vector<std::string> removeStaleLeftovers(const std::string& dir, const std::string& prefix = "");

}  // namespace squashpose
