#include "bench/reference_cage.h"

#include <vector>

namespace squashpose::bench {

cage::Cage makeQuadSphere(int k) {
  if (k < 1) k = 1;
  cage::Cage c;
  const int n = k + 1;
  // Grid points of the cube's surface, numbered in first-use order; a point on
  // an edge or corner of the cube is one vertex shared by its sides.
  std::vector<int> id(static_cast<std::size_t>(n) * n * n, -1);
  std::vector<Eigen::Vector3d> pts;
  auto vertex = [&](int x, int y, int z) {
    int& v = id[(static_cast<std::size_t>(x) * n + y) * n + z];
    if (v < 0) {
      v = static_cast<int>(pts.size());
      pts.push_back(Eigen::Vector3d(2.0 * x / k - 1.0, 2.0 * y / k - 1.0, 2.0 * z / k - 1.0).normalized());
    }
    return v;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, cax = (axis + 2) % 3;
    for (int side : {0, k}) {
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
          int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
          int quad[4];
          for (int q = 0; q < 4; ++q) {
            int p[3];
            p[axis] = side;
            p[b] = corner[q][0];
            p[cax] = corner[q][1];
            quad[q] = vertex(p[0], p[1], p[2]);
          }
          // (b, c) counter-clockwise faces +axis; the side at 0 faces -axis.
          c.faceVertexCounts.push_back(4);
          if (side == k)
            c.faceVertexIndices.insert(c.faceVertexIndices.end(), {quad[0], quad[1], quad[2], quad[3]});
          else
            c.faceVertexIndices.insert(c.faceVertexIndices.end(), {quad[0], quad[3], quad[2], quad[1]});
        }
      }
    }
  }
  c.restPositions.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t v = 0; v < pts.size(); ++v) c.restPositions.row(static_cast<Eigen::Index>(v)) = pts[v].transpose();
  return c;
}

}  // namespace squashpose::bench
