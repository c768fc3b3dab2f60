// The sidebar's point edits through the Session: the selection's median typed
// as numbers, "reset to original", and what a new instance starts from. The
// expected positions are worked out here from the cage file and the scene's
// transform keys (closed forms), not by the rig.
#include <gtest/gtest.h>

#include <cmath>

#include "deformer/diagnostics.h"
#include "scene/scene_io.h"
#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {

const Viewport kView{0, 0, 800, 600};

// The ball turned 90° about Y and scaled by 2 on X (a fixed transform), so a
// world offset is not the object-local one.
const char* kTurnedScene = R"({
  "squashpose": 1,
  "cage": "ball.obj",
  "animation": {"fps": 24, "frames": [1, 9],
    "transform": {"interpolation": "linear", "keys": [
      {"frame": 1, "translate": [1, 2, 3], "rotate": [0, 90, 0], "scale": [2, 1, 1]}]}},
  "layers": [{"name": "squash", "pose": {"tracker": "origin",
    "features": [{"type": "position", "mask": "y"}]},
    "instances": [{"name": "top", "frame": 1, "null": true}]}]
})";

/// World position of rest vertex `v` under kTurnedScene's M = T·R·S.
Eigen::Vector3d turnedWorld(const Session& s, int v) {
  const Eigen::Vector3d p = s.document().scene().cage.restPositions.row(v);
  // Ry(90°): (x, y, z) -> (z, y, -x), after scaling x by 2.
  return Eigen::Vector3d(1, 2, 3) + Eigen::Vector3d(p.z(), p.y(), -2 * p.x());
}

void grabY(Session& s, const std::string& typed) {
  OrbitCamera cam;
  cam.frame(s.view().currentBounds(), kView.aspect());
  s.sculpt().beginTransform(TransformMode::Grab, {400, 300}, cam, kView);
  ASSERT_TRUE(s.sculpt().tool().active());
  s.sculpt().tool().toggleAxis(Axis::Y);
  for (char c : typed) s.sculpt().tool().typeCharacter(c);
  s.sculpt().updateTransform();
  s.sculpt().confirmTransform();
}

/// Rest vertex `vertex` under the bounce's linear translation: y 2 at frame 1 to 0.5 at frame 9.
Eigen::Vector3d bounceOriginal(const Session& s, int frame, int vertex) {
  Eigen::Vector3d p = s.document().scene().cage.restPositions.row(vertex).transpose();
  p.y() += 2.0 - 1.5 * (frame - 1) / 8.0;
  return p;
}

int topVertex(const Session& s) {
  int best = 0;
  for (int i = 0; i < s.view().carrierWorld().rows(); ++i)
    if (s.view().carrierWorld()(i, 1) > s.view().carrierWorld()(best, 1)) best = i;
  return best;
}

}  // namespace

TEST(ViewerSessionItem, TheTypedMedianMovesTheSelectionThereInOneStep) {
  Session s;
  ASSERT_TRUE(s.setScene(scene::parseScene(kTurnedScene, fixtures::sourceDir() + "/assets/cages/turned.json")))
      << s.error();
  EXPECT_FALSE(s.sculpt().selectionMedian());
  const std::vector<int> picked{0, 3, 7};
  s.sculpt().changeSelection([&](Selection& sel) { sel.add(picked); });
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int v : picked) mean += turnedWorld(s, v) / 3.0;
  ASSERT_TRUE(s.sculpt().selectionMedian());
  EXPECT_LT((*s.sculpt().selectionMedian() - mean).norm(), 1e-12);

  const Eigen::Vector3d offset(0.25, -0.5, 0.125);
  const Points3d before = s.view().carrierWorld();
  ASSERT_TRUE(s.sculpt().setSelectionMedian(mean + offset));
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_LT((*s.sculpt().selectionMedian() - (mean + offset)).norm(), 1e-12);
  for (int v = 0; v < before.rows(); ++v) {
    const bool moved = std::find(picked.begin(), picked.end(), v) != picked.end();
    const Eigen::Vector3d expected = turnedWorld(s, v) + (moved ? offset : Eigen::Vector3d::Zero());
    EXPECT_LT((s.view().carrierWorld().row(v).transpose() - expected).norm(), 1e-12) << v;
  }
  // Stored, the instance's sculpt is object-local: the offset undone by R·S.
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  const scene::PoseInstance& inst = s.document().scene().layers[0].instances[0];
  const Eigen::Vector3d local =
      inst.shape.row(picked[0]).transpose() - s.document().scene().cage.restPositions.row(picked[0]).transpose();
  EXPECT_LT((local - Eigen::Vector3d(-0.0625, -0.5, 0.25)).norm(), 1e-12) << local.transpose();

  ASSERT_TRUE(s.document().undo());  // the store
  ASSERT_TRUE(s.document().undo());  // the median: one step
  EXPECT_FALSE(s.sculpt().editPending());
  EXPECT_LT((s.view().carrierWorld() - before).norm(), 1e-12);
  ASSERT_TRUE(s.document().undo());  // the selection
  EXPECT_FALSE(s.document().canUndo());
  // Nothing selected: nothing to move.
  EXPECT_FALSE(s.sculpt().setSelectionMedian(mean));
}

