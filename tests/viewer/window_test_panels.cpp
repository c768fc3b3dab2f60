// From a bare cage to a saved scene through real X events (xdotool under
// Xvfb), as a new user would: open an OBJ, add a lattice layer, add a channel
// and key it, select everything, scale it along Y and rotate it about Z about
// the ground pivot, type the median's height in the N panel, store the
// instance, lock σ, save. The saved files are read here on their own
// (nlohmann-json for the scene, a few lines of OBJ reading for the sculpt) and
// compared with what was done, worked out from the cage by hand; the saved
// scene is opened again in the viewer; then every step is undone, each
// checked on the state line. Widgets are clicked where the viewer's
// --test-hooks report them (`widget NAME x y w h`), never at guessed pixels.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "session_fixtures.h"
#include "window_support.h"

namespace fs = std::filesystem;

namespace {

const std::string kViewer = SQUASHPOSE_VIEWER_EXE;

class Window {
 public:
  Window(window::ViewerProcess& viewer, std::string wid) : viewer_(viewer), wid_(std::move(wid)) {}

  void keys(const std::string& sequence) {
    window::run("xdotool windowfocus --sync " + wid_ + " >/dev/null 2>&1; xdotool key --delay 40 " + sequence);
  }
  /// Enter for a text field: held over a few frames, since ImGui 1.86 loses
  /// a key pressed and released within one frame (characters are queued).
  void enter() {
    window::run("xdotool windowfocus --sync " + wid_ +
                " >/dev/null 2>&1; xdotool keydown Return; sleep 0.15; xdotool keyup Return");
  }
  void moveTo(int x, int y) {
    window::run("xdotool mousemove --window " + wid_ + " " + std::to_string(x) + " " + std::to_string(y));
  }

  /// Clicks the widget the hooks name, scrolling the sidebar down (wheel) to
  /// bring it into view if it is below. False if it never shows.
  bool click(const std::string& name) {
    std::optional<window::WidgetRect> r = viewer_.widget(name, 2.0);
    for (int scroll = 0; !r && scroll < 30; ++scroll) {
      moveTo(150, 400);
      window::run("xdotool click --window " + wid_ + " 5");
      r = viewer_.widget(name, 0.5);
    }
    if (!r) return false;
    usleep(200000);  // the newest place, once a popup has settled
    r = viewer_.widget(name, 1.0);
    if (!r) return false;
    std::fprintf(stderr, "click %s at %d %d %d %d\n", name.c_str(), r->x, r->y, r->w, r->h);
    // Near the left end: a field's rectangle includes its label, on the right.
    moveTo(r->x + std::min(r->w / 2, 30), r->centreY());
    usleep(100000);
    window::run("xdotool click --window " + wid_ + " 1");
    usleep(150000);
    return true;
  }

 private:
  window::ViewerProcess& viewer_;
  std::string wid_;
};

/// The `v` lines of an OBJ file, in order.
std::vector<Eigen::Vector3d> objVertices(const fs::path& path) {
  std::vector<Eigen::Vector3d> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag != "v") continue;
    Eigen::Vector3d p;
    words >> p.x() >> p.y() >> p.z();
    out.push_back(p);
  }
  return out;
}

Eigen::Vector3d medianOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) m += p;
  return m / static_cast<double>(points.size());
}

/// What the test does to every vertex of the unanimated cage (world = object
/// space): scale 0.8 along Y about the ground pivot (the median dropped to the
/// lowest point), rotate 10° about Z (right-handed) about the ground pivot of
/// that, then move it all so the median's height is `medianY`.
std::vector<Eigen::Vector3d> expectedSculpt(std::vector<Eigen::Vector3d> points, double medianY) {
  const auto groundPivot = [](const std::vector<Eigen::Vector3d>& ps) {
    Eigen::Vector3d pivot = medianOf(ps);
    pivot.y() = ps[0].y();
    for (const Eigen::Vector3d& p : ps) pivot.y() = std::min(pivot.y(), p.y());
    return pivot;
  };
  const double floorY = groundPivot(points).y();
  for (Eigen::Vector3d& p : points) p.y() = floorY + 0.8 * (p.y() - floorY);
  const Eigen::Vector3d pivot = groundPivot(points);
  const double a = 10.0 * M_PI / 180.0;
  for (Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - pivot;
    p = pivot +
        Eigen::Vector3d(std::cos(a) * d.x() - std::sin(a) * d.y(), std::sin(a) * d.x() + std::cos(a) * d.y(), d.z());
  }
  const double shift = medianY - medianOf(points).y();
  for (Eigen::Vector3d& p : points) p.y() += shift;
  return points;
}

}  // namespace

