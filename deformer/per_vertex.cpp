#include "deformer/per_vertex.h"

#include "base/error.h"

namespace squashpose::deformer {

void validatePerVertex(const scene::PerVertexAnimation& perVertex, const scene::FrameRange& range, int vertexCount) {
  if (perVertex.empty()) return;
  const int last = perVertex.firstFrame + static_cast<int>(perVertex.positions.size()) - 1;
  if (range.first < perVertex.firstFrame || range.last > last)
    throw InputError("animation.perVertex: frames " + std::to_string(perVertex.firstFrame) + ".." +
                     std::to_string(last) + " do not cover the shot " + std::to_string(range.first) + ".." +
                     std::to_string(range.last));
  for (std::size_t i = 0; i < perVertex.positions.size(); ++i) {
    const Points3d& p = perVertex.positions[i];
    const std::string where = "animation.perVertex frame " + std::to_string(perVertex.firstFrame + static_cast<int>(i));
    if (p.rows() != vertexCount)
      throw InputError(where + ": " + std::to_string(p.rows()) + " vertices, the cage has " +
                       std::to_string(vertexCount));
    if (!p.allFinite()) throw InputError(where + ": positions contain NaN or infinity");
  }
}

const Points3d& baseCageAt(const scene::PerVertexAnimation& perVertex, const Points3d& rest, int frame) {
  if (perVertex.empty()) return rest;
  return perVertex.positions[static_cast<std::size_t>(frame - perVertex.firstFrame)];
}

}  // namespace squashpose::deformer
