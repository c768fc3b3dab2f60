// Staged writes (base/staging_folder.h): nothing reaches the output folder
// before commit(); an error names the final path; the leftovers of a process
// killed before its journal are removed, those of one killed while moving
// its files are completed, and a journal naming anything outside its folder
// moves nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <vector>

#include "base/file_io.h"
#include "base/stale_files.h"
#include "base/staging_folder.h"
#include "support/fifo_reader.h"
#include "support/scratch_dir.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;

// A pid no process has: above any pid_max Linux allows (2^22).
const std::string kDeadPid = "2147483000";

fs::path scratch(const std::string& name) { return test::scratchDir("staging-" + name); }

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::string text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().lexically_relative(dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<StagingStep> steps;
void record(StagingStep step) { steps.push_back(step); }

TEST(StagingFolder, FilesReachTheFolderOnlyOnCommitInSubfoldersToo) {
  const fs::path dir = scratch("commit");
  put(dir / "a.txt", "old a\n");
  steps.clear();
  setStagingStepObserver(record);
  {
    StagingFolder staging(dir, "a");
    writeFileAtomically((staging.path() / "a.txt").string(), "new a\n");
    fs::create_directories(staging.path() / "sub");
    writeFileAtomically((staging.path() / "sub" / "b.txt").string(), "new b\n");
    EXPECT_EQ(text(dir / "a.txt"), "old a\n");
    EXPECT_EQ(staging.finalPath((staging.path() / "sub" / "b.txt").string()), (dir / "sub" / "b.txt").string());
    const std::vector<std::string> moved =
        staging.commit({(staging.path() / "a.txt").string(), (staging.path() / "sub" / "b.txt").string()});
    EXPECT_EQ(moved, (std::vector<std::string>{(dir / "a.txt").string(), (dir / "sub" / "b.txt").string()}));
  }
  setStagingStepObserver(nullptr);
  EXPECT_EQ(names(dir), (std::vector<std::string>{"a.txt", "sub", "sub/b.txt"}));
  EXPECT_EQ(text(dir / "a.txt"), "new a\n");
  EXPECT_EQ(text(dir / "sub" / "b.txt"), "new b\n");
  EXPECT_EQ(steps, (std::vector<StagingStep>{StagingStep::Created, StagingStep::Staged, StagingStep::Journalled,
                                             StagingStep::Moved, StagingStep::Moved}));
}

// One file is moved by one rename, all or nothing: no journal is written.
fs::path journalOf;
bool journalSeenAtMove = false;
void recordJournal(StagingStep step) {
  steps.push_back(step);
  if (step == StagingStep::Moved) journalSeenAtMove = fs::exists(journalOf / kStagingJournalName);
}

TEST(StagingFolder, OneFileIsMovedWithoutAJournal) {
  const fs::path dir = scratch("one-file");
  put(dir / "a.txt", "old a\n");
  steps.clear();
  setStagingStepObserver(recordJournal);
  {
    StagingFolder staging(dir, "a");
    journalOf = staging.path();
    writeFileAtomically((staging.path() / "a.txt").string(), "new a\n");
    EXPECT_EQ(staging.commit({(staging.path() / "a.txt").string()}),
              std::vector<std::string>{(dir / "a.txt").string()});
  }
  setStagingStepObserver(nullptr);
  EXPECT_FALSE(journalSeenAtMove);
  EXPECT_EQ(steps, (std::vector<StagingStep>{StagingStep::Created, StagingStep::Staged, StagingStep::Moved}));
  EXPECT_EQ(names(dir), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(text(dir / "a.txt"), "new a\n");
}

// A final name that is a FIFO (or a link to /dev/null) is written into, never
// renamed over: the bake's files land where the user pointed them.
TEST(StagingFolder, AFinalNameThatIsAPipeOrADeviceIsWrittenInPlace) {
  const fs::path dir = scratch("in-place");
  ASSERT_EQ(::mkfifo((dir / "a.txt").c_str(), 0600), 0);
  fs::create_symlink("/dev/null", dir / "b.txt");
  std::future<std::string> read = test::readFifo(dir / "a.txt", 14);
  {
    StagingFolder staging(dir, "a");
    writeFileAtomically((staging.path() / "a.txt").string(), "into the pipe\n");
    writeFileAtomically((staging.path() / "b.txt").string(), "discarded\n");
    staging.commit({(staging.path() / "a.txt").string(), (staging.path() / "b.txt").string()});
  }
  EXPECT_EQ(read.get(), "into the pipe\n");
  EXPECT_TRUE(fs::is_fifo(dir / "a.txt"));
  EXPECT_TRUE(fs::is_symlink(dir / "b.txt"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(names(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(StagingFolder, WithoutCommitTheFolderIsAsItWas) {
  const fs::path dir = scratch("abandon");
  put(dir / "a.txt", "old a\n");
  {
    StagingFolder staging(dir / "new" / "out", "a");
    writeFileAtomically((staging.path() / "a.txt").string(), "new a\n");
  }
  EXPECT_EQ(names(dir), std::vector<std::string>{"a.txt"});
}

TEST(StagingFolder, ErrorsNameTheFinalPath) {
  const fs::path dir = scratch("terms");
  StagingFolder staging(dir, "ball");
  const std::string staged = (staging.path() / "ball_0002.obj").string();
  EXPECT_EQ(staging.inFinalTerms(staged + ": cannot write: No space left on device"),
            (dir / "ball_0002.obj").string() + ": cannot write: No space left on device");
  EXPECT_EQ(staging.inFinalTerms("elsewhere.obj: bad"), "elsewhere.obj: bad");
}

TEST(StaleLeftovers, ADeadWriteBeforeItsJournalIsRemoved) {
  const fs::path dir = scratch("no-journal");
  put(dir / "ball.json", "old scene\n");
  const fs::path dead = dir / ("ball.staging." + kDeadPid);
  put(dead / "ball.json", "new scene\n");
  EXPECT_EQ(removeStaleLeftovers(dir.string(), "ball"), std::vector<std::string>{dead.string()});
  EXPECT_EQ(names(dir), std::vector<std::string>{"ball.json"});
  EXPECT_EQ(text(dir / "ball.json"), "old scene\n");
}

TEST(StaleLeftovers, ADeadWriteKilledWhileMovingIsCompleted) {
  const fs::path dir = scratch("journal");
  put(dir / "ball.json", "old scene\n");
  put(dir / "squash.obj", "new squash\n");  // moved before the process died
  const fs::path dead = dir / ("ball.staging." + kDeadPid);
  put(dead / "sculpts" / "new.obj", "new sculpt\n");
  put(dead / "ball.json", "new scene\n");
  put(dead / kStagingJournalName, "squash.obj\nsculpts/new.obj\nball.json\n");
  EXPECT_EQ(removeStaleLeftovers(dir.string(), "ball"), std::vector<std::string>{dead.string()});
  EXPECT_EQ(names(dir), (std::vector<std::string>{"ball.json", "sculpts", "sculpts/new.obj", "squash.obj"}));
  EXPECT_EQ(text(dir / "ball.json"), "new scene\n");
  EXPECT_EQ(text(dir / "sculpts" / "new.obj"), "new sculpt\n");
}

TEST(StaleLeftovers, AJournalNamingFilesOutsideItsFolderMovesNothing) {
  const fs::path dir = scratch("outside");
  const fs::path dead = dir / "out" / ("ball.staging." + kDeadPid);
  put(dead / "x", "x\n");
  put(dead / kStagingJournalName, "x\n../../escaped\n");
  EXPECT_EQ(removeStaleLeftovers((dir / "out").string(), "ball"), std::vector<std::string>{dead.string()});
  EXPECT_EQ(names(dir), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace squashpose
