// Pivots for scale and rotate: groups of connected selected points, the ground
// pivot, and the tool turning about each mode's pivot. Expected positions are
// written out by hand (closed forms), not computed by the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "viewer/core/pivot.h"
#include "viewer/core/transform_tool.h"

using namespace squashpose::viewer;

namespace {

const Viewport kView{0, 0, 800, 600};

// Looking down -Z at the origin: screen x = world x, screen up = world y.
OrbitCamera frontCamera() {
  OrbitCamera c;
  c.yaw = 0;
  c.pitch = 0;
  c.distance = 5;
  return c;
}

Selection select(int n, std::initializer_list<int> idx) {
  Selection s;
  s.resize(n);
  s.add(std::vector<int>(idx));
  return s;
}

PivotContext pivotOf(PivotMode mode) {
  PivotContext p;
  p.mode = mode;
  return p;
}

}  // namespace

TEST(ViewerPivot, EveryModeHasOneMenuName) {
  EXPECT_EQ(pivotModeNames().size(), 5u);
  EXPECT_EQ(pivotModeName(PivotMode::Ground), "ground");
  EXPECT_EQ(pivotModeName(PivotMode::Cursor), "3D cursor");
}

TEST(ViewerPivot, GroupsAreTheSelectedPointsJoinedBySelectedEdges) {
  // A chain 0-1-2-3-4 with 2 unselected: {0, 1} and {3, 4} are two groups.
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  const std::vector<int> g = selectedGroups(select(6, {0, 1, 3, 4, 5}), edges);
  EXPECT_EQ(g, (std::vector<int>{0, 0, -1, 1, 1, 2}));
  EXPECT_EQ(selectedGroups(select(3, {}), edges), (std::vector<int>{-1, -1, -1}));
}

TEST(ViewerPivot, GroundIsTheMedianDroppedToTheLowestSelectedPoint) {
  Points3d p(4, 3);
  p << 0, 1, 0, 2, 3, 0, 4, 2, 2, 9, -5, 9;
  const Eigen::Vector3d g = groundPivot(select(4, {0, 1, 2}), p, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(g.x(), 2.0, 1e-12);
  EXPECT_NEAR(g.y(), 1.0, 1e-12);  // point 3 (y = -5) is not selected
  EXPECT_NEAR(g.z(), 2.0 / 3.0, 1e-12);
  // Another up axis: the lowest along +Z.
  const Eigen::Vector3d gz = groundPivot(select(4, {0, 1, 2}), p, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(gz.y(), 2.0, 1e-12);
  EXPECT_NEAR(gz.z(), 0.0, 1e-12);
}

TEST(ViewerPivot, ScalingAboutTheGroundKeepsEverySelectedPointAboveIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1, 1);
  int belowAboutTheMedian = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Points3d p(30, 3);
    for (double& c : p.reshaped()) c = coord(rng);
    Selection s;
    s.resize(30);
    for (int i = 0; i < 30; ++i)
      if (rng() % 2) s.toggle(i);
    if (s.empty()) continue;
    const Eigen::Vector3d ground = groundPivot(s, p, Eigen::Vector3d::UnitY());
    double lowest = 1e300;
    for (int i : s.indices()) lowest = std::min(lowest, p(i, 1));
    for (Axis axis : {Axis::None, Axis::X, Axis::Y, Axis::Z}) {
      for (const char* typed : {"", "0", "0.3", "1.7", "4"}) {
        TransformTool t;
        t.begin(TransformMode::Scale, s, p, {650, 120}, frontCamera(), kView, {}, pivotOf(PivotMode::Ground));
        EXPECT_NEAR(t.pivot().y(), ground.y(), 1e-15);
        if (axis != Axis::None) t.toggleAxis(axis);
        for (const char* c = typed; *c; ++c) t.typeCharacter(*c);
        if (!*typed) t.setMouse({700 + trial, 60});  // a stretch by the mouse
        for (int i : s.indices()) EXPECT_GE(t.current()(i, 1), ground.y() - 1e-12) << trial << " " << typed;
        // The feet stay on the floor: the lowest point keeps its height.
        double lowestNow = 1e300;
        for (int i : s.indices()) lowestNow = std::min(lowestNow, t.current()(i, 1));
        EXPECT_NEAR(lowestNow, lowest, 1e-12);

        // The same stretch about the median pushes the lowest point down: the
        // test would notice a ground pivot that is the median.
        TransformTool m;
        m.begin(TransformMode::Scale, s, p, {650, 120}, frontCamera(), kView, {}, pivotOf(PivotMode::MedianPoint));
        if (axis != Axis::None) m.toggleAxis(axis);
        for (const char* c = typed; *c; ++c) m.typeCharacter(*c);
        if (!*typed) m.setMouse({700 + trial, 60});
        for (int i : s.indices()) belowAboutTheMedian += m.current()(i, 1) < ground.y() - 1e-9;
      }
    }
  }
  EXPECT_GT(belowAboutTheMedian, 100);
}

