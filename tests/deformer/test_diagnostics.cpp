// The warnings every front end shows (inspect, bake, viewer): instances too
// close for σ, instances outside the shot, and the flat list with layer names.
#include <gtest/gtest.h>

#include "base/error.h"
#include "deformer/diagnostics.h"
#include "deformer/rig.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

/// Frames 1..48, the object at height y = frame: with a raw (unnormalised)
/// y-position pose space, two instances' pose distance is their frame gap.
Scene risingScene() {
  Scene s = test::makeScene(1, 48, [](int f) { return Eigen::Vector3d(0, f, 0); });
  Layer layer;
  layer.name = "rise";
  layer.lambda = 0.01;
  layer.poseSpace.features.push_back({FeatureKind::Position, {false, true, false}, ""});
  layer.poseSpace.normalisation = Normalisation::None;
  layer.instances = {test::nullInstance("a", 10), test::nullInstance("b", 11), test::nullInstance("c", 40)};
  s.layers.push_back(layer);
  return s;
}

RigOptions cageOnly() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

TEST(Diagnostics, TooCloseIsStrictlyUnderATenthOfSigma) {
  Eigen::MatrixXd d(3, 3);
  d << 0, 0.0999, 0.1,  //
      0.0999, 0, 5,     //
      0.1, 5, 0;
  const std::vector<std::string> w = tooCloseWarnings({"p", "q", "r"}, {3, 4, 9}, d, 1.0);
  ASSERT_EQ(w.size(), 1u);  // (p, q) at 0.0999; (p, r) at exactly 0.1 σ is not under it
  EXPECT_EQ(w[0],
            "instances \"p\" (frame 3) and \"q\" (frame 4) are 0.0999 apart, under 0.1 sigma: "
            "nearly the same pose (remove one, add a pose dimension, or set lambda)");
  EXPECT_TRUE(tooCloseWarnings({"p"}, {3}, Eigen::MatrixXd::Zero(1, 1), 1.0).empty());
  EXPECT_TRUE(tooCloseWarnings({}, {}, Eigen::MatrixXd(0, 0), 1.0).empty());
}

TEST(Diagnostics, CompiledLayerReportsItsClosePairs) {
  Scene s = risingScene();
  s.layers[0].sigma = 20.0;  // frames 10 and 11 are 1 apart: under 0.1 · 20
  const Rig close = Rig::compile(s, cageOnly());
  const LayerDiagnostics& d = close.diagnostics(0);
  EXPECT_EQ(d.label, "layers[0] \"rise\"");
  EXPECT_NEAR(d.poseDistances(0, 1), 1.0, 1e-12);
  ASSERT_EQ(d.tooClose.size(), 1u);
  EXPECT_EQ(d.tooClose[0].rfind("instances \"a\" (frame 10) and \"b\" (frame 11) are 1 apart", 0), 0u) << d.tooClose[0];

  s.layers[0].sigma = 9.0;  // 1 is not under 0.9
  EXPECT_TRUE(Rig::compile(s, cageOnly()).diagnostics(0).tooClose.empty());
}

TEST(Diagnostics, OutOfShotCoversBothEndsAndSaysWhenCompileRefuses) {
  Scene s = risingScene();
  Layer& on = s.layers[0];
  on.instances = {test::nullInstance("first", 1), test::nullInstance("last", 48), test::nullInstance("before", 0),
                  test::nullInstance("after", 49)};
  on.instances[3].enabled = false;
  Layer off = on;
  off.name = "off";
  off.enabled = false;
  s.layers.push_back(off);

  const auto w = outOfShotWarnings(s);
  ASSERT_EQ(w.size(), 2u);
  const std::vector<std::string> wantOn = {
      "instance \"before\" is at frame 0, outside the animation (1..48): left out here; compile "
      "and bake refuse it",
      "instance \"after\" is at frame 49, outside the animation (1..48)"};
  EXPECT_EQ(w[0], wantOn);
  // A disabled layer is not compiled, so nothing in it is refused.
  const std::vector<std::string> wantOff = {"instance \"before\" is at frame 0, outside the animation (1..48)",
                                            "instance \"after\" is at frame 49, outside the animation (1..48)"};
  EXPECT_EQ(w[1], wantOff);

  EXPECT_THROW(Rig::compile(s, cageOnly()), InputError);
  disableOutOfShotInstances(s);
  for (const Layer& layer : s.layers) {
    EXPECT_TRUE(layer.instances[0].enabled);
    EXPECT_TRUE(layer.instances[1].enabled);
    EXPECT_FALSE(layer.instances[2].enabled);
    EXPECT_FALSE(layer.instances[3].enabled);
  }
  EXPECT_NO_THROW(Rig::compile(s, cageOnly()));
}

TEST(Diagnostics, ShotWarningsNameTheLayerInOrder) {
  Scene s = risingScene();
  s.layers[0].sigma = 1000.0;  // every pair too close, and far from the suggestion
  s.layers[0].instances.push_back(test::nullInstance("late", 60));
  s.layers[0].instances.back().enabled = false;
  const Rig rig = Rig::compile(s, cageOnly());
  const std::vector<std::string> w = shotWarnings(s, rig);
  const LayerDiagnostics& d = rig.diagnostics(0);
  ASSERT_EQ(d.tooClose.size(), 3u);
  ASSERT_FALSE(d.warnings.empty());
  ASSERT_EQ(w.size(), 1 + d.tooClose.size() + d.warnings.size());
  EXPECT_EQ(w[0], "layers[0] \"rise\": instance \"late\" is at frame 60, outside the animation (1..48)");
  for (std::size_t k = 0; k < d.tooClose.size(); ++k) EXPECT_EQ(w[1 + k], "layers[0] \"rise\": " + d.tooClose[k]);
  EXPECT_NE(w.back().find("far from the suggested"), std::string::npos) << w.back();
  EXPECT_EQ(w.back().rfind("layers[0] \"rise\": ", 0), 0u) << w.back();
}

}  // namespace
