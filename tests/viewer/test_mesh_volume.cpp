#include <gtest/gtest.h>

#include <vector>

#include "viewer/core/mesh_volume.h"

using namespace squashpose;

namespace {
// Unit cube, 12 outward counter-clockwise triangles, offset far from the origin.
void cube(cage::Points3f& p, std::vector<std::uint32_t>& t, float offset) {
  p.resize(8, 3);
  for (int i = 0; i < 8; ++i) p.row(i) << float(i & 1) + offset, float((i >> 1) & 1) + offset, float((i >> 2) & 1);
  t = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
}
}  // namespace

TEST(ViewerMeshVolume, UnitCubeAnywhere) {
  cage::Points3f p;
  std::vector<std::uint32_t> t;
  cube(p, t, 0);
  EXPECT_NEAR(viewer::meshVolume(p, t), 1.0, 1e-9);
  cube(p, t, 1000);
  EXPECT_NEAR(viewer::meshVolume(p, t), 1.0, 1e-6);
  p.col(1) *= 0.5f;
  EXPECT_NEAR(viewer::meshVolume(p, t), 0.5, 1e-3);
}

TEST(ViewerMeshVolume, EmptyIsZero) { EXPECT_EQ(viewer::meshVolume(cage::Points3f(0, 3), {}), 0.0); }
