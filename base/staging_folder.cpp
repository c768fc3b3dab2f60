#include "base/staging_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/file_io.h"
#include "base/stale_files.h"

namespace squashpose {

namespace fs = std::filesystem;

namespace {

StagingStepObserver stepObserver = nullptr;

void reach(StagingStep step) {
  if (stepObserver) stepObserver(step);
}

}  // namespace

void setStagingStepObserver(StagingStepObserver observer) { stepObserver = observer; }

StagingFolder::StagingFolder(const fs::path& outDir, const std::string& name) : outDir_(outDir) {
  std::error_code ec;
  for (fs::path p = fs::absolute(outDir, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    createdTop_ = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(outDir_, ec);
  if (ec) throw InputError(outDir_.string() + ": cannot create the output folder: " + ec.message());
  removed_ = removeStaleLeftovers(outDir_.string(), name);
  staging_ = outDir_ / stagingFolderName(name);
  fs::remove_all(staging_, ec);  // only a leftover of a dead process can have this process's id
  if (!fs::create_directory(staging_, ec) || ec) {
    const std::string reason = ec ? ec.message() : "it exists";
    fs::path top = createdTop_;
    createdTop_.clear();
    if (!top.empty()) fs::remove(top, ec);
    throw InputError(outDir_.string() + ": cannot write into the output folder: " + reason);
  }
  reach(StagingStep::Created);
}

StagingFolder::~StagingFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
  if (committed_ || createdTop_.empty()) return;
  // Remove what the constructor created, innermost first, each only if empty.
  const fs::path top = fs::absolute(createdTop_, ec);
  for (fs::path p = fs::absolute(outDir_, ec); !p.empty(); p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == top || p == p.parent_path()) break;
  }
}

std::string StagingFolder::finalPath(const std::string& staged) const {
  return (outDir_ / fs::path(staged).lexically_relative(staging_)).string();
}

std::string StagingFolder::inFinalTerms(std::string message) const {
  const std::string from = (staging_ / "").string();
  const std::string to = outDir_ == "." ? std::string() : (outDir_ / "").string();
  for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
    message.replace(at, from.size(), to);
  return message;
}

// One file needs no journal: its rename is all or nothing by itself.
void StagingFolder::writeJournal(const std::vector<std::string>& staged) {
  std::string journal;
  for (const std::string& file : staged) journal += fs::path(file).lexically_relative(staging_).generic_string() + "\n";
  try {
    writeFileAtomically((staging_ / kStagingJournalName).string(), journal);
  } catch (const InputError& e) {
    // The journal is no file the user asked for: the folder is named instead.
    const std::string message = e.what();
    const std::size_t reason = message.find(": ");
    throw InputError(outDir_.string() + (reason == std::string::npos ? ": " + message : message.substr(reason)));
  }
  reach(StagingStep::Journalled);
}

std::vector<std::string> StagingFolder::commit(const std::vector<std::string>& staged) {
  reach(StagingStep::Staged);
  if (staged.size() > 1) writeJournal(staged);
  // A target no file may go to is refused before anything is moved.
  for (const std::string& file : staged) outputTarget(finalPath(file));
  std::vector<std::string> moved;
  moved.reserve(staged.size());
  for (const std::string& file : staged) {
    const fs::path target = finalPath(file);
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    placeFile(file, target.string());
    moved.push_back(target.string());
    reach(StagingStep::Moved);
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  return moved;
}

}  // namespace squashpose
