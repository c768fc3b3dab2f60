#include <gtest/gtest.h>

#include <vector>

#include "viewer/core/selection.h"

using namespace squashpose::viewer;

namespace {
std::vector<PickablePoint> points() {
  return {{{10, 10}, 1.0, true},
          {{50, 50}, 2.0, true},
          {{50.5, 50}, 1.0, true},
          {{200, 200}, 1.0, false},
          {{100, 20}, 1.0, true}};
}
}  // namespace

TEST(ViewerPick, NearestWithinRadius) {
  const auto p = points();
  EXPECT_EQ(pickNearest(p, {12, 11}, 8), 0);
  EXPECT_EQ(pickNearest(p, {30, 30}, 8), -1);
}

TEST(ViewerPick, OverlappingPointsPreferTheFrontOne) {
  const auto p = points();
  EXPECT_EQ(pickNearest(p, {50, 50}, 8), 2);  // 0.5 px farther but in front
}

TEST(ViewerPick, HiddenPointsAreNotPicked) {
  const auto p = points();
  EXPECT_EQ(pickNearest(p, {200, 200}, 8), -1);
}

TEST(ViewerPick, BoxInAnyCornerOrder) {
  const auto p = points();
  EXPECT_EQ(pointsInBox(p, {120, 0}, {40, 60}), (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(pointsInBox(p, {0, 0}, {300, 300}), (std::vector<int>{0, 1, 2, 4}));
}

TEST(ViewerSelection, ClickShiftClickAllNone) {
  Selection s;
  s.resize(5);
  s.selectOnly(2);
  EXPECT_EQ(s.indices(), std::vector<int>{2});
  s.toggle(4);
  EXPECT_EQ(s.indices(), (std::vector<int>{2, 4}));
  s.toggle(2);
  EXPECT_EQ(s.indices(), std::vector<int>{4});
  s.selectOnly(-1);
  EXPECT_TRUE(s.empty());
  s.selectAll();
  EXPECT_EQ(s.count(), 5);
  s.clear();
  EXPECT_EQ(s.count(), 0);
  const std::vector<int> box{1, 3, 3, 9};
  s.add(box);
  EXPECT_EQ(s.indices(), (std::vector<int>{1, 3}));
  EXPECT_EQ(s.count(), 2);
}

TEST(ViewerSelection, TheActivePointIsTheLastClickedWhileSelected) {
  Selection s;
  s.resize(5);
  EXPECT_EQ(s.active(), -1);
  s.selectOnly(2);
  EXPECT_EQ(s.active(), 2);
  s.toggle(4);
  EXPECT_EQ(s.active(), 4);
  const std::vector<int> box = {0, 1};
  s.add(box);  // a box adds but does not change the active point
  EXPECT_EQ(s.active(), 4);
  s.toggle(4);  // deselected: no active point (Blender keeps none either)
  EXPECT_EQ(s.active(), -1);
  s.selectAll();
  EXPECT_EQ(s.active(), 4);  // selected again, it is active again
  Selection same = s;
  same.selectOnly(4);
  same.selectAll();
  EXPECT_TRUE(same == s);
  same.toggle(1);
  same.toggle(1);
  EXPECT_FALSE(same == s);  // the same points, another active one
  s.clear();
  EXPECT_EQ(s.active(), -1);
}

TEST(ViewerSelection, ResizeToAnotherCountClears) {
  Selection s;
  s.resize(3);
  s.selectAll();
  s.resize(3);
  EXPECT_EQ(s.count(), 3);
  s.resize(4);
  EXPECT_EQ(s.count(), 0);
}

TEST(ViewerSelection, Centre) {
  Selection s;
  s.resize(3);
  squashpose::cage::Points3d p(3, 3);
  p << 0, 0, 0, 2, 0, 0, 0, 4, 0;
  s.add(std::vector<int>{1, 2});
  EXPECT_TRUE(selectionCentre(s, p).isApprox(Eigen::Vector3d(1, 2, 0)));
}
