// Drives the real viewer window with X input (xdotool under Xvfb), as a user
// would: open the ball scene (a copy), go to a frame, click a vertex, G to grab
// it up by a typed 0.3 along Y, I to store the pose instance, Ctrl+S, quit;
// then load the saved scene and check the new instance and the moved vertex.
#include <gtest/gtest.h>

#include <filesystem>

#include "session_fixtures.h"
#include "viewer/core/session.h"
#include "window_support.h"

namespace fs = std::filesystem;
using namespace squashpose;
using squashpose::viewer::Session;

namespace {

const std::string kViewer = SQUASHPOSE_VIEWER_EXE;

// Real key events (XTEST) to the focused window.
void keys(const std::string& wid, const std::string& sequence) {
  window::run("xdotool windowfocus --sync " + wid + " >/dev/null 2>&1; xdotool key --delay 30 " + sequence);
}

}  // namespace

TEST(ViewerWindowInput, GrabStoreSaveQuitThenReload) {
  const fs::path dir = fixtures::copyAsset("ball", "xinput");
  const std::string scene = (dir / "ball.json").string();
  const int frame = 40;

  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, scene, "--size", "1280x800", "--test-hooks"}));
  std::string state = viewer.waitFor({"scene=1", "frame=1 "});
  ASSERT_FALSE(state.empty()) << "viewer did not start: " << viewer.last();
  const int instancesBefore = std::stoi(window::field(state, "instances"));
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  ASSERT_FALSE(wid.empty());
  window::run("xdotool mousemove --window " + wid + " 800 300");

  // Go to the frame: Shift+→ jumps over the instances, → steps.
  keys(wid, "--repeat " + std::to_string(frame - 1) + " Right");
  state = viewer.waitFor({"frame=" + std::to_string(frame) + " "});
  ASSERT_FALSE(state.empty()) << viewer.last();

  // Frame the object so the vertex is large on screen, then click the vertex the hooks name.
  keys(wid, "f");
  // Before F the ball may be out of view (no pick); after it, a vertex is named.
  const std::string pick =
      window::field(viewer.waitFor({"frame=" + std::to_string(frame) + " "}, 20.0, {"pick=-1"}), "pick");
  ASSERT_FALSE(pick.empty()) << viewer.last();
  const int vertex = std::stoi(pick.substr(0, pick.find(',')));
  ASSERT_GE(vertex, 0) << viewer.last();
  const std::string xy = pick.substr(pick.find(',') + 1);
  const std::string x = xy.substr(0, xy.find(',')), y = xy.substr(xy.find(',') + 1);
  window::run("xdotool mousemove --window " + wid + " " + x + " " + y + " click 1");
  state = viewer.waitFor({"selected=" + std::to_string(vertex) + " "});
  ASSERT_FALSE(state.empty()) << "vertex " << vertex << " not selected by a click at " << xy << ": " << viewer.last();

  // G, Y, 0.3, Enter: grab along Y by a typed distance.
  window::run("xdotool mousemove --window " + wid + " " + x + " " + std::to_string(std::stoi(y) - 60));
  keys(wid, "g y 0 period 3 Return");
  state = viewer.waitFor({"pending=1", "tool=0"});
  ASSERT_FALSE(state.empty()) << viewer.last();

  keys(wid, "i");
  state = viewer.waitFor({"instances=" + std::to_string(instancesBefore + 1), "pending=0"});
  ASSERT_FALSE(state.empty()) << viewer.last();
  keys(wid, "ctrl+s");
  state = viewer.waitFor({"modified=0"});
  ASSERT_FALSE(state.empty()) << viewer.last();
  keys(wid, "ctrl+q");
  EXPECT_EQ(viewer.waitExit(20), 0);

  // The saved scene has the instance, and the vertex is where it was moved.
  viewer::Session before, after;
  ASSERT_TRUE(before.open((fs::path(fixtures::sourceDir()) / "assets/ball/ball.json").string())) << before.error();
  ASSERT_TRUE(after.open(scene)) << after.error();
  const auto& inst = after.document().scene().layers[0].instances;
  ASSERT_EQ(static_cast<int>(inst.size()), instancesBefore + 1);
  EXPECT_EQ(inst.back().frame, frame);
  before.sculpt().setFrame(frame);
  after.sculpt().setFrame(frame);
  const Eigen::Vector3d p0 = before.view().output().worldCage.row(vertex),
                        p1 = after.view().output().worldCage.row(vertex);
  EXPECT_NEAR(p1.x(), p0.x(), 1e-9);
  EXPECT_NEAR(p1.y(), p0.y() + 0.3, 1e-9);
  EXPECT_NEAR(p1.z(), p0.z(), 1e-9);
  // Everything else at that frame is as it was.
  for (int v = 0; v < before.view().output().worldCage.rows(); ++v)
    if (v != vertex) {
      EXPECT_NEAR((after.view().output().worldCage.row(v) - before.view().output().worldCage.row(v)).norm(), 0.0, 1e-9)
          << v;
    }
}

