// AtomicFile: pieces in order, the destination replaced only on commit(), no
// temporary left on any way out.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/file_io.h"
#include "support/fifo_reader.h"
#include "support/scratch_dir.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) { return sp::test::scratchDir("atomic-" + name); }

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

// Outputs onto what is not a regular file: written in place, never renamed
// over (as root, a rename over /dev/null makes it a regular file).

bool isCharDevice(const fs::path& path, dev_t device) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode) && info.st_rdev == device;
}

TEST(AtomicFile, AFifoIsWrittenInPlaceAndStaysAFifo) {
  const fs::path dir = freshDir("fifo");
  const fs::path fifo = dir / "out.pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(sp::outputTarget(fifo.string()), sp::OutputTarget::InPlace);
  std::future<std::string> read = sp::test::readFifo(fifo, 10);
  {
    sp::AtomicFile file(fifo.string());
    file.write("hello ");
    file.write("pipe");
    file.writeAt(0, "H");
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"out.pipe"});  // the temporary is not beside it
    file.commit();
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(read.get(), "Hello pipe");
  EXPECT_EQ(namesIn(dir), std::vector<std::string>{"out.pipe"});
}

TEST(AtomicFile, AFifoWithoutCommitGetsNothing) {
  const fs::path dir = freshDir("fifo-abandon");
  const fs::path fifo = dir / "out.pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  {
    sp::AtomicFile file(fifo.string());
    file.write("half");
  }
  // Nothing was opened on the FIFO: a reader that opens it now would block,
  // so open it without waiting and find no writer.
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  char c;
  EXPECT_EQ(::read(fd, &c, 1), 0);
  ::close(fd);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// A character device made for the test first (root only), so that a
// regression replaces the test's node, not the system's; /dev/null only then.
TEST(AtomicFile, ACharacterDeviceStaysADevice) {
  const dev_t null = ::makedev(1, 3);
  const fs::path dir = freshDir("chardev");
  const fs::path node = dir / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, null) == 0) {
    sp::AtomicFile file(node.string());
    file.write("discarded");
    file.commit();
    ASSERT_TRUE(isCharDevice(node, null)) << "the test's device node was replaced";
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"null"});
  } else {
    ASSERT_NE(::geteuid(), 0u);  // only root makes device nodes; a normal user cannot replace /dev/null
  }
  ASSERT_TRUE(isCharDevice("/dev/null", null));
  sp::writeFileAtomically("/dev/null", "discarded too");
  EXPECT_TRUE(isCharDevice("/dev/null", null));
}

TEST(AtomicFile, ALinkToADescriptorIsWrittenThroughAndStaysALink) {
  // /dev/stdout redirected to a file is a link to /proc/self/fd/1, a link to the file.
  const fs::path dir = freshDir("descriptor");
  const fs::path file = dir / "captured.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  const fs::path link = dir / "stdout";
  fs::create_symlink("/proc/self/fd/" + std::to_string(fd), link);
  sp::writeFileAtomically(link.string(), "printed\n");
  ASSERT_EQ(::write(fd, "after\n", 6), 6);  // what the process prints next comes after it
  sp::writeFileAtomically("/dev/fd/" + std::to_string(fd), "and through /dev/fd\n");
  ::close(fd);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(bytesOf(file), "printed\nafter\nand through /dev/fd\n");
  EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"captured.txt", "stdout"}));
}

TEST(AtomicFile, ABlockDeviceOrASocketIsRefusedByName) {
  const fs::path dir = freshDir("block");
  const fs::path node = dir / "disk";
  if (::mknod(node.c_str(), S_IFBLK | 0600, ::makedev(7, 200)) != 0) GTEST_SKIP() << "not root";
  try {
    sp::AtomicFile file(node.string());
    FAIL() << "expected an InputError";
  } catch (const sp::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              node.string() + ": is a block device; an output is written to a file, a character device or a pipe");
  }
  struct stat info {};
  ASSERT_EQ(::stat(node.c_str(), &info), 0);
  EXPECT_TRUE(S_ISBLK(info.st_mode));
  EXPECT_EQ(namesIn(dir), std::vector<std::string>{"disk"});
}

}  // namespace
