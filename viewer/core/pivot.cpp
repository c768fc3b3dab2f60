#include "viewer/core/pivot.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace squashpose::viewer {

const std::vector<std::pair<PivotMode, std::string>>& pivotModeNames() {
  static const std::vector<std::pair<PivotMode, std::string>> names = {
      {PivotMode::MedianPoint, "median point"},
      {PivotMode::ActiveElement, "active element"},
      {PivotMode::IndividualOrigins, "individual origins"},
      {PivotMode::Cursor, "3D cursor"},
      {PivotMode::Ground, "ground"},
  };
  return names;
}

const std::string& pivotModeName(PivotMode mode) {
  for (const auto& [value, name] : pivotModeNames())
    if (value == mode) return name;
  return pivotModeNames().front().second;
}

std::vector<int> selectedGroups(const Selection& selection, std::span<const std::pair<int, int>> edges) {
  const int n = selection.size();
  // Union-find over the edges whose both ends are selected.
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [a, b] : edges)
    if (selection.isSelected(a) && selection.isSelected(b)) {
      const int ra = root(a), rb = root(b);
      parent[std::max(ra, rb)] = std::min(ra, rb);  // the lower index stays the root
    }
  std::vector<int> group(static_cast<std::size_t>(n), -1), numberOfRoot(static_cast<std::size_t>(n), -1);
  int groups = 0;
  for (int i = 0; i < n; ++i) {
    if (!selection.isSelected(i)) continue;
    const int r = root(i);
    if (numberOfRoot[r] < 0) numberOfRoot[r] = groups++;
    group[i] = numberOfRoot[r];
  }
  return group;
}

Eigen::Vector3d groundPivot(const Selection& selection, const Points3d& world, const Eigen::Vector3d& up) {
  const Eigen::Vector3d median = selectionCentre(selection, world);
  if (selection.empty()) return median;
  double lowest = std::numeric_limits<double>::infinity();
  for (int i : selection.indices()) lowest = std::min(lowest, world.row(i).dot(up));
  return median - (median.dot(up) - lowest) * up;
}

Eigen::Vector3d mainPivot(const PivotContext& context, const Selection& selection, const Points3d& world) {
  switch (context.mode) {
    case PivotMode::ActiveElement:
      if (selection.isSelected(context.activePoint) && context.activePoint < world.rows())
        return world.row(context.activePoint).transpose();
      break;
    case PivotMode::Cursor:
      return context.cursor;
    case PivotMode::Ground:
      return groundPivot(selection, world, context.up);
    case PivotMode::MedianPoint:
    case PivotMode::IndividualOrigins:
      break;
  }
  return selectionCentre(selection, world);
}

Points3d pointPivots(const PivotContext& context, const Selection& selection, const Points3d& world) {
  Points3d pivots(world.rows(), 3);
  pivots.rowwise() = mainPivot(context, selection, world).transpose();
  if (context.mode != PivotMode::IndividualOrigins || context.edges.empty()) return pivots;
  const std::vector<int> group = selectedGroups(selection, context.edges);
  const int groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  Points3d sum = Points3d::Zero(groups, 3);
  std::vector<int> count(static_cast<std::size_t>(groups), 0);
  for (int i = 0; i < static_cast<int>(group.size()) && i < world.rows(); ++i)
    if (group[i] >= 0) {
      sum.row(group[i]) += world.row(i);
      ++count[group[i]];
    }
  for (int i = 0; i < static_cast<int>(group.size()) && i < world.rows(); ++i)
    if (group[i] >= 0) pivots.row(i) = sum.row(group[i]) / count[group[i]];
  return pivots;
}

}  // namespace squashpose::viewer