TEST(ViewerWindowInput, BrokenSceneKeepsRunningAndQuitsCleanly) {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-broken-" + std::to_string(getpid()));
  fs::create_directories(dir);
  window::run("printf '{\"squashpose\": 1, \"layers\": 3}' > '" + (dir / "broken.json").string() + "'");
  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, (dir / "broken.json").string(), "--size", "900x700", "--test-hooks"}));
  ASSERT_FALSE(viewer.waitFor({"scene=0", "error=yes"}).empty()) << viewer.last();
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  keys(wid, "g a Right space");  // keys without a scene do nothing, and nothing breaks
  usleep(300000);
  keys(wid, "ctrl+q");
  EXPECT_EQ(viewer.waitExit(20), 0);
}

TEST(ViewerWindowInput, QuittingWithUnsavedChangesAsks) {
  const fs::path dir = fixtures::copyAsset("ball", "quit");
  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, (dir / "ball.json").string(), "--size", "1280x800", "--test-hooks"}));
  const std::string first = viewer.waitFor({"scene=1"});
  ASSERT_FALSE(first.empty()) << viewer.last();
  const std::size_t before = static_cast<std::size_t>(std::stoi(window::field(first, "instances")));
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  keys(wid, "Right shift+i");
  ASSERT_FALSE(viewer.waitFor({"modified=1"}).empty()) << viewer.last();
  keys(wid, "ctrl+q");
  EXPECT_EQ(viewer.waitExit(2.0), -1) << "closed without asking about the unsaved edit";
  // The question is on screen; nothing was written.
  Session untouched;
  ASSERT_TRUE(untouched.open((dir / "ball.json").string())) << untouched.error();
  EXPECT_EQ(untouched.document().scene().layers[0].instances.size(), before);
}

// File ▸ Reload from disk with unsaved edits asks first, as quitting does;
// Esc cancels and keeps the edits. Saved, it reloads without asking.
TEST(ViewerWindowInput, ReloadWithUnsavedChangesAsks) {
  const fs::path dir = fixtures::copyAsset("ball", "reloadask");
  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, (dir / "ball.json").string(), "--size", "1280x800", "--test-hooks"}));
  ASSERT_FALSE(viewer.waitFor({"scene=1", "frame=1 "}).empty()) << viewer.last();
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  keys(wid, "Right Right Right Right shift+i");
  ASSERT_FALSE(viewer.waitFor({"frame=5 ", "modified=1"}).empty()) << viewer.last();
  // File (the menu bar's first item), then its fifth entry, Reload from disk
  // (below New from cage, Open, Save and Save As).
  const auto reload = [&] {
    window::run("xdotool mousemove --window " + wid + " 20 9 click 1");
    usleep(400000);
    window::run("xdotool mousemove --window " + wid + " 60 103 click 1");
  };
  reload();
  EXPECT_TRUE(viewer.waitFor({"frame=1 "}, 3.0).empty()) << "reloaded without asking: " << viewer.last();
  keys(wid, "Escape");
  usleep(300000);
  EXPECT_FALSE(viewer.waitFor({"frame=5 ", "modified=1"}, 3.0).empty()) << viewer.last();
  keys(wid, "ctrl+s");
  ASSERT_FALSE(viewer.waitFor({"modified=0"}).empty()) << viewer.last();
  reload();
  EXPECT_FALSE(viewer.waitFor({"frame=1 ", "modified=0"}).empty())
      << "the menu entry was not reached: " << viewer.last();
  keys(wid, "ctrl+q");
  EXPECT_EQ(viewer.waitExit(20), 0);
}