TEST(ViewerWindowPanels, BareCageToSavedSceneAndBackThroughEveryUndo) {
  const fs::path dir = fixtures::copyAsset("cages", "panels");
  fs::current_path(dir);  // F12 writes its screenshots into the working folder
  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, (dir / "ball.obj").string(), "--size", "1280x1000", "--test-hooks"}));
  std::string state = viewer.waitFor({"scene=1", "layers=1 ", "undo=0 "});
  ASSERT_FALSE(state.empty()) << "viewer did not start: " << viewer.last();
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  ASSERT_FALSE(wid.empty());
  Window w(viewer, wid);

  // 1. A lattice layer (4x4x4, the default), then back to the cage layer.
  ASSERT_TRUE(w.click("layers.add"));
  ASSERT_TRUE(w.click("layers.new.lattice"));
  ASSERT_TRUE(viewer.widget("layers.new.points")) << "the lattice's points are asked for";
  ASSERT_TRUE(w.click("layers.new.add"));
  ASSERT_FALSE(viewer.waitFor({"layers=2 ", "layer=layer ", "undo=1 "}).empty()) << viewer.last();
  ASSERT_TRUE(w.click("layers.row.0"));
  ASSERT_FALSE(viewer.waitFor({"layer=squash-stretch "}).empty()) << viewer.last();

  // 2. A channel keyed 0.25 at frame 1, then 1.5 at frame 20.
  ASSERT_TRUE(w.click("channels.add"));
  ASSERT_TRUE(w.click("channels.new.value"));
  w.keys("0 period 2 5");
  ASSERT_TRUE(w.click("channels.new.create"));
  ASSERT_FALSE(viewer.waitFor({"channels=1 ", "keys=1 ", "undo=2 "}).empty()) << viewer.last();
  w.moveTo(800, 300);
  w.keys("--repeat 19 Right");
  ASSERT_FALSE(viewer.waitFor({"frame=20 "}).empty()) << viewer.last();
  ASSERT_TRUE(w.click("channels.value"));
  w.keys("1 period 5");
  w.enter();
  ASSERT_FALSE(viewer.waitFor({"keys=2 ", "undo=3 "}).empty()) << viewer.last();

  // 3. Everything selected, the ground pivot, S along Y by 0.8, R about Z by 10°.
  w.moveTo(800, 300);
  w.keys("a");
  const std::string selected = viewer.waitFor({"undo=4 "}, 20.0, {"median=- "});
  ASSERT_FALSE(selected.empty()) << viewer.last();
  ASSERT_TRUE(w.click("pivot"));
  ASSERT_TRUE(w.click("pivot.ground"));
  ASSERT_FALSE(viewer.waitFor({"pivot=ground "}).empty()) << viewer.last();
  w.moveTo(800, 300);
  w.keys("s y 0 period 8 Return");
  ASSERT_FALSE(viewer.waitFor({"pending=1", "tool=0", "undo=5 "}).empty()) << viewer.last();
  w.keys("r z 1 0 Return");
  ASSERT_FALSE(viewer.waitFor({"tool=0", "undo=6 "}).empty()) << viewer.last();

  // 4. N, then the median's Y typed.
  w.keys("n");
  ASSERT_FALSE(viewer.waitFor({"item=1"}).empty()) << viewer.last();
  ASSERT_TRUE(w.click("item.y"));
  w.keys("1 period 2 5");
  w.enter();
  state = viewer.waitFor({"undo=7 "});
  ASSERT_FALSE(state.empty()) << viewer.last();
  const std::string median = window::field(state, "median");
  w.keys("F12");  // the window as sculpted, with the N panel: <dir>/ball-20.png
  usleep(500000);
  std::printf("screenshot: %s\n", (dir / "ball-20.png").string().c_str());
  EXPECT_NEAR(std::stod(median.substr(median.find(',') + 1)), 1.25, 1e-6) << median;

  // 5. Store, 6. lock σ, 7. save (untitled: Save As, suggesting ball.json beside the cage).
  w.moveTo(800, 300);
  w.keys("i");
  ASSERT_FALSE(viewer.waitFor({"instances=1 ", "pending=0", "undo=8 "}).empty()) << viewer.last();
  ASSERT_TRUE(w.click("sigma.lock"));
  state = viewer.waitFor({"undo=9 "}, 20.0, {"sigma=suggested"});
  ASSERT_FALSE(state.empty()) << viewer.last();
  const double lockedSigma = std::stod(window::field(state, "sigma"));
  w.keys("ctrl+s");
  usleep(500000);
  w.enter();
  ASSERT_FALSE(viewer.waitFor({"modified=0"}).empty()) << viewer.last();
  ASSERT_TRUE(fs::exists(dir / "ball.json"));

  // The saved scene, read on its own.
  nlohmann::json doc;
  {
    std::ifstream in(dir / "ball.json");
    doc = nlohmann::json::parse(in);
  }
  ASSERT_EQ(doc["layers"].size(), 2u);
  const nlohmann::json& layer = doc["layers"][0];
  EXPECT_EQ(layer["name"], "squash-stretch");
  EXPECT_EQ(doc["layers"][1]["name"], "layer");
  EXPECT_EQ(doc["layers"][1]["carrier"]["lattice"]["points"], nlohmann::json({4, 4, 4}));
  EXPECT_EQ(doc["animation"]["channels"]["channel"]["keys"], nlohmann::json::parse("[[1, 0.25], [20, 1.5]]"));
  EXPECT_EQ(doc["animation"]["channels"]["channel"]["interpolation"], "monotone");
  ASSERT_TRUE(layer["sigma"].is_number());
  EXPECT_NEAR(layer["sigma"].get<double>(), lockedSigma, 1e-6 * lockedSigma);
  ASSERT_EQ(layer["instances"].size(), 1u);
  const nlohmann::json& instance = layer["instances"][0];
  EXPECT_EQ(instance["frame"], 20);
  ASSERT_TRUE(instance["sculpt"].is_string()) << instance.dump();
  const std::vector<Eigen::Vector3d> sculpt = objVertices(dir / instance["sculpt"].get<std::string>());
  const std::vector<Eigen::Vector3d> expected = expectedSculpt(objVertices(dir / "ball.obj"), 1.25);
  ASSERT_EQ(sculpt.size(), expected.size());
  double worst = 0.0, lowest = 1e300, floorY = 1e300;
  for (std::size_t v = 0; v < sculpt.size(); ++v) worst = std::max(worst, (sculpt[v] - expected[v]).norm());
  EXPECT_LT(worst, 1e-9) << "the stored sculpt is not the scale, rotation and median typed";
  // The ground pivot kept the feet down: after the scale alone nothing went
  // below the lowest point (checked on the cage scaled the same way).
  for (const Eigen::Vector3d& p : objVertices(dir / "ball.obj")) floorY = std::min(floorY, p.y());
  for (const Eigen::Vector3d& p : objVertices(dir / "ball.obj"))
    lowest = std::min(lowest, floorY + 0.8 * (p.y() - floorY));
  EXPECT_NEAR(lowest, floorY, 1e-12);

  // The saved scene opens in the viewer as it was left.
  {
    window::ViewerProcess again;
    ASSERT_TRUE(again.start({kViewer, (dir / "ball.json").string(), "--size", "900x700", "--test-hooks"}));
    EXPECT_FALSE(again
                     .waitFor({"scene=1", "layers=2 ", "layer=squash-stretch ", "channels=1 ", "keys=2 ",
                               "instances=1 ", "modified=0", "error=-"},
                              30.0, {"sigma=suggested"})
                     .empty())
        << again.last();
  }

  // Every step undone, newest first, each seen on the state line.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> undos = {
      {{"sigma=suggested", "undo=8 "}, {}},            // lock σ
      {{"instances=0 ", "pending=1", "undo=7 "}, {}},  // store
      {{"undo=6 "}, {"median=" + median}},             // median
      {{"undo=5 ", "pending=1"}, {}},                  // rotate
      {{"undo=4 ", "pending=0"}, {}},                  // scale
      {{"undo=3 ", "median=- "}, {}},                  // select all
      {{"keys=1 ", "undo=2 "}, {}},                    // the key at frame 20
      {{"channels=0 ", "keys=0 ", "undo=1 "}, {}},     // the channel
      {{"layers=1 ", "undo=0 "}, {}},                  // the layer
  };
  for (const auto& [present, absent] : undos) {
    w.moveTo(800, 300);
    w.keys("ctrl+z");
    EXPECT_FALSE(viewer.waitFor(present, 20.0, absent).empty()) << present.front() << ": " << viewer.last();
  }
}

