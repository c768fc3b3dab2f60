#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <tuple>

#include "base/file_io.h"
#include "session_fixtures.h"
#include "viewer/core/cached.h"
#include "viewer/core/session.h"
#include "support/scratch_dir.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {
const Viewport kView{0, 0, 800, 600};

OrbitCamera frontCamera(const Session& s) {
  OrbitCamera c;
  c.yaw = 0;
  c.pitch = 0;
  c.frame(s.view().currentBounds(), kView.aspect());
  return c;
}

// Grabs the selection by a typed distance along an axis, as G, Y, 0.2, Enter do.
void grab(Session& s, Axis axis, const std::string& typed) {
  const OrbitCamera cam = frontCamera(s);
  s.sculpt().beginTransform(TransformMode::Grab, {400, 300}, cam, kView);
  ASSERT_TRUE(s.sculpt().tool().active());
  s.sculpt().tool().toggleAxis(axis);
  for (char c : typed) s.sculpt().tool().typeCharacter(c);
  s.sculpt().updateTransform();
  s.sculpt().confirmTransform();
}

// Selects vertex v at `frame`, grabs it by a typed distance and stores the sculpt.
void storeGrab(Session& s, int frame, int v, Axis axis, const std::string& typed) {
  s.sculpt().setFrame(frame);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  grab(s, axis, typed);
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
}

int topVertex(const Session& s) {
  int best = 0;
  for (int i = 0; i < s.view().carrierWorld().rows(); ++i)
    if (s.view().carrierWorld()(i, 1) > s.view().carrierWorld()(best, 1)) best = i;
  return best;
}
}  // namespace

TEST(ViewerSession, BrokenSceneIsAnErrorAndKeepsWhatWasOpen) {
  Session s;
  EXPECT_FALSE(s.open("/nonexistent/scene.json"));
  EXPECT_FALSE(s.hasScene());
  EXPECT_NE(s.error().find("scene.json"), std::string::npos) << s.error();
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  EXPECT_TRUE(s.error().empty());
  const std::string broken = (squashpose::test::scratchDir("session-broken") / "squashpose-broken.json").string();
  squashpose::writeFileAtomically(broken, "{\"squashpose\": 1, \"cage\": 12");
  EXPECT_FALSE(s.open(broken));
  EXPECT_NE(s.error().find("squashpose-broken.json"), std::string::npos) << s.error();
  EXPECT_TRUE(s.hasScene());
  EXPECT_EQ(s.document().scene().layers.size(), 1u);
}

TEST(ViewerSession, UneditedFrameIsTheRigsEvaluation) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(5);
  auto ws = s.document().rig().makeWorkspace();
  Points3d cage(s.document().rig().cageVertexCount(), 3);
  s.document().rig().evaluateCage(5, *ws, cage);
  EXPECT_TRUE(s.view().output().worldCage.isApprox(cage, 1e-12));
  EXPECT_EQ(s.view().output().positions.rows(), s.view().refiner().outputVertexCount());
  EXPECT_FALSE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().output().volumeRatio, 1.0, 1e-6);  // float surface
}

TEST(ViewerSession, GrabStoreUndoRedo) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(9);
  const int v = topVertex(s);
  const Eigen::Vector3d before = s.view().carrierWorld().row(v);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  grab(s, Axis::Y, "-0.3");
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().carrierWorld()(v, 1), before.y() - 0.3, 1e-9);
  EXPECT_NEAR(s.view().output().worldCage(v, 1), before.y() - 0.3, 1e-9);
  EXPECT_LT(s.view().output().volumeRatio, 1.0);

  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  EXPECT_FALSE(s.sculpt().editPending());
  ASSERT_EQ(s.document().scene().layers[0].instances.size(), 2u);
  EXPECT_EQ(s.document().scene().layers[0].instances[1].frame, 9);
  EXPECT_EQ(s.document().rig().instanceCount(0), 2);
  // λ = 0: the re-solved layer gives the sculpt back exactly at its frame.
  EXPECT_NEAR(s.view().output().worldCage(v, 1), before.y() - 0.3, 1e-9);
  EXPECT_TRUE(s.document().modified());

  // The deformation comes back when the pose comes back, fades away elsewhere.
  s.sculpt().setFrame(1);
  EXPECT_NEAR(s.view().output().worldCage(v, 1), s.view().undeformed().worldCage(v, 1), 1e-9);

  ASSERT_TRUE(s.document().undo());  // the store (and back to frame 9 with the sculpt pending)
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), 1u);
  EXPECT_EQ(s.view().frame(), 9);
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().carrierWorld()(v, 1), before.y() - 0.3, 1e-9);
  ASSERT_TRUE(s.document().undo());  // the grab
  EXPECT_FALSE(s.sculpt().editPending());
  EXPECT_NEAR(s.view().carrierWorld()(v, 1), before.y(), 1e-9);
  ASSERT_TRUE(s.document().redo());
  ASSERT_TRUE(s.document().redo());
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), 2u);
  EXPECT_EQ(s.view().frame(), 1);  // redo returns to where the store was undone
  s.sculpt().setFrame(9);
  EXPECT_NEAR(s.view().output().worldCage(v, 1), before.y() - 0.3, 1e-9);
}

