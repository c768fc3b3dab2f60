#include <gtest/gtest.h>

#include <cmath>

#include "viewer/core/camera.h"

using namespace squashpose::viewer;

namespace {
const Viewport kView{0, 0, 800, 600};
}

TEST(ViewerOrbitCamera, TargetProjectsToViewportCentre) {
  OrbitCamera c;
  c.target = {1, 2, 3};
  const ScreenPoint p = c.project(c.target, kView);
  EXPECT_TRUE(p.inFront);
  EXPECT_NEAR(p.pixel.x(), 400, 1e-9);
  EXPECT_NEAR(p.pixel.y(), 300, 1e-9);
  EXPECT_NEAR(p.depth, c.distance, 1e-9);
}

TEST(ViewerOrbitCamera, BasisIsOrthonormalAndUpIsScreenUp) {
  OrbitCamera c;
  c.yaw = 1.1;
  c.pitch = -0.4;
  EXPECT_NEAR(c.forward().norm(), 1, 1e-12);
  EXPECT_NEAR(c.right().dot(c.forward()), 0, 1e-12);
  EXPECT_NEAR(c.up().dot(c.forward()), 0, 1e-12);
  // A point above the target appears higher on screen (smaller pixel y).
  const ScreenPoint above = c.project(c.target + Eigen::Vector3d(0, 0.1, 0), kView);
  EXPECT_LT(above.pixel.y(), 300);
  // A point to the camera's right appears to the right.
  const ScreenPoint right = c.project(c.target + 0.1 * c.right(), kView);
  EXPECT_GT(right.pixel.x(), 400);
}

TEST(ViewerOrbitCamera, RayThroughAPixelHitsThePointProjectedThere) {
  OrbitCamera c;
  c.yaw = -2.0;
  c.pitch = 0.7;
  c.distance = 3.0;
  const Eigen::Vector3d world(0.3, -0.2, 0.4);
  const ScreenPoint p = c.project(world, Viewport{100, 50, 640, 480});
  const Ray r = c.rayThrough(p.pixel, Viewport{100, 50, 640, 480});
  const Eigen::Vector3d toPoint = (world - r.origin).normalized();
  EXPECT_NEAR(toPoint.dot(r.direction), 1.0, 1e-9);
}

TEST(ViewerOrbitCamera, FrameFitsTheSphereInsideTheView) {
  OrbitCamera c;
  c.frame(Eigen::Vector3d(5, 1, -2), 2.0, kView.aspect());
  EXPECT_EQ(c.target, Eigen::Vector3d(5, 1, -2));
  // The sphere's silhouette stays inside the viewport, and fills a good part of it.
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(c.up()), Eigen::Vector3d(-c.up()), Eigen::Vector3d(c.right()), Eigen::Vector3d(-c.right())}) {
    const ScreenPoint p = c.project(c.target + 2.0 * d, kView);
    EXPECT_GT(p.pixel.x(), 0);
    EXPECT_LT(p.pixel.x(), 800);
    EXPECT_GT(p.pixel.y(), 0);
    EXPECT_LT(p.pixel.y(), 600);
  }
  const ScreenPoint top = c.project(c.target + 2.0 * c.up(), kView);
  EXPECT_LT(top.pixel.y(), 300 - 0.3 * 300);
}

TEST(ViewerOrbitCamera, OrbitKeepsTargetAndDistanceAndClampsPitch) {
  OrbitCamera c;
  c.target = {0, 1, 0};
  c.orbit(120, 40);
  EXPECT_NEAR((c.eye() - c.target).norm(), c.distance, 1e-9);
  c.orbit(0, 100000);
  EXPECT_LT(c.pitch, 3.14159265 / 2);
  EXPECT_GT(c.up().y(), 0);  // never flips over the pole
}

TEST(ViewerOrbitCamera, PanMovesTheTargetWithTheMouse) {
  OrbitCamera c;
  const Eigen::Vector3d world = c.target;
  c.pan(50, 0, kView);  // drag right: the world follows the mouse right
  EXPECT_NEAR(c.project(world, kView).pixel.x(), 450, 1e-6);
  c.pan(0, -30, kView);  // drag up
  EXPECT_NEAR(c.project(world, kView).pixel.y(), 270, 1e-6);
}

TEST(ViewerOrbitCamera, ZoomInReducesDistance) {
  OrbitCamera c;
  const double d = c.distance;
  c.zoom(1);
  EXPECT_NEAR(c.distance, d * 0.85, 1e-12);
  c.zoom(-1);
  EXPECT_NEAR(c.distance, d, 1e-12);
}

TEST(ViewerOrbitCamera, WorldPerPixelMatchesProjection) {
  OrbitCamera c;
  const double s = c.worldPerPixel(c.distance, kView);
  const ScreenPoint p = c.project(c.target + 100 * s * c.right(), kView);
  EXPECT_NEAR(p.pixel.x(), 500, 1e-6);
}
