// The viewer killed in the middle of a save: the ball scene (a copy) gets an
// edited sculpt (the squash at frame 15) and a new one (frame 40), then Ctrl+S
// with the viewer told to stop itself at step K of the save
// (--test-stop-in-save K: the staging folder made, every file staged, the
// journal written, each file moved); the test SIGKILLs it there. Reopened,
// the scene and its sculpt files are all the old ones or all the new ones (the
// new ones: those of a save that was not interrupted), no temporary or
// staging folder is left, and the scene loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "session_fixtures.h"
#include "viewer/core/session.h"
#include "window_support.h"

namespace fs = std::filesystem;
using squashpose::viewer::Session;

namespace {

const std::string kViewer = SQUASHPOSE_VIEWER_EXE;

void keys(const std::string& wid, const std::string& sequence) {
  window::run("xdotool windowfocus --sync " + wid + " >/dev/null 2>&1; xdotool key --delay 30 " + sequence);
}

// Every file of the folder (not the subfolders' contents) with its bytes.
std::map<std::string, std::string> folderContents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string bytes;
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      bytes = text.str();
    } else {
      bytes = "<folder>";
    }
    out[e.path().filename().string()] = bytes;
  }
  return out;
}

// Moves to `frame` (from `from`), frames the ball, grabs the vertex the hooks
// offer up by 0.3 and stores the instance. False (with a note) if a step did not happen.
bool sculptAt(window::ViewerProcess& viewer, const std::string& wid, int from, int frame, int instances,
              std::string& note) {
  keys(wid, "--repeat " + std::to_string(frame - from) + " Right");
  if (viewer.waitFor({"frame=" + std::to_string(frame) + " "}).empty()) return note = "frame " + viewer.last(), false;
  keys(wid, "f");
  // The vertex offered once the view has settled on the framed ball: the same
  // offer twice, half a second apart.
  std::string pick, previous;
  for (int tries = 0; tries < 40 && (pick.empty() || pick != previous); ++tries) {
    previous = pick;
    usleep(500000);
    pick = window::field(viewer.waitFor({"frame=" + std::to_string(frame) + " "}, 20.0, {"pick=-1"}), "pick");
  }
  if (pick.empty() || pick != previous) return note = "pick " + viewer.last(), false;
  const int vertex = std::stoi(pick.substr(0, pick.find(',')));
  const std::string xy = pick.substr(pick.find(',') + 1);
  const std::string x = xy.substr(0, xy.find(',')), y = xy.substr(xy.find(',') + 1);
  window::run("xdotool mousemove --window " + wid + " " + x + " " + y + " click 1");
  if (viewer.waitFor({"selected=" + std::to_string(vertex) + " "}).empty())
    return note = "select " + viewer.last(), false;
  window::run("xdotool mousemove --window " + wid + " " + x + " " + std::to_string(std::stoi(y) - 60));
  keys(wid, "g y 0 period 3 Return");
  if (viewer.waitFor({"pending=1", "tool=0"}).empty()) return note = "grab " + viewer.last(), false;
  keys(wid, "i");
  if (viewer.waitFor({"instances=" + std::to_string(instances), "pending=0"}).empty())
    return note = "store " + viewer.last(), false;
  return true;
}

enum class Outcome { Stopped, Saved, Failed };

// One run: the two edits, then Ctrl+S stopped at `step` and killed there.
// Saved: the save had fewer steps and finished.
Outcome editAndSave(const fs::path& scene, int step, std::string& note) {
  window::ViewerProcess viewer;
  if (!viewer.start(
          {kViewer, scene.string(), "--size", "1280x800", "--test-hooks", "--test-stop-in-save", std::to_string(step)}))
    return note = "cannot start the viewer", Outcome::Failed;
  const std::string state = viewer.waitFor({"scene=1", "frame=1 "});
  if (state.empty()) return note = "viewer did not start: " + viewer.last(), Outcome::Failed;
  const int instances = std::stoi(window::field(state, "instances"));
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  if (wid.empty()) return note = "no window", Outcome::Failed;
  window::run("xdotool mousemove --window " + wid + " 800 300");
  if (!sculptAt(viewer, wid, 1, 15, instances, note)) return Outcome::Failed;       // the squash, edited
  if (!sculptAt(viewer, wid, 15, 40, instances + 1, note)) return Outcome::Failed;  // a new sculpt
  keys(wid, "ctrl+s");
  // Either it stops at the step, or (past the save's last step) it finishes.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    if (viewer.waitStopped(0.2)) return Outcome::Stopped;  // the destructor SIGKILLs it
    if (!viewer.waitFor({"modified=0"}, 0.2).empty()) return Outcome::Saved;
  }
  return note = "neither stopped nor saved: " + viewer.last(), Outcome::Failed;
}

}  // namespace

TEST(ViewerWindowSave, KilledAtAnyStepOfASaveLeavesTheOldOrTheNewScene) {
  const fs::path asset = fs::path(fixtures::sourceDir()) / "assets/ball";
  const std::map<std::string, std::string> oldFiles = folderContents(asset);

  // The new version: the same edits, saved without interruption.
  const fs::path reference = fixtures::copyAsset("ball", "save-kill-reference");
  std::string note;
  ASSERT_EQ(editAndSave(reference / "ball.json", 1000, note), Outcome::Saved) << note;
  const std::map<std::string, std::string> newFiles = folderContents(reference);
  ASSERT_NE(newFiles.at("ball.json"), oldFiles.at("ball.json"));
  ASSERT_NE(newFiles.at("ball_squash.obj"), oldFiles.at("ball_squash.obj"));
  ASSERT_EQ(newFiles.size(), oldFiles.size() + 1) << "the frame-40 sculpt is a new file";

  int stops = 0;
  bool sawNew = false;
  for (int step = 0;; ++step) {
    SCOPED_TRACE("killed at save step " + std::to_string(step));
    const fs::path copy = fixtures::copyAsset("ball", "save-kill-" + std::to_string(step));
    const Outcome outcome = editAndSave(copy / "ball.json", step, note);
    ASSERT_NE(outcome, Outcome::Failed) << note;
    if (outcome == Outcome::Saved) break;  // past the last step
    ++stops;
    // Reopening completes or discards the killed save before reading.
    Session reopened;
    ASSERT_TRUE(reopened.open((copy / "ball.json").string())) << reopened.error();
    const std::map<std::string, std::string> files = folderContents(copy);
    const bool isOld = files == oldFiles, isNew = files == newFiles;
    EXPECT_TRUE(isOld || isNew) << files.size() << " files, " << oldFiles.size() << " old, " << newFiles.size()
                                << " new";
    sawNew = sawNew || isNew;
    // Once the journal is written, the save is completed, never undone.
    if (sawNew) {
      EXPECT_TRUE(isNew);
    }
    EXPECT_EQ(reopened.document().scene().layers[0].instances.size(), isNew ? 5u : 4u);
    fs::remove_all(copy.parent_path());
  }
  // The folder made, the files staged, the journal, three files moved.
  EXPECT_EQ(stops, 6);
  EXPECT_TRUE(sawNew);
  fs::remove_all(reference.parent_path());
}