TEST(ViewerSession, CancelledGrabChangesNothing) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().changeSelection([](Selection& sel) { sel.selectAll(); });
  const Points3d before = s.view().carrierWorld();
  const OrbitCamera cam = frontCamera(s);
  s.sculpt().beginTransform(TransformMode::Scale, {500, 300}, cam, kView);
  s.sculpt().tool().setMouse({600, 300});
  s.sculpt().updateTransform();
  EXPECT_FALSE(s.view().carrierWorld().isApprox(before));
  s.sculpt().cancelTransform();
  EXPECT_TRUE(s.view().carrierWorld().isApprox(before));
  EXPECT_FALSE(s.sculpt().editPending());
}

TEST(ViewerSession, LeavingAnUnstoredSculptIsUndoable) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(9);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(topVertex(s)); });
  grab(s, Axis::X, "0.5");
  const Points3d sculpt = s.view().carrierWorld();
  s.sculpt().setFrame(10);
  EXPECT_FALSE(s.sculpt().editPending());
  ASSERT_TRUE(s.document().undo());
  EXPECT_EQ(s.view().frame(), 9);
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_TRUE(s.view().carrierWorld().isApprox(sculpt));
}

TEST(ViewerSession, UnsolvableEditIsRefusedAndRolledBack) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  // Frame 17 has the same height as frame 1; with velocity masked out it has the same pose.
  ASSERT_TRUE(s.document().editLayer(
      0, [](scene::Layer& l) { l.poseSpace.features.resize(1); }, "drop velocity"))
      << s.error();
  s.sculpt().setFrame(17);
  EXPECT_FALSE(s.sculpt().storeNullInstance());
  EXPECT_NE(s.error().find("top"), std::string::npos) << s.error();
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), 1u);
  EXPECT_EQ(s.document().rig().instanceCount(0), 1);
  // The layer is still solvable and editable.
  s.sculpt().setFrame(9);
  EXPECT_TRUE(s.sculpt().storeNullInstance()) << s.error();
}

TEST(ViewerSession, InstanceListEdits) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.sculpt().setFrame(5);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  EXPECT_TRUE(s.document().renameInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), "falling"));
  EXPECT_FALSE(s.document().renameInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), "top"));
  EXPECT_FALSE(s.document().retimeInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), 1));
  EXPECT_TRUE(s.document().retimeInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), 6));
  EXPECT_EQ(s.document().scene().layers[0].instances[1].frame, 6);
  EXPECT_TRUE(s.document().setInstanceEnabled(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), false));
  EXPECT_EQ(s.document().rig().instanceCount(0), 1);
  EXPECT_TRUE(s.document().removeInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1)));
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), 1u);
  while (s.document().canUndo()) s.document().undo();
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), 1u);
  EXPECT_EQ(s.view().frame(), 5);
}

TEST(ViewerSession, ContinuousEditIsOneUndoStep) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  s.document().beginContinuousEdit("sigma");
  for (double sigma : {0.5, 0.7, 0.9})
    ASSERT_TRUE(s.document().editLayer(
        0, [&](scene::Layer& l) { l.sigma = sigma; }, "sigma"));
  s.document().endContinuousEdit();
  EXPECT_EQ(s.document().rig().diagnostics(0).sigma, 0.9);
  ASSERT_TRUE(s.document().undo());
  EXPECT_FALSE(s.document().scene().layers[0].sigma.has_value());
  EXPECT_FALSE(s.document().canUndo());
}

