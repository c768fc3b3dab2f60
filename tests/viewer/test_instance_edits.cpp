#include <gtest/gtest.h>

#include "viewer/core/instance_edits.h"

using namespace squashpose;
using namespace squashpose::viewer;

namespace {
cage::Points3d ones(int n, double v) { return cage::Points3d::Constant(n, 3, v); }
}  // namespace

TEST(ViewerInstanceEdits, StoreCreatesThenUpdatesTheFramesInstance) {
  scene::Layer layer;
  layer.name = "ss";
  EXPECT_EQ(storeInstance(layer, 10, ones(4, 0.1), ones(4, 0)), 0);
  EXPECT_EQ(layer.instances[0].name, "pose-10");
  EXPECT_EQ(layer.instances[0].kind, scene::InstanceShape::Sculpt);
  EXPECT_TRUE(layer.instances[0].sculptFile.empty());
  EXPECT_EQ(storeInstance(layer, 20, ones(4, 0.2), ones(4, 1.0)), 1);
  EXPECT_DOUBLE_EQ(layer.instances[1].shape(0, 0), 1.2);  // original + delta
  EXPECT_EQ(storeInstance(layer, 10, ones(4, 0.3), ones(4, 0)), 0);
  ASSERT_EQ(layer.instances.size(), 2u);
  EXPECT_DOUBLE_EQ(layer.instances[0].shape(2, 1), 0.3);
}

TEST(ViewerInstanceEdits, StoreIntoASculptKeepsItsFile) {
  scene::Layer layer;
  scene::PoseInstance p;
  p.name = "stretch";
  p.frame = 5;
  p.kind = scene::InstanceShape::Sculpt;
  p.sculptFile = "stretch.obj";
  p.shape = ones(3, 1.0);
  layer.instances.push_back(p);
  storeInstance(layer, 5, ones(3, 0.5), ones(3, 2.0));
  EXPECT_EQ(layer.instances[0].kind, scene::InstanceShape::Sculpt);
  EXPECT_EQ(layer.instances[0].sculptFile, "stretch.obj");
  EXPECT_DOUBLE_EQ(layer.instances[0].shape(0, 0), 2.5);
}

TEST(ViewerInstanceEdits, StoreIntoAnInlineDeltaKeepsItInline) {
  scene::Layer layer;
  scene::PoseInstance p;
  p.name = "nudge";
  p.frame = 3;
  p.kind = scene::InstanceShape::Delta;
  p.shape = ones(3, 0.1);
  layer.instances.push_back(p);
  storeInstance(layer, 3, ones(3, 0.5), ones(3, 2.0));
  EXPECT_EQ(layer.instances[0].kind, scene::InstanceShape::Delta);
  EXPECT_DOUBLE_EQ(layer.instances[0].shape(0, 0), 0.5);
}

TEST(ViewerInstanceEdits, NullReplacesAShapeAndNamesAreUnique) {
  scene::Layer layer;
  storeInstance(layer, 7, ones(2, 1), ones(2, 0));
  EXPECT_EQ(storeNullInstance(layer, 7), 0);
  EXPECT_EQ(layer.instances[0].kind, scene::InstanceShape::Null);
  EXPECT_EQ(layer.instances[0].shape.rows(), 0);
  layer.instances[0].frame = 8;  // frees frame 7, keeps the name "pose-7"
  storeNullInstance(layer, 7);
  EXPECT_EQ(layer.instances[1].name, "pose-7-2");
}

TEST(ViewerInstanceEdits, RenameAndRetimeRefuseConflicts) {
  scene::Layer layer;
  layer.name = "ss";
  storeNullInstance(layer, 1);
  storeNullInstance(layer, 9);
  EXPECT_EQ(layer.instances[0].name, "pose-1");
  EXPECT_FALSE(renameInstance(layer, 0, "rest-high").has_value());
  EXPECT_EQ(layer.instances[0].name, "rest-high");
  EXPECT_TRUE(renameInstance(layer, 1, "rest-high").has_value());
  EXPECT_TRUE(renameInstance(layer, 1, "").has_value());
  EXPECT_TRUE(retimeInstance(layer, 1, 1, 1, 96).has_value());    // frame taken
  EXPECT_TRUE(retimeInstance(layer, 1, 200, 1, 96).has_value());  // outside the shot
  EXPECT_FALSE(retimeInstance(layer, 1, 12, 1, 96).has_value());
  EXPECT_EQ(layer.instances[1].frame, 12);
  removeInstance(layer, 0);
  removeInstance(layer, 7);
  ASSERT_EQ(layer.instances.size(), 1u);
  EXPECT_EQ(layer.instances[0].frame, 12);
}
