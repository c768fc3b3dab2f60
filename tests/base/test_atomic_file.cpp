// AtomicFile: pieces in order, the destination replaced only on commit(), no
// temporary left on any way out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/file_io.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-test-atomic-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WritesThePiecesInOrder) {
  const fs::path dir = freshDir("pieces");
  const fs::path path = dir / "out.bin";
  sp::AtomicFile file(path.string());
  file.write("ab");
  file.write("");
  file.write(std::string_view("\0c", 2));
  const std::string large(3 << 20, 'x');
  file.write(large);
  EXPECT_EQ(file.bytesWritten(), 4u + large.size());
  EXPECT_FALSE(fs::exists(path));  // nothing under the final name before commit
  file.commit();
  EXPECT_EQ(bytesOf(path), std::string("ab\0c", 4) + large);
  EXPECT_EQ(namesIn(dir), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, WriteAtReplacesBytesAlreadyWrittenAndNothingElse) {
  const fs::path dir = freshDir("write-at");
  const fs::path path = dir / "out.bin";
  sp::AtomicFile file(path.string());
  const std::string large(9 << 20, 'x');  // past the first hand-over to the disk
  file.write("head");
  file.write(large);
  file.write("tail");
  file.writeAt(0, "HE");
  file.writeAt(4 + large.size() + 2, "IL");  // the very end
  file.writeAt(3, "");
  EXPECT_EQ(file.bytesWritten(), 8u + large.size());
  EXPECT_THROW(file.writeAt(4 + large.size() + 3, "IL"), std::logic_error);  // one byte past the end
  EXPECT_THROW(file.writeAt(9 + large.size(), ""), std::logic_error);
  file.commit();
  EXPECT_EQ(bytesOf(path), "HEad" + large + "taIL");
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTemporaryGoes) {
  const fs::path dir = freshDir("abandon");
  const fs::path path = dir / "out.bin";
  sp::writeFileAtomically(path.string(), "old");
  {
    sp::AtomicFile file(path.string());
    file.write("new, half written");
  }
  EXPECT_EQ(bytesOf(path), "old");
  EXPECT_EQ(namesIn(dir), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, ReplacesTheOldFileOnCommit) {
  const fs::path dir = freshDir("replace");
  const fs::path path = dir / "out.bin";
  sp::writeFileAtomically(path.string(), "old and longer");
  sp::AtomicFile file(path.string());
  file.write("new");
  file.commit();
  EXPECT_EQ(bytesOf(path), "new");
  EXPECT_THROW(file.write("more"), sp::InputError);  // closed by commit
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingThePath) {
  const fs::path dir = freshDir("missing");
  const std::string path = (dir / "nowhere" / "out.bin").string();
  try {
    sp::AtomicFile file(path);
    FAIL() << "expected an InputError";
  } catch (const sp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, AFullDiskIsAnErrorAndLeavesNoTemporary) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // /dev/full accepts open() and fails every write with ENOSPC; the temporary
  // is made beside the path, so point the path at a folder holding a link to it.
  const fs::path dir = freshDir("full");
  const fs::path path = dir / "out.bin";
  sp::AtomicFile probe(path.string());  // learn the temporary's name
  const std::vector<std::string> names = namesIn(dir);
  ASSERT_EQ(names.size(), 1u);
  probe.commit();
  fs::remove(path);
  fs::create_symlink("/dev/full", dir / names[0]);
  try {
    sp::AtomicFile file(path.string());
    file.write("x");
    FAIL() << "expected an InputError";
  } catch (const sp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(namesIn(dir).empty());
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