TEST(ViewerPivot, ActiveElementCursorAndIndividualOrigins) {
  Points3d p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 4, 0, 0, 6, 0, 0;
  const Selection all = select(4, {0, 1, 2, 3});
  auto scaledBy2 = [&](const PivotContext& pivot) {
    TransformTool t;
    t.begin(TransformMode::Scale, all, p, {400, 300}, frontCamera(), kView, {}, pivot);
    t.typeCharacter('2');
    return Eigen::VectorXd(t.current().col(0));
  };
  PivotContext active = pivotOf(PivotMode::ActiveElement);
  active.activePoint = 2;
  EXPECT_EQ(scaledBy2(active), (Eigen::VectorXd(4) << -4, -2, 4, 8).finished());
  active.activePoint = -1;  // none: the median (2.75)
  EXPECT_EQ(scaledBy2(active), (Eigen::VectorXd(4) << -2.75, -0.75, 5.25, 9.25).finished());
  PivotContext cursor = pivotOf(PivotMode::Cursor);
  cursor.cursor = Eigen::Vector3d(1, 5, 0);
  EXPECT_EQ(scaledBy2(cursor), (Eigen::VectorXd(4) << -1, 1, 7, 11).finished());
  // Two groups, {0, 1} about 0.5 and {2, 3} about 5.
  PivotContext individual = pivotOf(PivotMode::IndividualOrigins);
  individual.edges = {{0, 1}, {2, 3}};
  EXPECT_EQ(scaledBy2(individual), (Eigen::VectorXd(4) << -0.5, 1.5, 3, 7).finished());
}

TEST(ViewerRotate, TypedDegreesTurnCounterClockwiseOnScreenAboutTheView) {
  Points3d p(2, 3);
  p << 1, 0, 0, 0, 0, 0;
  PivotContext cursor = pivotOf(PivotMode::Cursor);  // the origin
  TransformTool t;
  t.begin(TransformMode::Rotate, select(2, {0}), p, {400, 300}, frontCamera(), kView, {}, cursor);
  for (char c : std::string("90")) t.typeCharacter(c);
  EXPECT_NEAR(t.current()(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(0, 1), 1.0, 1e-12);  // +X turned to +Y: counter-clockwise seen from +Z
  EXPECT_NEAR(t.current()(0, 2), 0.0, 1e-12);
  EXPECT_EQ(t.current().row(1), p.row(1));
  EXPECT_NE(t.statusText().find("Rotate  90 deg (typed) about the view"), std::string::npos) << t.statusText();
}

TEST(ViewerRotate, TheMouseSweepIsTheAngle) {
  Points3d p(1, 3);
  p << 1, 0, 0;
  TransformTool t;
  // The pivot (the origin) projects to the viewport's centre; the mouse goes
  // from right of it to above it: a quarter turn counter-clockwise.
  t.begin(TransformMode::Rotate, select(1, {0}), p, {500, 300}, frontCamera(), kView, {}, pivotOf(PivotMode::Cursor));
  t.setMouse({400, 200});
  EXPECT_NEAR(t.amount().x(), 90.0, 1e-9);
  EXPECT_NEAR(t.current()(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(0, 1), 1.0, 1e-12);
  // About world Z, which points at this viewer: the same sense.
  t.toggleAxis(Axis::Z);
  EXPECT_NEAR(t.current()(0, 1), 1.0, 1e-12);
  t.cancel();
  EXPECT_EQ(t.current().row(0), p.row(0));
}

TEST(ViewerRotate, AboutAWorldAxisRightHandedWithProportionalShares) {
  Points3d p(3, 3);
  p << 1, 0, 0, 1, 0.5, 0, 0, 0, 0;
  ProportionalSettings prop;
  prop.enabled = true;
  prop.radius = 1.0;  // point 1 is 0.5 from point 0: weight 0.5
  TransformTool t;
  t.begin(TransformMode::Rotate, select(3, {0}), p, {400, 300}, frontCamera(), kView, prop, pivotOf(PivotMode::Cursor));
  t.toggleAxis(Axis::Y);
  for (char c : std::string("90")) t.typeCharacter(c);
  EXPECT_NEAR(t.current()(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(0, 2), -1.0, 1e-12);  // right-handed about +Y: +X goes to -Z
  // Weight 0.5 turns point 1 by 45 degrees about the same pivot.
  EXPECT_NEAR(t.current()(1, 0), std::cos(std::numbers::pi / 4), 1e-12);
  EXPECT_NEAR(t.current()(1, 1), 0.5, 1e-12);
  EXPECT_NEAR(t.current()(1, 2), -std::sin(std::numbers::pi / 4), 1e-12);
  EXPECT_EQ(t.current().row(2), p.row(2));  // beyond the radius
}

TEST(ViewerRotate, AboutTheGroundPivotTurnsAboutTheFeet) {
  // A post standing on y = 0: tipped over about its foot by 90° about Z, its
  // top goes to where the post's height lies along -X.
  Points3d p(2, 3);
  p << 0, 0, 0, 0, 2, 0;
  TransformTool t;
  t.begin(TransformMode::Rotate, select(2, {0, 1}), p, {400, 300}, frontCamera(), kView, {},
          pivotOf(PivotMode::Ground));
  EXPECT_NEAR(t.pivot().y(), 0.0, 1e-15);
  t.toggleAxis(Axis::Z);
  for (char c : std::string("90")) t.typeCharacter(c);
  EXPECT_NEAR(t.current()(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(t.current()(1, 0), -2.0, 1e-12);
  EXPECT_NEAR(t.current()(1, 1), 0.0, 1e-12);
}
