#pragma once
// The modal grab (G), scale (S) and rotate (R) tools, as Blender's: the
// selection follows the mouse in the view plane (or along / about a world axis
// after X/Y/Z), a typed number replaces the mouse amount, Enter or a left click
// confirms, Esc or a right click cancels. Scale and rotate turn about the pivot
// (pivot.h: median, active element, individual origins, 3D cursor, ground).
// With proportional editing (O) unselected points within a radius follow with a
// smooth falloff; the wheel changes the radius during the move. Works on
// world-space points and the camera only: no GPU, no scene.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cage/cage.h"
#include "viewer/core/camera.h"
#include "viewer/core/pivot.h"
#include "viewer/core/selection.h"

namespace squashpose::viewer {

using cage::Points3d;

enum class TransformMode { Grab, Scale, Rotate };
enum class Axis { None = -1, X = 0, Y = 1, Z = 2 };

struct ProportionalSettings {
  bool enabled = false;  ///< Blender's O toggle; default off
  double radius = 0.5;   ///< world units, > 0; the wheel scales it during a move
};

/// Blender's "smooth" falloff: 1 at distance 0, 0 at the radius and beyond.
double proportionalWeight(double distance, double radius);

class TransformTool {
 public:
  /// Starts a move of the selected rows of `world` (#P by 3). Does nothing
  /// (active() stays false) when the selection is empty. Scale and rotate turn
  /// about `pivot`'s points; a point moved by proportional editing turns about
  /// the pivot of its nearest selected point.
  void begin(TransformMode mode, const Selection& selection, const Points3d& world, const Eigen::Vector2d& mouse,
             const OrbitCamera& camera, const Viewport& viewport, const ProportionalSettings& proportional,
             const PivotContext& pivot = {});
  bool active() const { return active_; }
  TransformMode mode() const { return mode_; }

  void setMouse(const Eigen::Vector2d& mouse);
  /// X/Y/Z: constrain to that world axis (rotate: about it; free rotation turns
  /// about the view axis); pressing the same axis again frees it.
  void toggleAxis(Axis axis);
  Axis axis() const { return axis_; }

  /// Typed input: digits, '.', and '-' (which flips the sign wherever typed).
  /// Grab: a distance; scale: a factor; rotate: degrees, counter-clockwise on
  /// screen about the view axis, or right-handed about a world axis.
  /// Returns false for a character the tool does not take.
  bool typeCharacter(char c);
  void backspace();
  bool hasTypedValue() const { return !typed_.empty(); }

  /// Wheel during the move: each step scales the radius by 1.15 (up = larger).
  void scaleProportionalRadius(double steps);
  void toggleProportional();
  const ProportionalSettings& proportional() const { return proportional_; }

  /// World centre (median) of the selection at the start of the move.
  const Eigen::Vector3d& centre() const { return centre_; }
  /// The pivot scale and rotate turn about (IndividualOrigins: the median).
  const Eigen::Vector3d& pivot() const { return pivot_; }
  /// All #P points where they would be if confirmed now.
  const Points3d& current() const { return current_; }
  /// Grab: the world displacement of the selection. Scale: (f, f, f) or per axis.
  /// Rotate: (angle in degrees, 0, 0), about rotationAxis().
  Eigen::Vector3d amount() const { return amount_; }
  /// One line for the header bar: "Grab  D 0.250 along Z  |  proportional 0.50".
  std::string statusText() const;
  /// Rotate: the world axis the angle turns about (unit).
  Eigen::Vector3d rotationAxis() const;

  /// Ends the move; current() keeps the confirmed positions.
  void confirm();
  /// Ends the move; current() is back at the start positions.
  void cancel();

 private:
  void update();
  void updateGrab(const Eigen::Vector2d& d, int axis);
  void updateScale(const Eigen::Vector2d& d, int axis);
  void updateRotate(const Eigen::Vector2d& d);
  void computeWeights();
  double typedValue() const;

  bool active_ = false;
  TransformMode mode_ = TransformMode::Grab;
  Axis axis_ = Axis::None;
  std::string typed_;
  std::vector<int> selected_;
  std::vector<double> weights_;     // per point; 1 on the selection
  std::vector<double> nearestSel_;  // per point: distance to the nearest selected point
  Points3d start_, current_;
  Points3d pivots_;  // per point: what it scales and turns about
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d mouseStart_ = Eigen::Vector2d::Zero(), mouse_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d amount_ = Eigen::Vector3d::Zero();
  OrbitCamera camera_;
  Viewport viewport_;
  ProportionalSettings proportional_;
};

}  // namespace squashpose::viewer
