#include "viewer/core/overlay_geometry.h"

#include <algorithm>

namespace squashpose::viewer {

std::vector<std::pair<int, int>> cageEdges(const cage::Cage& cage) {
  std::vector<std::pair<int, int>> edges;
  int offset = 0;
  for (int f = 0; f < cage.faceCount(); ++f) {
    const int k = cage.faceVertexCounts[f];
    for (int j = 0; j < k; ++j) {
      int a = cage.faceVertexIndices[offset + j], b = cage.faceVertexIndices[offset + (j + 1) % k];
      if (a > b) std::swap(a, b);
      edges.emplace_back(a, b);
    }
    offset += k;
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<std::pair<int, int>> latticeEdges(const std::array<int, 3>& n) {
  std::vector<std::pair<int, int>> edges;
  auto index = [&](int i, int j, int k) { return i + n[0] * (j + n[1] * k); };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (i + 1 < n[0]) edges.emplace_back(index(i, j, k), index(i + 1, j, k));
        if (j + 1 < n[1]) edges.emplace_back(index(i, j, k), index(i, j + 1, k));
        if (k + 1 < n[2]) edges.emplace_back(index(i, j, k), index(i, j, k + 1));
      }
  return edges;
}

}  // namespace squashpose::viewer
