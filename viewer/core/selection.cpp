#include "viewer/core/selection.h"

#include <algorithm>

namespace squashpose::viewer {

int pickNearest(std::span<const PickablePoint> points, const Eigen::Vector2d& mouse, double radiusPixels) {
  int best = -1;
  double bestDist = radiusPixels, bestDepth = 0.0;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const PickablePoint& p = points[i];
    if (!p.pickable) continue;
    const double d = (p.pixel - mouse).norm();
    if (d > radiusPixels) continue;
    // Points drawn on top of each other: prefer the one in front.
    const bool better = best < 0 || d < bestDist - 1.0 || (std::abs(d - bestDist) <= 1.0 && p.depth < bestDepth);
    if (better) {
      best = i;
      bestDist = d;
      bestDepth = p.depth;
    }
  }
  return best;
}

std::vector<int> pointsInBox(std::span<const PickablePoint> points, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) {
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const PickablePoint& p = points[i];
    if (p.pickable && (p.pixel.array() >= lo.array()).all() && (p.pixel.array() <= hi.array()).all()) out.push_back(i);
  }
  return out;
}

void Selection::resize(int count) {
  if (count == size()) return;
  flags_.assign(std::max(0, count), 0);
  count_ = 0;
  active_ = -1;
}

std::vector<int> Selection::indices() const {
  std::vector<int> out;
  out.reserve(count_);
  for (int i = 0; i < size(); ++i)
    if (flags_[i]) out.push_back(i);
  return out;
}

void Selection::selectOnly(int i) {
  clear();
  if (i >= 0 && i < size()) {
    flags_[i] = 1;
    count_ = 1;
    active_ = i;
  }
}

void Selection::toggle(int i) {
  if (i < 0 || i >= size()) return;
  flags_[i] = !flags_[i];
  count_ += flags_[i] ? 1 : -1;
  if (flags_[i]) active_ = i;
}

void Selection::add(std::span<const int> indices) {
  for (int i : indices) {
    if (i < 0 || i >= size() || flags_[i]) continue;
    flags_[i] = 1;
    ++count_;
  }
}

void Selection::selectAll() {
  std::fill(flags_.begin(), flags_.end(), 1);
  count_ = size();
}

void Selection::clear() {
  std::fill(flags_.begin(), flags_.end(), 0);
  count_ = 0;
  active_ = -1;
}

Eigen::Vector3d selectionCentre(const Selection& s, const cage::Points3d& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  if (s.empty()) return c;
  int n = 0;
  for (int i = 0; i < s.size() && i < points.rows(); ++i)
    if (s.isSelected(i)) {
      c += points.row(i).transpose();
      ++n;
    }
  return n ? Eigen::Vector3d(c / n) : c;
}

}  // namespace squashpose::viewer
