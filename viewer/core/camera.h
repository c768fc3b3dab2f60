#pragma once
// Orbit camera of the viewport, Y-up like the scene. Pure maths, no GL: the
// renderer asks it for matrices, the tools ask it to map between pixels and the
// world. Pixel coordinates are window pixels with the origin top-left, y down
// (as GLFW and ImGui report the mouse).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace squashpose::viewer {

/// A viewport rectangle in window pixels (origin top-left).
struct Viewport {
  double x = 0.0;
  double y = 0.0;
  double width = 1.0;   ///< > 0
  double height = 1.0;  ///< > 0
  double aspect() const { return width / height; }
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x && p.y() >= y && p.x() < x + width && p.y() < y + height;
  }
};

/// Where a world point lands on screen.
struct ScreenPoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< window pixels
  double depth = 0.0;                               ///< distance along the view direction (> 0 in front)
  bool inFront = false;                             ///< in front of the near plane
};

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit
};

class OrbitCamera {
 public:
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< point orbited around
  double yaw = 0.6;                                  ///< radians about +Y; 0 looks down -Z from +Z
  double pitch = 0.35;                               ///< radians above the horizon, within ±(π/2 - 0.01)
  double distance = 5.0;                             ///< eye to target, > 0
  double fovYDegrees = 40.0;                         ///< vertical field of view

  Eigen::Vector3d eye() const;
  Eigen::Vector3d forward() const;  ///< unit, eye towards target
  Eigen::Vector3d right() const;    ///< unit, screen +x
  Eigen::Vector3d up() const;       ///< unit, screen +y (upwards on screen)

  /// Near and far planes adapted to the distance so depth precision follows zoom.
  double nearPlane() const;
  double farPlane() const;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;

  /// Turns by a mouse drag of (dx, dy) pixels: right drags turn the view left
  /// around the target (the object appears to follow the mouse), as Blender.
  void orbit(double dxPixels, double dyPixels);
  /// Moves the target so the point under the mouse follows it (at target depth).
  void pan(double dxPixels, double dyPixels, const Viewport& viewport);
  /// Wheel: positive steps zoom in. Each step changes distance by 15%.
  void zoom(double steps);
  /// Centres on a bounding sphere and sets the distance so it fills ~80% of
  /// the smaller viewport side. radius <= 0 is treated as a small object.
  void frame(const Eigen::Vector3d& centre, double radius, double aspect);
  void frame(const Eigen::AlignedBox3d& box, double aspect);

  /// World units per pixel at `depth` along the view direction.
  double worldPerPixel(double depth, const Viewport& viewport) const;

  ScreenPoint project(const Eigen::Vector3d& world, const Viewport& viewport) const;
  /// Ray from the eye through a window pixel.
  Ray rayThrough(const Eigen::Vector2d& pixel, const Viewport& viewport) const;
};

}  // namespace squashpose::viewer
