#include <gtest/gtest.h>

#include "viewer/core/transform_tool.h"

using namespace squashpose::viewer;

namespace {
const Viewport kView{0, 0, 800, 600};

// Camera looking straight down -Z at the origin: screen x = world x, screen up = world y.
OrbitCamera frontCamera() {
  OrbitCamera c;
  c.yaw = 0;
  c.pitch = 0;
  c.distance = 5;
  return c;
}

Points3d line() {
  Points3d p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  return p;
}

Selection select(int n, std::initializer_list<int> idx) {
  Selection s;
  s.resize(n);
  s.add(std::vector<int>(idx));
  return s;
}
}  // namespace

TEST(ViewerGrab, FollowsTheMouseInTheViewPlane) {
  TransformTool t;
  const OrbitCamera cam = frontCamera();
  const Points3d p = line();
  t.begin(TransformMode::Grab, select(4, {0}), p, {400, 300}, cam, kView, {});
  ASSERT_TRUE(t.active());
  const double s = cam.worldPerPixel(5, kView);
  t.setMouse({450, 280});
  EXPECT_NEAR(t.current()(0, 0), 50 * s, 1e-9);
  EXPECT_NEAR(t.current()(0, 1), 20 * s, 1e-9);
  EXPECT_NEAR(t.current()(0, 2), 0, 1e-9);
  EXPECT_EQ(t.current().row(1), p.row(1));  // unselected stays
  // The moved point stays under the mouse.
  EXPECT_NEAR(cam.project(t.current().row(0).transpose(), kView).pixel.x(), 450, 1e-6);
}

TEST(ViewerGrab, AxisConstraintAndTypedDistance) {
  TransformTool t;
  const Points3d p = line();
  t.begin(TransformMode::Grab, select(4, {1, 2}), p, {400, 300}, frontCamera(), kView, {});
  t.setMouse({480, 250});
  t.toggleAxis(Axis::Y);
  EXPECT_NEAR(t.current()(1, 0), 1.0, 1e-9);  // x untouched under the Y constraint
  EXPECT_GT(t.current()(1, 1), 0.0);
  for (char c : std::string("0.25")) EXPECT_TRUE(t.typeCharacter(c));
  EXPECT_NEAR(t.current()(1, 1), 0.25, 1e-12);
  EXPECT_NEAR(t.current()(2, 1), 0.25, 1e-12);
  t.typeCharacter('-');
  EXPECT_NEAR(t.current()(1, 1), -0.25, 1e-12);
  t.backspace();  // "-0.2"
  EXPECT_NEAR(t.current()(1, 1), -0.2, 1e-12);
  EXPECT_FALSE(t.typeCharacter('q'));
  t.confirm();
  EXPECT_FALSE(t.active());
  EXPECT_NEAR(t.current()(2, 1), -0.2, 1e-12);
}

TEST(ViewerGrab, TypedNumberWithoutAxisMovesAlongX) {
  TransformTool t;
  t.begin(TransformMode::Grab, select(4, {0}), line(), {400, 300}, frontCamera(), kView, {});
  t.typeCharacter('2');
  EXPECT_NEAR(t.current()(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(t.current()(0, 1), 0.0, 1e-12);
}

TEST(ViewerGrab, AxisPressedTwiceIsFreeAgain) {
  TransformTool t;
  t.begin(TransformMode::Grab, select(4, {0}), line(), {400, 300}, frontCamera(), kView, {});
  t.toggleAxis(Axis::X);
  EXPECT_EQ(t.axis(), Axis::X);
  t.toggleAxis(Axis::X);
  EXPECT_EQ(t.axis(), Axis::None);
}

TEST(ViewerGrab, CancelRestoresEverything) {
  TransformTool t;
  const Points3d p = line();
  t.begin(TransformMode::Grab, select(4, {3}), p, {400, 300}, frontCamera(), kView, {});
  t.setMouse({500, 100});
  t.cancel();
  EXPECT_FALSE(t.active());
  EXPECT_EQ(t.current(), p);
}

TEST(ViewerGrab, EmptySelectionDoesNotStart) {
  TransformTool t;
  t.begin(TransformMode::Grab, select(4, {}), line(), {400, 300}, frontCamera(), kView, {});
  EXPECT_FALSE(t.active());
}

TEST(ViewerGrab, ProportionalFalloffAndWheelRadius) {
  TransformTool t;
  ProportionalSettings prop{true, 1.5};
  t.begin(TransformMode::Grab, select(4, {0}), line(), {400, 300}, frontCamera(), kView, prop);
  t.toggleAxis(Axis::Y);
  t.typeCharacter('1');
  EXPECT_NEAR(t.current()(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(t.current()(1, 1), proportionalWeight(1.0, 1.5), 1e-12);
  EXPECT_GT(t.current()(1, 1), 0.0);
  EXPECT_LT(t.current()(1, 1), 1.0);
  EXPECT_EQ(t.current()(2, 1), 0.0);  // beyond the radius
  t.scaleProportionalRadius(5);       // radius 1.5 * 1.15^5 ≈ 3.02
  EXPECT_GT(t.current()(2, 1), 0.0);
  EXPECT_GT(t.current()(3, 1), 0.0);
  EXPECT_NE(t.statusText().find("proportional"), std::string::npos);
}

TEST(ViewerProportionalWeight, SmoothFalloff) {
  EXPECT_DOUBLE_EQ(proportionalWeight(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(proportionalWeight(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(proportionalWeight(2, 1), 0.0);
  EXPECT_DOUBLE_EQ(proportionalWeight(0.5, 1), 0.5);
}

TEST(ViewerScale, AboutTheSelectionCentre) {
  TransformTool t;
  const Points3d p = line();
  t.begin(TransformMode::Scale, select(4, {1, 3}), p, {500, 300}, frontCamera(), kView, {});
  // Centre at x=2; typed factor 2 doubles distances from it.
  t.typeCharacter('2');
  EXPECT_NEAR(t.current()(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(3, 0), 4.0, 1e-12);
  EXPECT_EQ(t.current().row(2), p.row(2));
}

TEST(ViewerScale, ByMouseDistanceRatioAndAxis) {
  TransformTool t;
  Points3d p(2, 3);
  p << -1, -1, 0, 1, 1, 0;
  const OrbitCamera cam = frontCamera();
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero(), kView).pixel;
  t.begin(TransformMode::Scale, select(2, {0, 1}), p, c + Eigen::Vector2d(100, 0), cam, kView, {});
  t.setMouse(c + Eigen::Vector2d(0, 50));  // half as far from the centre
  EXPECT_NEAR(t.current()(1, 0), 0.5, 1e-9);
  EXPECT_NEAR(t.current()(1, 1), 0.5, 1e-9);
  t.toggleAxis(Axis::X);
  EXPECT_NEAR(t.current()(1, 0), 0.5, 1e-9);
  EXPECT_NEAR(t.current()(1, 1), 1.0, 1e-9);
}