// A glTF character in the window: the Fox's scene opens on its Walk; the Clip
// menu shows it on the Run (the shot becomes the Run's 29 frames, as bake
// --clip Run) and back; the tracker's joint is picked from the skin's joints;
// undo takes back the joint and both clips.
// Then the .gltf itself opens as a new scene, as init makes it.
TEST(ViewerWindowPanels, AGltfCharactersClipMenuAndJoints) {
  const fs::path dir = fixtures::copyAsset("fox", "panels-gltf");
  window::ViewerProcess viewer;
  ASSERT_TRUE(viewer.start({kViewer, (dir / "fox.json").string(), "--size", "1280x1000", "--test-hooks"}));
  ASSERT_FALSE(viewer.waitFor({"scene=1", "clip=Walk ", "shotLast=18 ", "joint=b_Hip_01"}).empty()) << viewer.last();
  const std::string wid = window::capture("xdotool search --sync --onlyvisible --name squashpose-viewer | head -1");
  ASSERT_FALSE(wid.empty());
  Window w(viewer, wid);

  ASSERT_TRUE(w.click("clip.menu"));
  ASSERT_TRUE(w.click("clip.Run"));
  ASSERT_FALSE(viewer.waitFor({"clip=Run ", "shotLast=29 ", "modified=1"}).empty()) << viewer.last();
  ASSERT_TRUE(w.click("clip.menu"));
  ASSERT_TRUE(w.click("clip.Walk"));
  ASSERT_FALSE(viewer.waitFor({"clip=Walk ", "shotLast=18 "}).empty()) << viewer.last();

  ASSERT_TRUE(w.click("tracker.joint"));
  ASSERT_TRUE(w.click("tracker.joint.b_Spine01_02"));
  ASSERT_FALSE(viewer.waitFor({"joint=b_Spine01_02", "undo=3 "}).empty()) << viewer.last();
  // Each clip shown is an undo step: Ctrl+Z walks back through the joint, the
  // Walk and the Run, the timeline following the clip's frames.
  w.keys("ctrl+z");
  ASSERT_FALSE(viewer.waitFor({"joint=b_Hip_01", "clip=Walk ", "undo=2 "}).empty()) << viewer.last();
  w.keys("ctrl+z");
  ASSERT_FALSE(viewer.waitFor({"clip=Run ", "shotLast=29 ", "undo=1 "}).empty()) << viewer.last();
  w.keys("ctrl+z");
  ASSERT_FALSE(viewer.waitFor({"clip=Walk ", "shotLast=18 ", "undo=0 "}).empty()) << viewer.last();

  window::ViewerProcess fresh;
  ASSERT_TRUE(fresh.start({kViewer, (dir / "Fox.gltf").string(), "--size", "900x700", "--test-hooks"}));
  EXPECT_FALSE(fresh.waitFor({"scene=1", "clip=Survey ", "shotLast=83 ", "layers=1 ", "error=-"}).empty())
      << fresh.last();
}