TEST(ViewerSession, SaveAndReloadKeepTheNewInstance) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "save");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  s.sculpt().setFrame(40);
  const int v = topVertex(s);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  grab(s, Axis::Y, "0.25");
  const Eigen::Vector3d moved = s.view().carrierWorld().row(v);
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  ASSERT_TRUE(s.document().save()) << s.error();
  EXPECT_FALSE(s.document().modified());

  Session again;
  ASSERT_TRUE(again.open(path)) << again.error();
  const auto& inst = again.document().scene().layers[0].instances;
  ASSERT_EQ(inst.size(), s.document().scene().layers[0].instances.size());
  EXPECT_EQ(inst.back().frame, 40);
  again.sculpt().setFrame(40);
  EXPECT_NEAR(again.view().output().worldCage(v, 1), moved.y(), 1e-9);
  EXPECT_TRUE(again.view().output().worldCage.isApprox(s.view().output().worldCage, 1e-9));
}

TEST(ViewerSession, AutosaveIsSelfContained) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "autosave");
  Session s;
  ASSERT_TRUE(s.open((dir / "ball.json").string())) << s.error();
  EXPECT_EQ(s.document().autosavePath(), (dir / "ball.autosave.json").string());
  EXPECT_FALSE(s.document().autosave());  // nothing to save yet
  s.sculpt().setFrame(30);
  ASSERT_TRUE(s.sculpt().storeNullInstance());
  const auto filesBefore = std::distance(std::filesystem::directory_iterator(dir), {});
  ASSERT_TRUE(s.document().autosave()) << s.error();
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), filesBefore + 1);
  Session restored;
  ASSERT_TRUE(restored.open(s.document().autosavePath())) << restored.error();
  restored.sculpt().setFrame(15);
  s.sculpt().setFrame(15);
  EXPECT_TRUE(restored.view().output().worldCage.isApprox(s.view().output().worldCage, 1e-9));
}

TEST(ViewerSession, LatticeLayerEditsLatticePoints) {
  Session s;
  ASSERT_TRUE(s.open(fixtures::sourceDir() + "/assets/punch/punch.json")) << s.error();
  int lattice = -1;
  for (int l = 0; l < static_cast<int>(s.document().scene().layers.size()); ++l)
    if (s.document().scene().layers[l].carrier == scene::CarrierKind::Lattice) lattice = l;
  ASSERT_GE(lattice, 0);
  s.sculpt().setActiveLayer(lattice);
  ASSERT_TRUE(s.sculpt().activeIsLattice());
  EXPECT_EQ(s.view().carrierPointCount(), s.sculpt().activeLattice()->pointCount());
  const Points3d cageBefore = s.view().output().worldCage;
  s.sculpt().changeSelection([](Selection& sel) { sel.selectOnly(0); });
  grab(s, Axis::Z, "0.2");
  EXPECT_FALSE(s.view().output().worldCage.isApprox(cageBefore));
  EXPECT_TRUE(s.sculpt().storeInstance()) << s.error();
}

TEST(ViewerSession, GhostsAreTheNearestInstancesInPoseSpace) {
  Session s;
  ASSERT_TRUE(s.open(fixtures::sourceDir() + "/assets/ball/ball.json")) << s.error();
  s.sculpt().setFrame(15);
  const auto all = s.view().ghosts(0);
  EXPECT_EQ(static_cast<int>(all.size()), s.document().rig().instanceCount(0));
  const auto two = s.view().ghosts(2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].frame, 15);  // the squash itself
  EXPECT_NEAR(two[0].poseDistance, 0.0, 1e-12);
  EXPECT_LE(two[0].poseDistance, two[1].poseDistance);
  EXPECT_EQ(two[0].positions->rows(), s.view().refiner().outputVertexCount());
}

TEST(ViewerSession, PlotPathAndVolumeCurve) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  const PosePlotData& p = s.view().posePlot();
  EXPECT_EQ(p.dimensionNames.size(), 2u);
  EXPECT_EQ(p.normalised.rows(), 17);
  EXPECT_EQ(p.alphas.cols(), 1);
  const auto& path = s.view().trackerPath();
  ASSERT_EQ(path.size(), 17u);
  EXPECT_NEAR(path[8].y(), 0.5, 1e-12);
  while (s.view().advanceVolumeCurve(1000)) {
  }
  for (double r : s.view().volumeCurve()) EXPECT_NEAR(r, 1.0, 1e-5);  // float surface  // a null deforms nothing
}

TEST(ViewerSession, DisplayLevelRebuildsTheRefiner) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  const int before = s.view().refiner().outputVertexCount();
  ASSERT_TRUE(s.view().setDisplay({2, true}));
  EXPECT_GT(s.view().refiner().outputVertexCount(), before);
  EXPECT_EQ(s.view().output().positions.rows(), s.view().refiner().outputVertexCount());
  EXPECT_EQ(s.view().triangles().size() % 3, 0u);
}

namespace {
std::set<std::string> objFiles(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".obj") out.insert(e.path().filename().string());
  return out;
}
}  // namespace

