#include "viewer/core/camera.h"

#include <algorithm>
#include <cmath>

namespace squashpose::viewer {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kPitchLimit = kPi / 2 - 0.01;  // never exactly at the pole: lookAt degenerates
constexpr double kOrbitRadiansPerPixel = 0.008;
}  // namespace

Eigen::Vector3d OrbitCamera::eye() const { return target - distance * forward(); }

Eigen::Vector3d OrbitCamera::forward() const {
  const double cp = std::cos(pitch);
  return Eigen::Vector3d(-cp * std::sin(yaw), -std::sin(pitch), -cp * std::cos(yaw));
}

Eigen::Vector3d OrbitCamera::right() const { return Eigen::Vector3d(std::cos(yaw), 0.0, -std::sin(yaw)); }

Eigen::Vector3d OrbitCamera::up() const { return right().cross(forward()).normalized(); }

double OrbitCamera::nearPlane() const { return std::max(1e-4, distance * 0.01); }
double OrbitCamera::farPlane() const { return distance * 100.0 + 100.0; }

Eigen::Matrix4d OrbitCamera::view() const {
  const Eigen::Vector3d f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double n = nearPlane(), f = farPlane();
  const double t = 1.0 / std::tan(fovYDegrees * kPi / 360.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

void OrbitCamera::orbit(double dxPixels, double dyPixels) {
  yaw -= dxPixels * kOrbitRadiansPerPixel;
  pitch = std::clamp(pitch + dyPixels * kOrbitRadiansPerPixel, -kPitchLimit, kPitchLimit);
  yaw = std::remainder(yaw, 2 * kPi);
}

void OrbitCamera::pan(double dxPixels, double dyPixels, const Viewport& viewport) {
  const double s = worldPerPixel(distance, viewport);
  target += (-dxPixels * s) * right() + (dyPixels * s) * up();
}

void OrbitCamera::zoom(double steps) { distance = std::clamp(distance * std::pow(0.85, steps), 1e-3, 1e6); }

void OrbitCamera::frame(const Eigen::Vector3d& centre, double radius, double aspect) {
  if (!(radius > 0)) radius = 0.5;
  target = centre;
  const double halfFovY = fovYDegrees * kPi / 360.0;
  const double halfFovX = std::atan(std::tan(halfFovY) * aspect);
  const double halfFov = std::min(halfFovY, halfFovX);
  // A sphere fills the view at radius / sin(halfFov); 1/0.8 leaves a margin.
  distance = radius / std::sin(halfFov) / 0.8;
}

void OrbitCamera::frame(const Eigen::AlignedBox3d& box, double aspect) {
  if (box.isEmpty()) {
    frame(Eigen::Vector3d::Zero(), 1.0, aspect);
    return;
  }
  frame(box.center(), 0.5 * box.diagonal().norm(), aspect);
}

double OrbitCamera::worldPerPixel(double depth, const Viewport& viewport) const {
  return 2.0 * depth * std::tan(fovYDegrees * kPi / 360.0) / viewport.height;
}

ScreenPoint OrbitCamera::project(const Eigen::Vector3d& world, const Viewport& viewport) const {
  const Eigen::Vector4d clip = projection(viewport.aspect()) * view() * world.homogeneous();
  ScreenPoint sp;
  sp.depth = (world - eye()).dot(forward());
  sp.inFront = sp.depth > nearPlane();
  if (std::abs(clip.w()) < 1e-12) return sp;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  sp.pixel =
      Eigen::Vector2d(viewport.x + (nx * 0.5 + 0.5) * viewport.width, viewport.y + (0.5 - ny * 0.5) * viewport.height);
  return sp;
}

Ray OrbitCamera::rayThrough(const Eigen::Vector2d& pixel, const Viewport& viewport) const {
  const double nx = ((pixel.x() - viewport.x) / viewport.width) * 2.0 - 1.0;
  const double ny = 1.0 - ((pixel.y() - viewport.y) / viewport.height) * 2.0;
  const double t = std::tan(fovYDegrees * kPi / 360.0);
  Ray r;
  r.origin = eye();
  r.direction = (forward() + nx * t * viewport.aspect() * right() + ny * t * up()).normalized();
  return r;
}

}  // namespace squashpose::viewer
