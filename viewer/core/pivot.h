#pragma once
// Where scale (S) and rotate (R) turn about, as Blender's "transform pivot
// point", plus "ground": the selection's median dropped to its lowest point
// along the up axis, so a squash or a stretch keeps the feet on the floor.
// Pure geometry on world-space points: no scene, no GPU.
#include <Eigen/Core>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cage/cage.h"
#include "viewer/core/selection.h"

namespace squashpose::viewer {

using cage::Points3d;

enum class PivotMode {
  MedianPoint,        ///< the mean of the selected points (Blender's default)
  ActiveElement,      ///< the point clicked last (the median when it is not selected)
  IndividualOrigins,  ///< each connected group of selected points about its own median
  Cursor,             ///< the 3D cursor
  Ground,             ///< the median, moved down along the up axis to the selection's lowest point
};

/// The pivot modes with their menu names, in menu order: the one table the
/// panel, the header and the tests read.
const std::vector<std::pair<PivotMode, std::string>>& pivotModeNames();
const std::string& pivotModeName(PivotMode mode);

/// What a pivot needs besides the selection and the points.
struct PivotContext {
  PivotMode mode = PivotMode::MedianPoint;
  int activePoint = -1;                              ///< ActiveElement: the last clicked point
  Eigen::Vector3d cursor = Eigen::Vector3d::Zero();  ///< Cursor: world position
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();     ///< Ground: the world's up axis (unit)
  /// IndividualOrigins: the edges joining points (cage or lattice edges); the
  /// selected points connected by them form one group. Empty: one group.
  std::vector<std::pair<int, int>> edges;
};

/// Per point, the index of its connected group among the selected points
/// (0, 1, …, in order of each group's lowest index); -1 for unselected points.
std::vector<int> selectedGroups(const Selection& selection, std::span<const std::pair<int, int>> edges);

/// The median dropped to the lowest selected point along `up`.
Eigen::Vector3d groundPivot(const Selection& selection, const Points3d& world, const Eigen::Vector3d& up);

/// The single pivot of a mode (for IndividualOrigins, the median): where the
/// tool measures the mouse from and what the panel shows.
Eigen::Vector3d mainPivot(const PivotContext& context, const Selection& selection, const Points3d& world);

/// The pivot each selected point turns about (#P by 3; rows of unselected points
/// are the main pivot). Only IndividualOrigins gives different rows.
Points3d pointPivots(const PivotContext& context, const Selection& selection, const Points3d& world);

}  // namespace squashpose::viewer
