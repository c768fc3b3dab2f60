// A save that cannot finish changes nothing: the ball scene (a copy on a small
// tmpfs) with an edited sculpt and a new one is saved onto a disk filled at
// every page from "nothing fits" to "almost everything fits", and onto a
// read-only one. Each failure is one InputError naming a final path (never the
// staging folder), and the folder holds exactly the files it held, byte for
// byte. Mounting needs root (CI runs as root); without it the test skips.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "base/error.h"
#include "scene/scene_io.h"
#include "support/small_disk.h"

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SQUASHPOSE_SOURCE_DIR;

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::ostringstream bytes;
    if (e.is_regular_file()) bytes << std::ifstream(e.path(), std::ios::binary).rdbuf();
    out[e.path().lexically_relative(dir).string()] = e.is_regular_file() ? bytes.str() : "<folder>";
  }
  return out;
}

// The names of the files that differ between two folder contents ("" when none).
std::string differences(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, bytes] : a)
    if (!b.count(name) || b.at(name) != bytes) out += " " + name;
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) out += " " + name;
  return out;
}

// The ball with its squash sculpt edited and a new sculpt instance at frame 40.
Scene editedBall(const fs::path& dir) {
  Scene s = loadScene((dir / "ball.json").string());
  s.layers[0].instances[1].shape(0, 1) += 0.25;
  PoseInstance added = s.layers[0].instances[1];
  added.name = "added";
  added.frame = 40;
  added.sculptFile.clear();
  s.layers[0].instances.push_back(added);
  return s;
}

using squashpose::test::SmallDisk;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-scene-save-faults-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(SceneSaveFaults, AFullDiskAtAnyPointLeavesTheSceneAndItsSculptsAsTheyWere) {
  const fs::path mount = scratch() / "disk";
  int failures = 0, saved = 0;
  // The copy takes about 100 kB; the save stages about 30 kB more (tmpfs counts whole pages).
  for (std::size_t pages = 27; pages <= 46; ++pages) {
    SmallDisk disk(mount, pages * 4096);
    if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
    std::error_code ec;
    fs::copy(kSource + "/assets/ball", mount, fs::copy_options::recursive, ec);
    if (ec) continue;  // the copy itself does not fit
    const Scene edited = editedBall(mount);
    const auto before = contents(mount);
    try {
      saveScene(edited, (mount / "ball.json").string());
      ++saved;
      EXPECT_NE(differences(contents(mount), before), "");
      continue;
    } catch (const InputError& e) {
      ++failures;
      const std::string message = e.what();
      EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
      EXPECT_EQ(message.rfind(mount.string(), 0), 0u) << message;
      EXPECT_EQ(message.find(".staging."), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_EQ(differences(contents(mount), before), "") << pages << " pages";
  }
  EXPECT_GE(failures, 3);
  EXPECT_GE(saved, 1);
  fs::remove_all(mount.parent_path());
}

TEST(SceneSaveFaults, AReadOnlyFolderIsRefusedAndKeepsItsFiles) {
  const fs::path mount = scratch() / "ro";
  SmallDisk disk(mount, 1 << 20);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  fs::copy(kSource + "/assets/ball", mount, fs::copy_options::recursive);
  const Scene edited = editedBall(mount);
  const auto before = contents(mount);
  disk.remountReadOnly();
  try {
    saveScene(edited, (mount / "ball.json").string());
    ADD_FAILURE() << "saved onto a read-only disk";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Read-only file system"), std::string::npos) << e.what();
  }
  EXPECT_EQ(differences(contents(mount), before), "");
}

}  // namespace
}  // namespace squashpose::scene
