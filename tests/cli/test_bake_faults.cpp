// A bake that cannot finish leaves the output folder as it was: a full disk
// (a small tmpfs, filled at many different points of the bake, for every
// format), a read-only folder, an output path that is a file. Leftovers of
// dead bakes are removed by the next bake of that name and by `squashpose
// clean`, and only those. Mounting needs root (CI runs as root); without it
// the disk tests say so and skip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/test_bake_support.h"
#include "support/small_disk.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

// A pid no process has: above any pid_max Linux allows (2^22).
const std::string kDeadPid = "2147483000";

using squashpose::test::SmallDisk;

TEST(BakeFaults, AFullDiskAtAnyPointLeavesTheFolderAsItWas) {
  const fs::path dir = sp::test::freshDir("cli-bake-full-disk");
  sp::test::CubeSceneOptions o;
  o.frames = 12;
  o.level = 3;
  o.formats = R"(["obj", "glb", "csv", "png"])";
  const fs::path scene = sp::test::writeCubeScene(dir, o);
  // The whole bake's size, to fill the disk at points spread over it.
  const fs::path whole = dir / "whole";
  ASSERT_EQ(sp::test::runCli({"bake", scene.string(), "-o", whole.string(), "--quiet"}).exitCode, 0);
  std::uintmax_t total = 0;
  for (const std::string& name : sp::test::listDir(whole)) total += fs::file_size(whole / name);

  int failures = 0;
  for (const char* formats : {"obj", "glb", "csv", "png", "glb,csv,png", "obj,glb,csv,png"}) {
    for (int part = 1; part <= 6; ++part) {
      // tmpfs counts whole pages; sizes from a page to just under the bake.
      const std::size_t bytes = std::max<std::size_t>(4096, total * static_cast<std::size_t>(part) / 7);
      const fs::path mount = dir / "disk";
      SmallDisk disk(mount, bytes);
      if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
      const fs::path out = mount / "out";
      fs::create_directories(out);
      sp::test::writeText(out / "keep.txt", "the user's own file\n");
      const sp::test::RunResult r =
          sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--formats", formats, "--quiet"});
      if (r.exitCode == 0) continue;  // it fitted
      ++failures;
      EXPECT_EQ(r.exitCode, 2) << formats << " " << bytes << ": " << r.err;
      EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
      // It names the file the user asked for, never the staged copy.
      EXPECT_NE(r.err.find("error: " + out.string() + "/cube"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find(".staging."), std::string::npos) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_EQ(sp::test::listDir(out), std::vector<std::string>{"keep.txt"}) << formats << " " << bytes;
    }
  }
  EXPECT_GE(failures, 10);  // the small sizes for the big format sets (CSV and PNG alone are small)

  // A folder the bake had to create is removed with it.
  const fs::path mount = dir / "disk";
  SmallDisk disk(mount, 4096);
  ASSERT_TRUE(disk.mounted());
  const sp::test::RunResult r =
      sp::test::runCli({"bake", scene.string(), "-o", (mount / "new" / "out").string(), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(sp::test::listDir(mount).empty());
}

TEST(BakeFaults, AReadOnlyFolderAndAFileAsTheFolderAreRefused) {
  const fs::path dir = sp::test::freshDir("cli-bake-read-only");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  // An output path that is a file: refused, the file untouched.
  sp::test::writeText(dir / "a_file", "not a folder\n");
  sp::test::RunResult r = sp::test::runCli({"bake", scene.string(), "-o", (dir / "a_file").string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(sp::test::fileBytes(dir / "a_file"), "not a folder\n");
  // A folder below a file cannot be created.
  r = sp::test::runCli({"bake", scene.string(), "-o", (dir / "a_file" / "out").string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;

  // A read-only file system (root ignores permission bits, so a mount).
  const fs::path mount = dir / "ro";
  SmallDisk disk(mount, 1 << 20);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  sp::test::writeText(mount / "keep.txt", "kept\n");
  disk.remountReadOnly();
  r = sp::test::runCli({"bake", scene.string(), "-o", mount.string(), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(sp::test::listDir(mount), std::vector<std::string>{"keep.txt"});
  // A new folder on it cannot be made either, and nothing is left.
  r = sp::test::runCli({"bake", scene.string(), "-o", (mount / "new").string(), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(sp::test::listDir(mount), std::vector<std::string>{"keep.txt"});
}

TEST(BakeFaults, AnEstimateOverTheMemoryLimitIsRefusedBeforeAnythingIsMade) {
  const fs::path dir = sp::test::freshDir("cli-bake-memory");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const fs::path out = dir / "new" / "deeper";
  sp::test::RunResult r =
      sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--level", "6", "--max-memory", "1M"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: baking 6 frames at level 6 needs an estimated ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("over the limit of 1.00 MB (raise it with --max-memory"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "new"));
  // The environment variable sets the limit too; the option wins over it.
  ::setenv("SQUASHPOSE_MAX_MEMORY", "1M", 1);
  r = sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--formats", "obj", "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  r = sp::test::runCli(
      {"bake", scene.string(), "-o", out.string(), "--formats", "obj", "--quiet", "--max-memory", "8G"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  ::setenv("SQUASHPOSE_MAX_MEMORY", "lots", 1);
  r = sp::test::runCli({"bake", scene.string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("SQUASHPOSE_MAX_MEMORY=lots: expected a size"), std::string::npos) << r.err;
  ::unsetenv("SQUASHPOSE_MAX_MEMORY");
  r = sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--max-memory", "0"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--max-memory 0: expected a size"), std::string::npos) << r.err;
}

TEST(BakeFaults, DeadBakesLeftoversAreRemovedByTheNextBakeOfTheName) {
  const fs::path dir = sp::test::freshDir("cli-bake-leftovers");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const fs::path out = dir / "out";
  const std::string live = std::to_string(::getpid());  // this test is running
  fs::create_directories(out);
  for (const std::string& name :
       {"cube.glb.tmp." + kDeadPid, "cube_0001.obj.tmp." + kDeadPid, "cube.glb.tmp." + live,
        "other.glb.tmp." + kDeadPid, std::string("cube.tmp.notapid"), std::string("keep.txt")})
    sp::test::writeText(out / name, "x\n");
  fs::create_directories(out / ("cube.staging." + kDeadPid));
  sp::test::writeText(out / ("cube.staging." + kDeadPid) / "cube_0002.obj", "x\n");
  fs::create_directories(out / ("cube.staging." + live));

  ASSERT_EQ(sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--formats", "png", "--quiet"}).exitCode, 0);
  EXPECT_EQ(sp::test::listDir(out),
            (std::vector<std::string>{"cube.glb.tmp." + live, "cube.png", "cube.staging." + live, "cube.tmp.notapid",
                                      "keep.txt", "other.glb.tmp." + kDeadPid}));

  // `squashpose clean` removes every dead writer's leftover, whatever its name.
  const sp::test::RunResult r = sp::test::runCli({"clean", out.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "clean: removed " + (out / ("other.glb.tmp." + kDeadPid)).string() + "\n");
  EXPECT_EQ(sp::test::listDir(out), (std::vector<std::string>{"cube.glb.tmp." + live, "cube.png",
                                                              "cube.staging." + live, "cube.tmp.notapid", "keep.txt"}));
  EXPECT_EQ(sp::test::runCli({"clean", out.string()}).out, "clean: no leftovers in " + out.string() + "\n");
  EXPECT_EQ(sp::test::runCli({"clean", (out / "keep.txt").string()}).exitCode, 2);
}

}  // namespace
