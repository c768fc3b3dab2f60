#include "viewer/core/transform_tool.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "base/number_text.h"

namespace squashpose::viewer {

double proportionalWeight(double distance, double radius) {
  if (!(radius > 0) || distance >= radius) return 0.0;
  const double t = 1.0 - distance / radius;
  return t * t * (3.0 - 2.0 * t);
}

void TransformTool::begin(TransformMode mode, const Selection& selection, const Points3d& world,
                          const Eigen::Vector2d& mouse, const OrbitCamera& camera, const Viewport& viewport,
                          const ProportionalSettings& proportional, const PivotContext& pivot) {
  active_ = false;
  selected_ = selection.indices();
  if (selected_.empty() || world.rows() == 0) return;
  active_ = true;
  mode_ = mode;
  axis_ = Axis::None;
  typed_.clear();
  start_ = world;
  current_ = world;
  centre_ = selectionCentre(selection, world);
  pivot_ = mainPivot(pivot, selection, world);
  pivots_ = pointPivots(pivot, selection, world);
  mouseStart_ = mouse_ = mouse;
  camera_ = camera;
  viewport_ = viewport;
  proportional_ = proportional;
  amount_ = mode == TransformMode::Scale ? Eigen::Vector3d::Ones() : Eigen::Vector3d::Zero();

  // Distance of every point to its nearest selected point, once: the radius
  // changes during the move but the geometry at the start does not. A point
  // that follows proportionally takes the pivot of that nearest point.
  nearestSel_.assign(world.rows(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < world.rows(); ++i) {
    if (selection.isSelected(i)) {
      nearestSel_[i] = 0.0;
      continue;
    }
    int nearest = selected_.front();
    for (int s : selected_) {
      const double d = (world.row(i) - world.row(s)).norm();
      if (d < nearestSel_[i]) nearestSel_[i] = d, nearest = s;
    }
    pivots_.row(i) = pivots_.row(nearest);
  }
  computeWeights();
}

void TransformTool::computeWeights() {
  weights_.assign(start_.rows(), 0.0);
  if (proportional_.enabled)
    for (int i = 0; i < start_.rows(); ++i) weights_[i] = proportionalWeight(nearestSel_[i], proportional_.radius);
  for (int s : selected_) weights_[s] = 1.0;
}

void TransformTool::setMouse(const Eigen::Vector2d& mouse) {
  if (!active_) return;
  mouse_ = mouse;
  update();
}

void TransformTool::toggleAxis(Axis axis) {
  if (!active_) return;
  axis_ = axis_ == axis ? Axis::None : axis;
  update();
}

bool TransformTool::typeCharacter(char c) {
  if (!active_) return false;
  if (c == '-') {
    if (!typed_.empty() && typed_[0] == '-')
      typed_.erase(0, 1);
    else
      typed_.insert(0, 1, '-');
  } else if ((c >= '0' && c <= '9') || (c == '.' && typed_.find('.') == std::string::npos)) {
    typed_.push_back(c);
  } else {
    return false;
  }
  update();
  return true;
}

void TransformTool::backspace() {
  if (!active_ || typed_.empty()) return;
  typed_.pop_back();
  if (typed_ == "-") typed_.clear();
  update();
}

double TransformTool::typedValue() const {
  // What can be typed (digits, one '.', a leading '-') is the project's number
  // grammar but for a lone '-' or '.', which mean 0 until a digit follows.
  if (typed_.empty() || typed_ == "-" || typed_ == "." || typed_ == "-.") return 0.0;
  return parseDouble(typed_).value_or(0.0);
}

void TransformTool::scaleProportionalRadius(double steps) {
  if (!active_) return;
  proportional_.radius = std::clamp(proportional_.radius * std::pow(1.15, steps), 1e-4, 1e4);
  computeWeights();
  update();
}

void TransformTool::toggleProportional() {
  if (!active_) return;
  proportional_.enabled = !proportional_.enabled;
  computeWeights();
  update();
}

void TransformTool::update() {
  const Eigen::Vector2d d = mouse_ - mouseStart_;
  const int a = static_cast<int>(axis_);
  switch (mode_) {
    case TransformMode::Grab:
      updateGrab(d, a);
      break;
    case TransformMode::Scale:
      updateScale(d, a);
      break;
    case TransformMode::Rotate:
      updateRotate(d);
      break;
  }
}

void TransformTool::updateGrab(const Eigen::Vector2d& d, int a) {
  Eigen::Vector3d move = Eigen::Vector3d::Zero();
  if (hasTypedValue()) {
    // Blender: a number without an axis moves along X.
    move[a >= 0 ? a : 0] = typedValue();
  } else if (a < 0) {
    const double depth = std::max((centre_ - camera_.eye()).dot(camera_.forward()), 1e-6);
    const double s = camera_.worldPerPixel(depth, viewport_);
    move = (d.x() * s) * camera_.right() + (-d.y() * s) * camera_.up();
  } else {
    // Amount along the axis whose screen image best matches the mouse motion.
    Eigen::Vector3d unit = Eigen::Vector3d::Zero();
    unit[a] = 1.0;
    const double depth = std::max((centre_ - camera_.eye()).dot(camera_.forward()), 1e-6);
    const double len = camera_.worldPerPixel(depth, viewport_) * 100.0;
    const Eigen::Vector2d s0 = camera_.project(centre_, viewport_).pixel;
    const Eigen::Vector2d s1 = camera_.project(centre_ + len * unit, viewport_).pixel;
    const Eigen::Vector2d sd = s1 - s0;
    if (sd.squaredNorm() > 1e-6) move[a] = d.dot(sd) / sd.squaredNorm() * len;
  }
  amount_ = move;
  for (int i = 0; i < start_.rows(); ++i) current_.row(i) = start_.row(i) + weights_[i] * move.transpose();
}

void TransformTool::updateScale(const Eigen::Vector2d& d, int a) {
  double f = 1.0;
  if (hasTypedValue()) {
    f = typedValue();
  } else {
    const Eigen::Vector2d c = camera_.project(pivot_, viewport_).pixel;
    const double r0 = (mouseStart_ - c).norm();
    // Starting on the pivot gives no lever: fall back to horizontal motion.
    f = r0 > 2.0 ? (mouse_ - c).norm() / r0 : std::max(0.0, 1.0 + d.x() / 100.0);
  }
  Eigen::Vector3d factors = Eigen::Vector3d::Ones();
  if (a < 0)
    factors.setConstant(f);
  else
    factors[a] = f;
  amount_ = factors;
  for (int i = 0; i < start_.rows(); ++i) {
    const Eigen::Vector3d p = start_.row(i).transpose(), pivot = pivots_.row(i).transpose();
    const Eigen::Vector3d target = pivot + factors.cwiseProduct(p - pivot);
    current_.row(i) = (p + weights_[i] * (target - p)).transpose();
  }
}

Eigen::Vector3d TransformTool::rotationAxis() const {
  if (axis_ == Axis::None) return -camera_.forward();  // towards the viewer: positive is counter-clockwise
  Eigen::Vector3d unit = Eigen::Vector3d::Zero();
  unit[static_cast<int>(axis_)] = 1.0;
  return unit;
}

void TransformTool::updateRotate(const Eigen::Vector2d& d) {
  const Eigen::Vector3d axis = rotationAxis();
  double degrees = 0.0;
  if (hasTypedValue()) {
    degrees = typedValue();
  } else {
    // The angle the mouse swept about the pivot on screen, counter-clockwise
    // positive (pixel y runs down, hence the flipped cross product).
    const Eigen::Vector2d c = camera_.project(pivot_, viewport_).pixel;
    const Eigen::Vector2d v0 = mouseStart_ - c, v1 = mouse_ - c;
    double screen = 0.0;
    if (v0.norm() > 2.0 && v1.norm() > 2.0)
      screen = std::atan2(-(v0.x() * v1.y() - v0.y() * v1.x()), v0.dot(v1)) * 180.0 / std::numbers::pi;
    else
      screen = d.x() * 0.5;  // no lever on the pivot: half a degree per pixel
    // Counter-clockwise on screen is positive about an axis towards the viewer.
    degrees = axis.dot(-camera_.forward()) < 0 ? -screen : screen;
  }
  amount_ = Eigen::Vector3d(degrees, 0.0, 0.0);
  const double radians = degrees * std::numbers::pi / 180.0;
  for (int i = 0; i < start_.rows(); ++i) {
    if (weights_[i] == 0.0) {
      current_.row(i) = start_.row(i);
      continue;
    }
    // Proportional editing turns a point by its share of the angle, as Blender does.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(weights_[i] * radians, axis).toRotationMatrix();
    const Eigen::Vector3d p = start_.row(i).transpose(), pivot = pivots_.row(i).transpose();
    current_.row(i) = (pivot + r * (p - pivot)).transpose();
  }
}

std::string TransformTool::statusText() const {
  if (!active_) return {};
  static const char* kAxis[] = {"X", "Y", "Z"};
  const int a = static_cast<int>(axis_);
  char buf[256];
  if (mode_ == TransformMode::Grab) {
    if (a >= 0 || hasTypedValue())
      std::snprintf(buf, sizeof buf, "Grab  D %.4g%s along %s", amount_[a >= 0 ? a : 0],
                    hasTypedValue() ? " (typed)" : "", kAxis[a >= 0 ? a : 0]);
    else
      std::snprintf(buf, sizeof buf, "Grab  D %.4g %.4g %.4g (%.4g)", amount_.x(), amount_.y(), amount_.z(),
                    amount_.norm());
  } else if (mode_ == TransformMode::Scale) {
    const double f = a >= 0 ? amount_[a] : amount_.x();
    std::snprintf(buf, sizeof buf, "Scale  %.4g%s%s%s", f, hasTypedValue() ? " (typed)" : "", a >= 0 ? " along " : "",
                  a >= 0 ? kAxis[a] : "");
  } else {
    std::snprintf(buf, sizeof buf, "Rotate  %.4g deg%s about %s", amount_.x(), hasTypedValue() ? " (typed)" : "",
                  a >= 0 ? kAxis[a] : "the view");
  }
  std::string s = buf;
  if (proportional_.enabled) {
    std::snprintf(buf, sizeof buf, "  |  proportional radius %.3g (wheel)", proportional_.radius);
    s += buf;
  }
  return s;
}

void TransformTool::confirm() { active_ = false; }

void TransformTool::cancel() {
  if (active_) current_ = start_;
  active_ = false;
}

}  // namespace squashpose::viewer
