// What the Rig gives an editor, checked against closed forms and the scene
// data it was compiled from (never against another Rig call alone).
#include <gtest/gtest.h>

#include "deformer/rig.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

Scene bouncing() {
  Scene s = test::makeScene(1, 20, [](int f) { return Eigen::Vector3d(0.1 * f, std::abs(std::sin(0.4 * f)), 0); });
  Layer cage = test::positionLayer("squash", 0.7);
  cage.instances = {test::sculpt("low", 8, test::scaledCube(1.3, 0.7, 1.3)),
                    test::sculpt("high", 4, test::scaledCube(0.9, 1.2, 0.9)), test::nullInstance("calm", 16)};
  cage.instances[1].enabled = false;  // compiled out, but still an instance of the layer
  Layer lattice = test::positionLayer("bend", 0.7);
  lattice.carrier = CarrierKind::Lattice;
  lattice.enabled = false;
  s.layers = {cage, lattice};
  return s;
}

RigOptions cageOnly() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

}  // namespace

TEST(RigEditing, NamesRestCageAndFlags) {
  const Scene s = bouncing();
  const Rig rig = Rig::compile(s, cageOnly());
  EXPECT_EQ(rig.layerName(0), "squash");
  EXPECT_EQ(rig.layerName(1), "bend");
  EXPECT_TRUE(rig.layerEnabled(0));
  EXPECT_FALSE(rig.layerEnabled(1));
  EXPECT_TRUE(rig.restCage() == s.cage.restPositions);
  EXPECT_FALSE(rig.hasPerVertexAnimation());
  // A disabled lattice layer has its lattice, so it can be sculpted before it is on.
  ASSERT_NE(rig.lattice(1), nullptr);
  const Lattice built = buildLattice(s.cage.restPositions, s.layers[1].lattice, "bend");
  EXPECT_EQ(rig.carrierPointCount(1), built.pointCount());
  EXPECT_TRUE(rig.carrierOriginal(1, 5) == built.restPoints);
  EXPECT_EQ(rig.carrierPointCount(0), s.cage.vertexCount());
  EXPECT_TRUE(rig.carrierOriginal(0, 5) == s.cage.restPositions);
}

TEST(RigEditing, CarrierDeltasAreSculptMinusOriginal) {
  const Scene s = bouncing();
  const Rig rig = Rig::compile(s, cageOnly());
  ASSERT_EQ(rig.instanceCount(0), 2);  // "high" is disabled
  EXPECT_TRUE(rig.instanceCarrierDelta(0, EnabledInstanceIndex(0)) ==
              s.layers[0].instances[0].shape - s.cage.restPositions);
  EXPECT_EQ(rig.instanceCarrierDelta(0, EnabledInstanceIndex(1)).cwiseAbs().maxCoeff(), 0.0);  // the null
  EXPECT_TRUE(rig.carrierDeltaOf(0, s.layers[0].instances[1]) == s.layers[0].instances[1].shape - s.cage.restPositions);
  PoseInstance delta;
  delta.kind = InstanceShape::Delta;
  delta.shape = Points3d::Constant(rig.carrierPointCount(1), 3, 0.25);
  EXPECT_TRUE(rig.carrierDeltaOf(1, delta) == delta.shape);
}

TEST(RigEditing, UndeformedCageIsTheTransformedRest) {
  const Scene s = bouncing();
  const Rig rig = Rig::compile(s, cageOnly());
  Points3d world(rig.cageVertexCount(), 3);
  for (int f : {1, 7, 20}) {
    rig.evaluateUndeformedCage(f, world);
    // makeScene animates a translation only: rest + the tracker's key at f.
    const Eigen::Vector3d t(0.1 * f, std::abs(std::sin(0.4 * f)), 0);
    EXPECT_LT(((s.cage.restPositions.rowwise() + t.transpose()) - world).cwiseAbs().maxCoeff(), 1e-12) << f;
    // The origin tracker's path is M(f)·0.
    EXPECT_LT((rig.trackerPath(0).row(f - 1).transpose() - t).norm(), 1e-12) << f;
  }
}

TEST(RigEditing, LayerDeltaAtAnInstanceFrameIsItsSculpt) {
  const Scene s = bouncing();
  const Rig rig = Rig::compile(s, cageOnly());
  auto ws = rig.makeWorkspace();
  Points3d delta(rig.carrierPointCount(0), 3);
  // λ = 0 interpolates: at "low"'s frame the layer gives low's delta, at the null's nothing.
  rig.layerCarrierDelta(0, 8, *ws, delta);
  EXPECT_LT((delta - (s.layers[0].instances[0].shape - s.cage.restPositions)).cwiseAbs().maxCoeff(), 1e-9);
  rig.layerCarrierDelta(0, 16, *ws, delta);
  EXPECT_LT(delta.cwiseAbs().maxCoeff(), 1e-9);
  Points3d latticeDelta = Points3d::Ones(rig.carrierPointCount(1), 3);
  rig.layerCarrierDelta(1, 8, *ws, latticeDelta);  // disabled: nothing
  EXPECT_EQ(latticeDelta.cwiseAbs().maxCoeff(), 0.0);
}

TEST(RigEditing, ALoneEditIsTheTransformedRestPlusTheDelta) {
  const Scene s = bouncing();
  const Rig rig = Rig::compile(s, cageOnly());
  auto ws = rig.makeWorkspace();
  const Points3d d = s.layers[0].instances[1].shape - s.cage.restPositions;
  Points3d world(rig.cageVertexCount(), 3);
  rig.evaluateEditedCage(11, {0, &d, false}, *ws, world);
  const Eigen::Vector3d t(0.1 * 11, std::abs(std::sin(0.4 * 11)), 0);
  EXPECT_LT((((s.cage.restPositions + d).rowwise() + t.transpose()) - world).cwiseAbs().maxCoeff(), 1e-12);
  // On a disabled layer an edit adds nothing.
  const Points3d big = Points3d::Constant(rig.carrierPointCount(1), 3, 5.0);
  rig.evaluateEditedCage(11, {1, &big, false}, *ws, world);
  EXPECT_LT(((s.cage.restPositions.rowwise() + t.transpose()) - world).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(rig.poseDistance(0, 11, 11), 0.0);
  EXPECT_NEAR(rig.poseDistance(0, 4, 8), (rig.normalisedPose(0, 4) - rig.normalisedPose(0, 8)).norm(), 1e-15);
}