TEST(ViewerSessionItem, ResetPutsTheSelectionBackToTheAnimationAlone) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  // A squash stored at the contact frame (9) with every vertex moved down.
  s.sculpt().setFrame(9);
  s.sculpt().changeSelection([](Selection& sel) { sel.selectAll(); });
  grabY(s, "-0.2");
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  s.sculpt().setFrame(8);  // the blend is there too
  const int v = topVertex(s);
  ASSERT_GT((s.view().carrierWorld().row(v).transpose() - bounceOriginal(s, 8, v)).norm(), 1e-3);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  const Points3d blended = s.view().carrierWorld();
  ASSERT_TRUE(s.sculpt().resetSelectionToOriginal());
  EXPECT_TRUE(s.sculpt().editPending());
  EXPECT_LT((s.view().carrierWorld().row(v).transpose() - bounceOriginal(s, 8, v)).norm(), 1e-12);
  for (int w = 0; w < blended.rows(); ++w)
    if (w != v) {
      EXPECT_EQ(s.view().carrierWorld().row(w), blended.row(w)) << w;
    }
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  EXPECT_LT(
      (s.document().scene().layers[0].instances.back().shape.row(v) - s.document().scene().cage.restPositions.row(v))
          .norm(),
      1e-12);
  ASSERT_TRUE(s.document().undo());
  ASSERT_TRUE(s.document().undo());
  EXPECT_FALSE(s.sculpt().editPending());
  EXPECT_EQ(s.view().carrierWorld(), blended);
}

TEST(ViewerSessionItem, ANewInstanceStartsFromTheBlendOrTheOriginal) {
  Session s;
  ASSERT_TRUE(s.setScene(fixtures::bounceScene())) << s.error();
  EXPECT_EQ(s.sculpt().start(), Sculpt::Start::CurrentBlend);  // as before the choice existed
  s.sculpt().setFrame(9);
  s.sculpt().changeSelection([](Selection& sel) { sel.selectAll(); });
  grabY(s, "-0.2");
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();

  // Current blend: a move at frame 7 starts from what the layer gives there.
  s.sculpt().setFrame(7);
  const Points3d blend7 = s.view().carrierWorld();
  const int v = topVertex(s);
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  grabY(s, "0.1");
  EXPECT_NEAR(s.view().carrierWorld()(v, 1), blend7(v, 1) + 0.1, 1e-12);
  const int other = v == 0 ? 1 : 0;
  EXPECT_EQ(s.view().carrierWorld().row(other), blend7.row(other));
  ASSERT_TRUE(s.document().undo());

  // Original: the same move starts from the undeformed shape at this frame.
  s.sculpt().setStart(Sculpt::Start::Original);
  EXPECT_EQ(s.view().carrierWorld(), blend7);  // choosing changes nothing shown
  grabY(s, "0.1");
  EXPECT_LT(
      (s.view().carrierWorld().row(v).transpose() - (bounceOriginal(s, 7, v) + Eigen::Vector3d(0, 0.1, 0))).norm(),
      1e-12);
  EXPECT_LT((s.view().carrierWorld().row(other).transpose() - bounceOriginal(s, 7, other)).norm(), 1e-12);
  ASSERT_TRUE(s.document().undo());
  EXPECT_EQ(s.view().carrierWorld(), blend7);

  // A cancelled move shows the blend again.
  {
    OrbitCamera cam;
    cam.frame(s.view().currentBounds(), kView.aspect());
    s.sculpt().beginTransform(TransformMode::Grab, {400, 300}, cam, kView);
    s.sculpt().cancelTransform();
  }
  EXPECT_FALSE(s.sculpt().editPending());
  EXPECT_EQ(s.view().carrierWorld(), blend7);

  // I without an edit stores the original there; at a frame with an instance
  // the sculpt starts from that instance's shape as the rig gives it.
  ASSERT_TRUE(s.sculpt().storeInstance()) << s.error();
  const scene::PoseInstance& at7 = s.document().scene().layers[0].instances.back();
  ASSERT_EQ(at7.frame, 7);
  EXPECT_LT((at7.shape - s.document().scene().cage.restPositions).norm(), 1e-12);
  s.sculpt().setFrame(9);
  const Points3d squash = s.view().carrierWorld();
  s.sculpt().changeSelection([&](Selection& sel) { sel.selectOnly(v); });
  grabY(s, "0.1");
  EXPECT_EQ(s.view().carrierWorld().row(other), squash.row(other));
}

// The window's warnings are the library's list, out-of-shot instances included.
TEST(ViewerSessionItem, WarningsAreTheShotsWarnings) {
  scene::Scene scene = fixtures::bounceScene();
  scene::PoseInstance late;
  late.name = "late";
  late.frame = 40;  // the shot ends at 17
  late.enabled = false;
  scene.layers[0].instances.push_back(late);
  Session s;
  ASSERT_TRUE(s.setScene(scene)) << s.error();
  bool named = false;
  for (const std::string& w : s.document().warnings())
    named = named || (w.find("late") != std::string::npos && w.find("40") != std::string::npos);
  EXPECT_TRUE(named) << "no warning names the instance outside the shot";
  EXPECT_EQ(s.document().warnings(), deformer::shotWarnings(s.document().scene(), s.document().rig()));
}
