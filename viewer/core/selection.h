#pragma once
// Selection of editable points (cage vertices or lattice points) and picking
// them on screen, as Blender does it: click selects the nearest point under the
// cursor, Shift+click toggles it, B drags a box that adds, A selects all,
// Alt+A none. Works on projected points only, so it needs no GPU.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "cage/cage.h"
#include "viewer/core/camera.h"

namespace squashpose::viewer {

/// A point as the picker sees it: where it is on screen and whether it can be
/// picked (in front of the camera and not facing away when occlusion applies).
struct PickablePoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double depth = 0.0;
  bool pickable = true;
};

/// Index of the pickable point nearest to `mouse` within `radiusPixels`
/// (ties within a pixel go to the nearer to the camera), or -1.
int pickNearest(std::span<const PickablePoint> points, const Eigen::Vector2d& mouse, double radiusPixels);

/// Indices of pickable points inside the box spanned by two corners (any order).
std::vector<int> pointsInBox(std::span<const PickablePoint> points, const Eigen::Vector2d& cornerA,
                             const Eigen::Vector2d& cornerB);

class Selection {
 public:
  /// Resizes to `count` points, clearing the selection if the count changes
  /// (the points are then different points).
  void resize(int count);
  int size() const { return static_cast<int>(flags_.size()); }

  bool isSelected(int i) const { return i >= 0 && i < size() && flags_[i]; }
  int count() const { return count_; }
  bool empty() const { return count_ == 0; }
  std::vector<int> indices() const;
  /// The active point (Blender's active element): the one clicked or
  /// Shift+clicked on last, while it stays selected; -1 when none.
  int active() const { return isSelected(active_) ? active_ : -1; }

  /// Click: only `i` selected (i < 0, a click on nothing, clears).
  void selectOnly(int i);
  /// Shift+click: toggles `i`.
  void toggle(int i);
  void add(std::span<const int> indices);
  void selectAll();
  void clear();

  bool operator==(const Selection& o) const { return flags_ == o.flags_ && active() == o.active(); }

 private:
  std::vector<char> flags_;
  int count_ = 0;
  int active_ = -1;
};

/// Centre (mean) of the selected rows of a #P by 3 array; zero if empty.
Eigen::Vector3d selectionCentre(const Selection& s, const cage::Points3d& points);

}  // namespace squashpose::viewer
