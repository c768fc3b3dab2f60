// Frames outside the shot (docs/design.md 3.8). sampleShot refuses a range
// outside the shot with the library's InputError; the Rig's per-frame queries
// hold the shot's ends: frame first-1 evaluates exactly as first, last+1 as
// last, while first+1 and last-1 differ (so the hold is not a constant cage).
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "deformer/rig.h"
#include "deformer/shot_samples.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

// A cube rising 0.1 per frame with a squash at `first` and a stretch at `last`.
Scene risingCube(int first, int last) {
  Scene s = test::makeScene(first, last, [](int f) { return Eigen::Vector3d(0, 0.1 * f, 0); });
  Layer layer = test::positionLayer("squash-stretch", 1.0);
  layer.instances.push_back(test::sculpt("squash", first, test::scaledCube(1.2, 0.7, 1.2)));
  if (last > first) layer.instances.push_back(test::sculpt("stretch", last, test::scaledCube(0.9, 1.3, 0.9)));
  s.layers.push_back(layer);
  return s;
}

Points3d cageAt(const Rig& rig, int frame) {
  auto ws = rig.makeWorkspace();
  Points3d cage(rig.cageVertexCount(), 3);
  rig.evaluateCage(frame, *ws, cage);
  return cage;
}

std::string samplingRefusal(const Rig& rig, FrameRange frames) {
  try {
    sampleShot(rig, frames);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

RigOptions cageOnly() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

TEST(FramesOutsideShot, SampleShotTakesBothEndsAndRefusesOneBeyond) {
  const Rig rig = Rig::compile(risingCube(1, 10), cageOnly());
  EXPECT_EQ(sampleShot(rig, {1, 10}).frameCount(), 10);
  EXPECT_EQ(sampleShot(rig, {1, 1}).frameCount(), 1);
  EXPECT_EQ(sampleShot(rig, {10, 10}).frameCount(), 1);
  EXPECT_EQ(samplingRefusal(rig, {0, 10}), "frame range 0:10: outside the shot's frames 1:10");
  EXPECT_EQ(samplingRefusal(rig, {1, 11}), "frame range 1:11: outside the shot's frames 1:10");
  EXPECT_EQ(samplingRefusal(rig, {6, 5}), "frame range 6:5: the first frame is after the last");
}

TEST(FramesOutsideShot, PerFrameQueriesHoldTheShotsEnds) {
  const Rig rig = Rig::compile(risingCube(1, 10), cageOnly());
  EXPECT_EQ(cageAt(rig, 0), cageAt(rig, 1));
  EXPECT_EQ(cageAt(rig, -100), cageAt(rig, 1));
  EXPECT_EQ(cageAt(rig, 11), cageAt(rig, 10));
  EXPECT_NE(cageAt(rig, 2), cageAt(rig, 1));
  EXPECT_NE(cageAt(rig, 9), cageAt(rig, 10));
  EXPECT_EQ(rig.rawPose(0, 0), rig.rawPose(0, 1));
  EXPECT_EQ(rig.rawPose(0, 11), rig.rawPose(0, 10));
  EXPECT_TRUE(rig.objectTransform(11).isApprox(rig.objectTransform(10), 0.0));
  // At the held end the instance sculpted there is exactly back.
  Eigen::VectorXd alpha(2);
  rig.alphas(0, 11, alpha);
  EXPECT_NEAR(alpha(0), 0.0, 1e-12);
  EXPECT_NEAR(alpha(1), 1.0, 1e-12);
}

TEST(FramesOutsideShot, OneFrameShot) {
  const Rig rig = Rig::compile(risingCube(5, 5), cageOnly());
  EXPECT_EQ(sampleShot(rig, {5, 5}).frameCount(), 1);
  EXPECT_EQ(samplingRefusal(rig, {4, 5}), "frame range 4:5: outside the shot's frames 5:5");
  EXPECT_EQ(samplingRefusal(rig, {5, 6}), "frame range 5:6: outside the shot's frames 5:5");
  EXPECT_EQ(cageAt(rig, 4), cageAt(rig, 5));
  EXPECT_EQ(cageAt(rig, 6), cageAt(rig, 5));
}

}  // namespace
