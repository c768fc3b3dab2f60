#include "viewer/core/mesh_volume.h"

#include <Eigen/Geometry>

namespace squashpose::viewer {

double meshVolume(const cage::Points3f& positions, std::span<const std::uint32_t> triangles) {
  if (positions.rows() == 0) return 0.0;
  // Relative to the first vertex, not the origin: keeps the terms small (and
  // the sum accurate) for an object far from the origin.
  const Eigen::Vector3d o = positions.row(0).cast<double>().transpose();
  double six = 0.0;
  const std::size_t n = triangles.size() / 3 * 3;
  for (std::size_t t = 0; t < n; t += 3) {
    const Eigen::Vector3d a = positions.row(triangles[t]).cast<double>().transpose() - o;
    const Eigen::Vector3d b = positions.row(triangles[t + 1]).cast<double>().transpose() - o;
    const Eigen::Vector3d c = positions.row(triangles[t + 2]).cast<double>().transpose() - o;
    six += a.dot(b.cross(c));
  }
  return six / 6.0;
}

}  // namespace squashpose::viewer
