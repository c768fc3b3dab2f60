// The viewer evaluates only through the Rig: at every frame of every example
// scene, for every layer as the active one, the cage the session draws is bit
// for bit the cage a Rig compiled apart from the session gives — unedited, and
// with a sculpt in progress. For the sculpt, the independent construction is
// a scene in which the active layer holds the sculpt as its only instance (a
// Delta at this frame, so α = 1 exactly there): what storing the sculpt alone
// would give. A third, arithmetic route (the sum M·(base + Σ α d) composed
// here from the rig's tables) checks that construction to rounding.
#include <gtest/gtest.h>

#include "session_fixtures.h"
#include "viewer/core/session.h"

using namespace squashpose;
using namespace squashpose::viewer;
using squashpose::deformer::EnabledInstanceIndex;

namespace {

const Viewport kView{0, 0, 800, 600};

deformer::Rig cageRig(const scene::Scene& scene) {
  deformer::RigOptions options;
  options.buildRefiner = false;
  return deformer::Rig::compile(scene, options);
}

Points3d rigCage(const deformer::Rig& rig, int frame) {
  auto ws = rig.makeWorkspace();
  Points3d cage(rig.cageVertexCount(), 3);
  rig.evaluateCage(frame, *ws, cage);
  return cage;
}

bool bitwiseEqual(const Points3d& a, const Points3d& b) {
  return a.rows() == b.rows() && (a.array() == b.array()).all();
}

// G, X, 0.1, Enter on carrier point 0.
void grabFirstPoint(Session& s) {
  s.sculpt().changeSelection([](Selection& sel) { sel.selectOnly(0); });
  OrbitCamera cam;
  cam.frame(s.view().currentBounds(), kView.aspect());
  s.sculpt().beginTransform(TransformMode::Grab, {400, 300}, cam, kView);
  ASSERT_TRUE(s.sculpt().tool().active());
  s.sculpt().tool().toggleAxis(Axis::X);
  for (char c : std::string("0.1")) s.sculpt().tool().typeCharacter(c);
  s.sculpt().updateTransform();
  s.sculpt().confirmTransform();
  ASSERT_TRUE(s.sculpt().editPending());
}

// The scene with layer `layer`'s instances replaced by one Delta instance.
scene::Scene withSculptStored(scene::Scene scene, int layer, int frame, const Points3d& delta) {
  scene::Layer& l = scene.layers[layer];
  scene::PoseInstance inst;
  inst.name = "sculpt";
  inst.frame = frame;
  inst.kind = scene::InstanceShape::Delta;
  inst.shape = delta;
  l.instances = {inst};
  l.sigma = 1.0;
  l.lambda = 0.0;
  return scene;
}

// M(frame)·(base + Σ_{l ≠ edited} Σ_i α_i d_i + W·delta), composed here.
Points3d composedByHand(const deformer::Rig& rig, int frame, int edited, const Points3d& delta) {
  Points3d local = rig.baseCage(frame);
  for (int l = 0; l < rig.layerCount(); ++l) {
    if (!rig.layerEnabled(l)) continue;
    if (l == edited) {
      const deformer::Lattice* lat = rig.lattice(l);
      local += lat ? Points3d(lat->weights * delta) : delta;
      continue;
    }
    Eigen::VectorXd alpha(rig.instanceCount(l));
    rig.alphas(l, frame, alpha);
    for (int i = 0; i < alpha.size(); ++i) local += alpha[i] * rig.instanceCageDelta(l, EnabledInstanceIndex(i));
  }
  const Eigen::Affine3d m = rig.objectTransform(frame);
  return (local * m.linear().transpose()).rowwise() + m.translation().transpose();
}

void checkExample(const std::string& name) {
  const std::string path = fixtures::sourceDir() + "/assets/" + name + "/" + name + ".json";
  const scene::Scene scene = scene::loadScene(path);
  const deformer::Rig reference = cageRig(scene);
  Session s;
  ASSERT_TRUE(s.open(path)) << s.error();
  const scene::FrameRange shot = reference.frames();
  for (int layer = 0; layer < reference.layerCount(); ++layer) {
    s.sculpt().setActiveLayer(layer);
    ASSERT_EQ(s.sculpt().activeLayer(), layer);
    for (int f = shot.first; f <= shot.last; ++f) {
      SCOPED_TRACE(name + " layer " + std::to_string(layer) + " frame " + std::to_string(f));
      s.sculpt().setFrame(f);
      ASSERT_FALSE(s.sculpt().editPending());
      ASSERT_TRUE(bitwiseEqual(s.view().output().worldCage, rigCage(reference, f)));

      grabFirstPoint(s);
      const Points3d edited = s.view().output().worldCage;
      const deformer::Rig stored = cageRig(withSculptStored(scene, layer, f, s.sculpt().editDelta()));
      ASSERT_TRUE(bitwiseEqual(edited, rigCage(stored, f)));
      const Points3d byHand = composedByHand(reference, f, layer, s.sculpt().editDelta());
      const double scale = 1.0 + byHand.cwiseAbs().maxCoeff();
      ASSERT_LT((edited - byHand).cwiseAbs().maxCoeff(), 1e-12 * scale);
    }
  }
}

}  // namespace

TEST(ViewerRigParity, Ball) { checkExample("ball"); }
TEST(ViewerRigParity, Walk) { checkExample("walk"); }
TEST(ViewerRigParity, Punch) { checkExample("punch"); }

// The sculpt starts from what the layer gives at the frame, Σ α_i d_i on its
// carrier, and the grab moves exactly the chosen point by the typed amount.
TEST(ViewerRigParity, SculptStartsFromTheLayersDeltaAtTheFrame) {
  for (const std::string name : {"ball", "punch"}) {
    Session s;
    ASSERT_TRUE(s.open(fixtures::sourceDir() + "/assets/" + name + "/" + name + ".json")) << s.error();
    const int layer = s.document().rig().layerCount() - 1;
    s.sculpt().setActiveLayer(layer);
    s.sculpt().setFrame(s.document().rig().frames().first + 7);
    const deformer::Rig& rig = s.document().rig();
    Eigen::VectorXd alpha(rig.instanceCount(layer));
    rig.alphas(layer, s.view().frame(), alpha);
    Points3d expected = Points3d::Zero(rig.carrierPointCount(layer), 3);
    for (int i = 0; i < alpha.size(); ++i)
      expected += alpha[i] * rig.instanceCarrierDelta(layer, EnabledInstanceIndex(i));
    EXPECT_LT((s.sculpt().editDelta() - expected).cwiseAbs().maxCoeff(), 1e-12) << name;

    const Points3d before = s.view().carrierWorld();
    grabFirstPoint(s);
    const Points3d moved = s.view().carrierWorld() - before;
    EXPECT_NEAR(moved(0, 0), 0.1, 1e-9) << name;
    EXPECT_NEAR(moved.row(0).tail<2>().norm(), 0.0, 1e-9) << name;
    EXPECT_LT(moved.bottomRows(moved.rows() - 1).cwiseAbs().maxCoeff(), 1e-9) << name;
  }
}
