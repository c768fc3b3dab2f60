// Bad input from outside, through the command as a user runs it: malformed
// cage files, numbers beyond a double, huge frame ranges, refinements over the
// memory limit. Each exits 2 with one `squashpose: error:` line and writes nothing.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "cli/test_bake_support.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

void expectOneErrorLine(const sp::test::RunResult& r, const std::string& piece) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(piece), std::string::npos) << r.err;
}

TEST(BadInput, MalformedCagesExitTwoForEveryCommandThatReadsOne) {
  const fs::path dir = sp::test::freshDir("cli-bad-cages");
  struct File {
    const char* name;
    std::string bytes, piece;
  };
  const File files[] = {
      // A mangled header keyword and a negative count; face before vertex with stray tokens.
      {"mangled.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\npropurty float z\n"
       "element face -1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
       "mangled.ply:6: unknown header keyword 'propurty'"},
      {"stray.ply", "ply\nformat binary_little_endian 1.0\nelement face 1 t\nelement vertex 3\nend_header\n\x01\x02",
       "stray.ply:3: expected 'element NAME COUNT'"},
      {"negative.off", "OFF\n-4 -1 0\n", "negative.off:2: negative vertex count -4"},
      {"huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n", "huge.off:2: the header declares 2000000000 vertices"},
  };
  for (const File& f : files) {
    sp::test::writeText(dir / f.name, f.bytes);
    expectOneErrorLine(sp::test::runCli({"refine", (dir / f.name).string(), "-o", (dir / "out.obj").string()}),
                       f.piece);
    sp::test::writeText(dir / "s.csv", "0,0.5,0.5\n");
    expectOneErrorLine(sp::test::runCli({"limit", (dir / f.name).string(), "--samples", (dir / "s.csv").string()}),
                       f.piece);
    sp::test::writeText(dir / "scene.json", std::string("{\"squashpose\": 1, \"cage\": \"") + f.name + "\"}");
    expectOneErrorLine(sp::test::runCli({"inspect", (dir / "scene.json").string()}), f.piece);
    expectOneErrorLine(sp::test::runCli({"bake", (dir / "scene.json").string(), "-o", (dir / "out").string()}),
                       f.piece);
    EXPECT_FALSE(fs::exists(dir / "out.obj"));
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST(BadInput, NumbersBeyondADoubleAndHugeFrameRanges) {
  const fs::path dir = sp::test::freshDir("cli-bad-numbers");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const std::string json = sp::test::fileBytes(scene);
  auto withEdit = [&](const std::string& from, const std::string& to) {
    std::string s = json;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  sp::test::writeText(dir / "overflow.json", "{\"squashpose\": 1e400}");
  expectOneErrorLine(sp::test::runCli({"inspect", (dir / "overflow.json").string()}),
                     "overflow.json:1:16: number 1e400 is out of range");
  sp::test::writeText(dir / "frames.json", withEdit("\"frames\": [1, 6]", "\"frames\": [-1000000000, 1000000000]"));
  expectOneErrorLine(sp::test::runCli({"inspect", (dir / "frames.json").string()}),
                     "over the limit of 1000000 frames per shot");
  expectOneErrorLine(sp::test::runCli({"bake", (dir / "frames.json").string(), "-o", (dir / "out").string()}),
                     "over the limit of 1000000 frames per shot");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, AHugeSculptIsRefusedFromItsSizeBeforeItIsRead) {
  const fs::path dir = sp::test::freshDir("cli-bad-sculpt");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(30));
  // 3 GB of nothing (sparse: no disk used), where an 8-point sculpt belongs.
  fs::resize_file(dir / "cube_squash.obj", std::uintmax_t{3} << 30);
  expectOneErrorLine(sp::test::runCli({"inspect", scene.string()}),
                     "cube_squash.obj: 3.22 GB, more than such a file can plausibly hold (at most 1.05 MB)");
  fs::resize_file(dir / "cube_squash.obj", std::uintmax_t{1} << 30);
  expectOneErrorLine(sp::test::runCli({"bake", scene.string(), "-o", (dir / "out").string()}),
                     "cube_squash.obj: 1.07 GB, more than such a file can plausibly hold");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, ARefinementOverTheMemoryLimitIsRefusedUpFrontAndInspectSaysTheEstimate) {
  const fs::path dir = sp::test::freshDir("cli-bad-memory");
  const std::string ball = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/ball.obj";
  expectOneErrorLine(
      sp::test::runCli({"refine", ball, "--level", "6", "--max-memory", "100M", "-o", (dir / "out.obj").string()}),
      "refining 384 faces to level 6 needs an estimated ");
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const sp::test::RunResult r = sp::test::runCli({"inspect", scene.string(), "--max-memory", "4G"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\nmemory: a bake at level "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" (limit 4.00 GB)\n"), std::string::npos) << r.out;
}

// Inputs that are not regular files: a device is refused unread, by what it
// is (not "file not found", not "2.15 GB, more than ..."), wherever it is named.
TEST(BadInput, ADeviceAsAnInputIsRefusedUnreadWhereverItIsNamed) {
  const fs::path dir = sp::test::freshDir("cli-bad-device");
  const std::string ball = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/ball.obj";
  fs::create_symlink("/dev/zero", dir / "zero.obj");
  fs::create_symlink("/dev/zero", dir / "zero.csv");
  const std::string zeroCage = (dir / "zero.obj").string(), zeroCsv = (dir / "zero.csv").string();
  ASSERT_EQ(sp::test::runCli({"limit", ball, "--samples", "grid:1", "-o", (dir / "g.csv").string()}).exitCode, 0);
  expectOneErrorLine(sp::test::runCli({"refine", zeroCage, "-o", (dir / "out.obj").string()}),
                     zeroCage + ": is a character device, not a file");
  expectOneErrorLine(sp::test::runCli({"limit", ball, "--samples", zeroCsv}),
                     zeroCsv + ": is a character device, not a file");
  expectOneErrorLine(sp::test::runCli({"limit", ball, "--samples", "grid:1", "--expect", zeroCsv}),
                     zeroCsv + ": is a character device, not a file");
  expectOneErrorLine(sp::test::runCli({"init", zeroCage, "-o", (dir / "init.json").string()}),
                     zeroCage + ": is a character device, not a file");
  sp::test::writeText(dir / "scene.json", "{\"squashpose\": 1, \"cage\": \"/dev/zero\"}");
  expectOneErrorLine(sp::test::runCli({"inspect", (dir / "scene.json").string()}),
                     "cage: /dev/zero: is a character device, not a file");
  expectOneErrorLine(sp::test::runCli({"inspect", "/dev/zero"}), "/dev/zero: is a character device, not a file");
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
  EXPECT_FALSE(fs::exists(dir / "init.json"));
}

// A pipe is read to its end, within the memory limit: one that gives more is
// refused naming the limit, not read until the machine runs out.
TEST(BadInput, AnEndlessPipeIsReadOnlyUpToTheMemoryLimit) {
  const fs::path dir = sp::test::freshDir("cli-bad-fifo");
  const std::string ball = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/ball.obj";
  const fs::path fifo = dir / "golden.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);  // the reader stops early: the writer's writes then fail
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string chunk(1 << 16, 'x');
    while (fd >= 0 && ::write(fd, chunk.data(), chunk.size()) > 0) {
    }
    if (fd >= 0) ::close(fd);
  });
  const sp::test::RunResult r =
      sp::test::runCli({"limit", ball, "--samples", "grid:1", "--expect", fifo.string(), "--max-memory", "50M"});
  writer.join();
  expectOneErrorLine(r, "reading " + fifo.string() + " needs an estimated ");
  EXPECT_NE(r.err.find("over the limit of 50.0 MB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
}

// Errors quote a few dozen characters of a token at most, escaped; a file
// that is not text, or not the format at all, is described, not echoed.
TEST(BadInput, ErrorsQuoteNoFileContents) {
  const fs::path dir = sp::test::freshDir("cli-bad-quote");
  // A password file where a cage belongs (as a link to /etc/shadow would be).
  sp::test::writeText(dir / "secret.txt",
                      "root:$y$j9T$SECRETHASHSECRETHASH:19000:0:99999:7:::\n"
                      "daemon:*:19000:0:99999:7:::\n");
  fs::create_symlink(dir / "secret.txt", dir / "shadow.obj");
  fs::create_symlink(dir / "secret.txt", dir / "shadow.off");
  for (const char* cage : {"shadow.obj", "shadow.off"}) {
    const sp::test::RunResult r = sp::test::runCli({"refine", (dir / cage).string(), "-o", (dir / "o.obj").string()});
    expectOneErrorLine(r, cage);
    EXPECT_EQ(r.err.find("SECRET"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("root"), std::string::npos) << r.err;
  }
  sp::test::writeText(dir / "binary.obj", std::string("v 0 0 0\n\0\x01\x02\x03\x04\x05\x06\x07 SECRET", 24));
  const sp::test::RunResult binary =
      sp::test::runCli({"refine", (dir / "binary.obj").string(), "-o", (dir / "o.obj").string()});
  expectOneErrorLine(binary, "binary.obj: is not a text file (an OBJ file is text)");
  EXPECT_EQ(binary.err.find("SECRET"), std::string::npos) << binary.err;
  // A long token is cut; control bytes and a newline are escaped, on one line.
  sp::test::writeText(dir / "long.obj", "v 1" + std::string(5000, '7') + "x\x1b[31m 0 0\n");
  const sp::test::RunResult longToken =
      sp::test::runCli({"refine", (dir / "long.obj").string(), "-o", (dir / "o.obj").string()});
  expectOneErrorLine(longToken, "long.obj:1: expected a number, got '1" + std::string(39, '7') + "...' (5007 bytes)");
  EXPECT_LT(longToken.err.size(), 200u) << longToken.err;
  EXPECT_EQ(longToken.err.find('\x1b'), std::string::npos);
  // A 1 MB JSON key: its path is cut the same way.
  sp::test::writeText(dir / "key.json", "{\"squashpose\": 1, \"" + std::string(1 << 20, 'k') + " \": 1}");
  const sp::test::RunResult key = sp::test::runCli({"inspect", (dir / "key.json").string()});
  EXPECT_EQ(key.exitCode, 2);
  EXPECT_NE(key.err.find("unknown key"), std::string::npos) << key.err.substr(0, 300);
  EXPECT_LT(key.err.size(), 600u) << key.err.substr(0, 600);  // and the missing "cage" on a line of its own
  EXPECT_NE(key.err.find("(1048577 bytes)"), std::string::npos) << key.err.substr(0, 300);
  // JSON that is not JSON: what the parser last read is quoted the same way.
  sp::test::writeText(dir / "text.json", "root:$y$j9T$SECRETHASHSECRETHASHSECRETHASHSECRETHASH\n");
  const sp::test::RunResult text = sp::test::runCli({"inspect", (dir / "text.json").string()});
  expectOneErrorLine(text, "text.json:1:");
  EXPECT_LT(text.err.size(), 200u) << text.err;
  // A sample spec with a newline stays on one line.
  const std::string ball = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/ball.obj";
  expectOneErrorLine(sp::test::runCli({"limit", ball, "--samples", "vertices:\n7"}),
                     "samples 'vertices:\\n7': expected vertices:L with a level L of 0..6");
}

// Thousands of coincident instances: a message lists 20 pairs, then a count;
// and 5,000 instances are estimated and refused over the memory limit before
// their RBF is made.
std::string sceneWithInstances(const fs::path& dir, int count, bool sameFrame) {
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(count));
  std::string json = sp::test::fileBytes(scene);
  const std::size_t from = json.find("\"instances\": [") + 14;
  const std::size_t to = json.find(']', from);
  std::string instances;
  for (int i = 0; i < count; ++i)
    instances += (i ? ", " : "") + std::string("{\"name\": \"i") + std::to_string(i) +
                 "\", \"frame\": " + std::to_string(sameFrame ? 1 : i + 1) + ", \"null\": true}";
  json.replace(from, to - from, instances);
  sp::test::writeText(scene, json);
  return scene.string();
}

TEST(BadInput, ListsOfProblemsStopAtTwentyThenACount) {
  const fs::path dir = sp::test::freshDir("cli-bad-list");
  const std::string scene = sceneWithInstances(dir, 300, true);
  for (const char* command : {"inspect", "bake"}) {
    const sp::test::RunResult r = command == std::string("bake")
                                      ? sp::test::runCli({"bake", scene, "-o", (dir / "out").string()})
                                      : sp::test::runCli({"inspect", scene});
    expectOneErrorLine(r, "... and 44830 more pairs, so the RBF system is singular");
    std::size_t pairs = 0;
    for (std::size_t at = r.err.find("have the same pose"); at != std::string::npos;
         at = r.err.find("have the same pose", at + 1))
      ++pairs;
    EXPECT_EQ(pairs, 20u);
    EXPECT_LT(r.err.size(), 4000u);
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, FiveThousandInstancesAreEstimatedBeforeTheirSolve) {
  const fs::path dir = sp::test::freshDir("cli-bad-instances");
  const std::string scene = sceneWithInstances(dir, 5000, false);
  expectOneErrorLine(sp::test::runCli({"inspect", scene, "--max-memory", "100M"}),
                     "the RBF of 5000 instances needs an estimated 1.60 GB of memory, over the limit of 100 MB");
  expectOneErrorLine(sp::test::runCli({"bake", scene, "--max-memory", "100M", "-o", (dir / "out").string()}),
                     "the RBF of 5000 instances needs an estimated 1.60 GB of memory, over the limit of 100 MB");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