// A renamed instance's sculpt file, written by this session, is renamed with
// it after the scene is saved; files the session did not write are never touched.
TEST(ViewerSession, RenamingAnInstanceRenamesTheSculptFileTheSessionWrote) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "rename");
  const std::string path = (dir / "ball.json").string();
  squashpose::writeFileAtomically((dir / "ball.squash-stretch.landing.obj").string(), "# not the viewer's\n");
  const std::set<std::string> before = objFiles(dir);
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  s.sculpt().setFrame(31);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(topVertex(s)); });
  grab(s, Axis::Y, "0.2");
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  const int index = static_cast<int>(s.document().scene().layers[0].instances.size()) - 1;
  ASSERT_EQ(s.document().scene().layers[0].instances[index].name, "pose-31");
  ASSERT_TRUE(s.document().save()) << s.error();
  std::set<std::string> expected = before;
  expected.insert("ball.squash-stretch.pose-31.obj");
  EXPECT_EQ(objFiles(dir), expected);

  ASSERT_TRUE(s.document().renameInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(index), "squash-land"))
      << s.error();
  // A sculpt loaded from its own file keeps that file under any name.
  ASSERT_TRUE(s.document().renameInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(1), "the-squash"))
      << s.error();
  ASSERT_TRUE(s.document().save()) << s.error();
  expected.erase("ball.squash-stretch.pose-31.obj");
  expected.insert("ball.squash-stretch.squash-land.obj");
  EXPECT_EQ(objFiles(dir), expected);

  // Renamed onto the name of a file the session did not write: that file is
  // kept and the sculpt goes to a free name; nothing the session did not write is deleted.
  ASSERT_TRUE(s.document().renameInstance(s.sculpt().activeLayer(), deformer::SceneInstanceIndex(index), "landing"))
      << s.error();
  ASSERT_TRUE(s.document().save()) << s.error();
  expected.erase("ball.squash-stretch.squash-land.obj");
  expected.insert("ball.squash-stretch.landing-2.obj");
  EXPECT_EQ(objFiles(dir), expected);
  EXPECT_EQ(squashpose::readWholeFile((dir / "ball.squash-stretch.landing.obj").string()), "# not the viewer's\n");

  Session again;
  ASSERT_TRUE(again.open(path)) << again.error();
  again.sculpt().setFrame(31);
  s.sculpt().setFrame(31);
  EXPECT_EQ(again.document().scene().layers[0].instances[index].name, "landing");
  EXPECT_EQ(again.document().scene().layers[0].instances[1].sculptFile, "ball_squash.obj");
  EXPECT_TRUE(again.view().output().worldCage.isApprox(s.view().output().worldCage, 1e-12));
}

TEST(ViewerSession, TheDisplayLevelIsTheScenesViewportLevelAndIsSaved) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "viewport-level");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  const int bakeLevel = s.document().scene().output.level;
  ASSERT_FALSE(s.document().scene().output.viewportLevel.has_value());
  EXPECT_EQ(s.view().display().level, std::min(bakeLevel, 5));  // none saved: the bake's level
  const int viewport = bakeLevel == 1 ? 2 : 1;
  const int verticesBefore = s.view().refiner().outputVertexCount();
  ASSERT_TRUE(s.view().setDisplay({viewport, s.view().display().limit})) << s.error();
  EXPECT_NE(s.view().refiner().outputVertexCount(), verticesBefore);
  EXPECT_TRUE(s.document().modified());
  ASSERT_TRUE(s.document().save()) << s.error();
  EXPECT_NE(squashpose::readWholeFile(path).find("\"viewportLevel\": " + std::to_string(viewport)), std::string::npos);

  Session again;
  ASSERT_TRUE(again.open(path)) << again.error();
  EXPECT_EQ(again.view().display().level, viewport);
  EXPECT_EQ(again.document().scene().output.level, bakeLevel);  // the bake's level is untouched
  EXPECT_EQ(again.view().refiner().outputVertexCount(), s.view().refiner().outputVertexCount());
  // A level for this session only leaves the scene as it is.
  ASSERT_TRUE(again.view().setDisplay({viewport == 1 ? 2 : 1, again.view().display().limit}, false));
  EXPECT_FALSE(again.document().modified());
  EXPECT_EQ(again.document().scene().output.viewportLevel, viewport);
}

