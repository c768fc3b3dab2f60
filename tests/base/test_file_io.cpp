// Whole-file reads: the size is checked before anything is read (a sparse
// file of gigabytes is refused at once), a folder is named as such, a pipe is
// read in chunks under the same limit. Stale leftovers of dead writers are
// told from live ones by their process id.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/error.h"
#include "base/file_io.h"
#include "base/memory_limit.h"
#include "base/stale_files.h"
#include "support/scratch_dir.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratchDir("file-io-" + name); }

std::string refusal(const std::string& path, std::uint64_t maxBytes = kMaxInputFileBytes) {
  try {
    readWholeFile(path, maxBytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadWholeFile, ReadsEveryByte) {
  const fs::path dir = scratch("bytes");
  std::string bytes(100000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7919 % 251);
  std::ofstream(dir / "f", std::ios::binary) << bytes;
  EXPECT_EQ(readWholeFile((dir / "f").string()), bytes);
  std::ofstream(dir / "empty", std::ios::binary).flush();
  EXPECT_EQ(readWholeFile((dir / "empty").string()), "");
}

TEST(ReadWholeFile, AHugeSparseFileIsRefusedBeforeReading) {
  const fs::path dir = scratch("sparse");
  const std::string path = (dir / "sculpt.obj").string();
  const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, off_t{3} << 30), 0);  // 3 GiB of nothing, no disk used
  ::close(fd);
  EXPECT_EQ(refusal(path), path + ": 3.22 GB, more than such a file can plausibly hold (at most 2.15 GB)");
  EXPECT_EQ(refusal(path, 1000), path + ": 3.22 GB, more than such a file can plausibly hold (at most 1.00 kB)");
  setMemoryLimit(1u << 20);
  ASSERT_EQ(::truncate(path.c_str(), 2 << 20), 0);
  EXPECT_NE(refusal(path).find("reading " + path + " needs an estimated 2.10 MB of memory"), std::string::npos);
  setMemoryLimit(0);
}

TEST(ReadWholeFile, FoldersMissingFilesAndPipes) {
  const fs::path dir = scratch("kinds");
  EXPECT_EQ(refusal(dir.string()), dir.string() + ": is a folder, not a file");
  EXPECT_EQ(refusal((dir / "none").string()), (dir / "none").string() + ": cannot read: No such file or directory");
  const std::string fifo = (dir / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const pid_t writer = fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    std::ofstream out(fifo, std::ios::binary);
    out << std::string(20000, 'p');
    _exit(0);
  }
  EXPECT_EQ(refusal(fifo, 10000), fifo + ": more than 10.0 kB from a pipe, the most such a file can plausibly hold");
  // A device is refused before anything is read: /dev/zero never ends.
  EXPECT_EQ(refusal("/dev/zero"), "/dev/zero: is a character device, not a file");
  EXPECT_EQ(notAnInputFile("/dev/null"), "is a character device, not a file");
  EXPECT_EQ(notAnInputFile(fifo), "");
  EXPECT_EQ(notAnInputFile((dir / "none").string()), "");
  waitpid(writer, nullptr, 0);
}

TEST(StaleFiles, OnlyDeadWritersLeftoversAreRemoved) {
  const fs::path dir = scratch("stale");
  const std::string dead = "2147483000", live = std::to_string(::getpid());
  for (const std::string& name : {"a.obj.tmp." + dead, "a.obj.tmp." + live, "b.tmp." + dead, std::string("a.obj.tmp."),
                                  std::string("a.obj.tmp.12x"), ".tmp." + dead, std::string("a.obj")})
    std::ofstream(dir / name) << "x";
  fs::create_directories(dir / ("a.staging." + dead) / "inside");
  fs::create_directories(dir / ("a.staging." + live));
  fs::create_directories(dir / ("a.tmp." + dead));  // a folder is not a temporary file
  EXPECT_EQ(removeStaleLeftovers(dir.string(), "a"),
            (std::vector<std::string>{(dir / ("a.obj.tmp." + dead)).string(), (dir / ("a.staging." + dead)).string()}));
  EXPECT_EQ(removeStaleLeftovers(dir.string()), std::vector<std::string>{(dir / ("b.tmp." + dead)).string()});
  EXPECT_TRUE(fs::exists(dir / ("a.obj.tmp." + live)));
  EXPECT_TRUE(fs::exists(dir / ("a.staging." + live)));
  EXPECT_TRUE(fs::exists(dir / ("a.tmp." + dead)));
  EXPECT_TRUE(fs::exists(dir / (".tmp." + dead)));
  EXPECT_TRUE(removeStaleLeftovers((dir / "missing").string()).empty());
  EXPECT_EQ(stagingFolderName("ball"), "ball.staging." + live);
}

}  // namespace
}  // namespace squashpose
