#include "viewer/core/transform_tool.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace squashpose::viewer {

double proportionalWeight(double distance, double radius) {
  if (!(radius > 0) || distance >= radius) return 0.0;
  const double t = 1.0 - distance / radius;
  return t * t * (3.0 - 2.0 * t);
}

void TransformTool::begin(TransformMode mode, const Selection& selection, const Points3d& world,
                          const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                          const Viewport& viewport, const ProportionalSettings& proportional) {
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
  mouseStart_ = mouse_ = mouse;
  camera_ = camera;
  viewport_ = viewport;
  proportional_ = proportional;
  amount_ = mode == TransformMode::Grab ? Eigen::Vector3d::Zero() : Eigen::Vector3d::Ones();

  // Distance of every point to its nearest selected point, once: the radius
  // changes during the move but the geometry at the start does not.
  nearestSel_.assign(world.rows(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < world.rows(); ++i) {
    if (selection.isSelected(i)) {
      nearestSel_[i] = 0.0;
      continue;
    }
    for (int s : selected_)
      nearestSel_[i] = std::min(nearestSel_[i], (world.row(i) - world.row(s)).norm());
  }
  computeWeights();
}

void TransformTool::computeWeights() {
  weights_.assign(start_.rows(), 0.0);
  if (proportional_.enabled)
    for (int i = 0; i < start_.rows(); ++i)
      weights_[i] = proportionalWeight(nearestSel_[i], proportional_.radius);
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
  const std::string digits = typed_ == "-" ? std::string("-0") : typed_;
  return std::strtod(digits.c_str(), nullptr);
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
  if (mode_ == TransformMode::Grab) {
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
    for (int i = 0; i < start_.rows(); ++i)
      current_.row(i) = start_.row(i) + weights_[i] * move.transpose();
  } else {
    double f = 1.0;
    if (hasTypedValue()) {
      f = typedValue();
    } else {
      const Eigen::Vector2d c = camera_.project(centre_, viewport_).pixel;
      const double r0 = (mouseStart_ - c).norm();
      // Starting on the centre gives no lever: fall back to horizontal motion.
      f = r0 > 2.0 ? (mouse_ - c).norm() / r0 : std::max(0.0, 1.0 + d.x() / 100.0);
    }
    Eigen::Vector3d factors = Eigen::Vector3d::Ones();
    if (a < 0)
      factors.setConstant(f);
    else
      factors[a] = f;
    amount_ = factors;
    for (int i = 0; i < start_.rows(); ++i) {
      const Eigen::Vector3d p = start_.row(i).transpose();
      const Eigen::Vector3d target = centre_ + factors.cwiseProduct(p - centre_);
      current_.row(i) = (p + weights_[i] * (target - p)).transpose();
    }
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
      std::snprintf(buf, sizeof buf, "Grab  D %.4g %.4g %.4g (%.4g)", amount_.x(), amount_.y(),
                    amount_.z(), amount_.norm());
  } else {
    const double f = a >= 0 ? amount_[a] : amount_.x();
    std::snprintf(buf, sizeof buf, "Scale  %.4g%s%s%s", f, hasTypedValue() ? " (typed)" : "",
                  a >= 0 ? " along " : "", a >= 0 ? kAxis[a] : "");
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