// Undo back to the state on disk is unmodified again, as in Blender and Maya;
// an edit undo does not take back (the viewport level) keeps it modified.
TEST(ViewerSession, UndoBackToTheSavedStateIsUnmodified) {
  const std::filesystem::path dir = fixtures::copyAsset("ball", "undo-saved");
  const std::string path = (dir / "ball.json").string();
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  const int v = topVertex(s);
  storeGrab(s, 40, v, Axis::Y, "0.25");
  ASSERT_TRUE(s.document().save()) << s.error();
  ASSERT_FALSE(s.document().modified());

  ASSERT_TRUE(s.document().undo());  // the store
  EXPECT_TRUE(s.document().modified());
  ASSERT_TRUE(s.document().redo());
  EXPECT_FALSE(s.document().modified());

  // Another edit, undone: back on disk's state.
  storeGrab(s, 20, v, Axis::X, "0.1");
  EXPECT_TRUE(s.document().modified());
  while (s.document().modified() && s.document().canUndo()) ASSERT_TRUE(s.document().undo());
  EXPECT_FALSE(s.document().modified());
  Session onDisk;
  ASSERT_TRUE(onDisk.open(path)) << onDisk.error();
  EXPECT_EQ(s.document().scene().layers[0].instances.size(), onDisk.document().scene().layers[0].instances.size());

  // The viewport level has no undo step: undoing the edits after it leaves it unsaved.
  storeGrab(s, 20, v, Axis::X, "0.1");
  const int level = s.view().display().level == 1 ? 2 : 1;
  ASSERT_TRUE(s.view().setDisplay({level, s.view().display().limit})) << s.error();
  ASSERT_TRUE(s.document().undo());
  EXPECT_TRUE(s.document().modified());

  // A selection leaves the scene as it is: saved after one, undoing it is still the file's scene.
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(topVertex(s) == 0 ? 1 : 0); });
  ASSERT_TRUE(s.document().save()) << s.error();
  ASSERT_TRUE(s.document().undo());  // the selection
  EXPECT_FALSE(s.document().modified());

  // Saved in the middle of a drag: neither the state before it nor the one after is on disk.
  ASSERT_TRUE(s.document().save()) << s.error();
  s.document().beginContinuousEdit("sigma");
  ASSERT_TRUE(s.document().editLayer(
      0, [](scene::Layer& l) { l.sigma = 0.5; }, "sigma"));
  ASSERT_TRUE(s.document().save()) << s.error();
  ASSERT_TRUE(s.document().editLayer(
      0, [](scene::Layer& l) { l.sigma = 0.7; }, "sigma"));
  s.document().endContinuousEdit();
  ASSERT_TRUE(s.document().undo());
  EXPECT_TRUE(s.document().modified());
  ASSERT_TRUE(s.document().redo());
  EXPECT_TRUE(s.document().modified());
}

// The one cache-validity rule of the session's parts: a value is rebuilt when,
// and only when, it is asked for with another key than it was built for.
TEST(ViewerCached, RebuildsOnlyForAnotherKey) {
  Cached<int, std::tuple<Revision, int>> cached;
  int builds = 0;
  const auto build = [&](int& v) { v = ++builds * 10; };
  EXPECT_FALSE(cached.builtFor({0, 0}));
  EXPECT_EQ(cached.get({0, 0}, build), 10);  // never built: builds
  EXPECT_EQ(cached.get({0, 0}, build), 10);
  EXPECT_EQ(cached.get({1, 0}, build), 20);  // another revision
  EXPECT_EQ(cached.get({1, 3}, build), 30);  // another frame
  EXPECT_EQ(cached.get({1, 3}, build), 30);
  cached.value() = 7;  // edited in place: still built for its key
  EXPECT_EQ(cached.get({1, 3}, build), 7);
  cached.forget();
  EXPECT_EQ(cached.get({1, 3}, build), 40);
  EXPECT_EQ(builds, 4);
}

// The session's caches follow their sources without being reset: an edit
// that re-solves the rig changes the plot, and undoing it gives the first
// plot's values back.
TEST(ViewerSession, ViewsFollowTheRigRevision) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  const Revision before = s.document().rigRevision();
  const Eigen::MatrixXd alphas = s.view().posePlot().alphas;
  s.sculpt().setFrame(9);
  ASSERT_TRUE(s.sculpt().storeNullInstance()) << s.error();
  EXPECT_NE(s.document().rigRevision(), before);
  EXPECT_EQ(s.view().posePlot().alphas.cols(), alphas.cols() + 1);
  ASSERT_TRUE(s.document().undo());
  ASSERT_EQ(s.view().posePlot().alphas.cols(), alphas.cols());
  EXPECT_EQ(s.view().posePlot().alphas, alphas);
}
