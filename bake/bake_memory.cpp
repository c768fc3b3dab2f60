// The bake's memory in closed form, from the scene and the options alone (no
// Rig compiled): the refiner's estimate, each thread's frame buffers and OBJ
// text, the GLB (streamed to its file: the base mesh, its triangles and one
// target buffer per thread, whatever the number of targets) and the
// per-frame samples.
#include <algorithm>

#include "bake/bake.h"
#include "bake/export_glb_parts.h"
#include "base/memory_limit.h"
#include "deformer/skinning.h"
#include "subdiv/refiner.h"

namespace squashpose::bake {
namespace {

constexpr std::uint64_t kObjBytesPerVertex = 120;            // "v" and "vn" lines and a face's share
constexpr std::uint64_t kGlbBytesPerVertexPerTarget = 24;    // float positions and normals
constexpr std::uint64_t kGlbIndexBytesPerVertex = 24;        // about two triangles per vertex
constexpr std::uint64_t kSampleBytesPerFramePerLayer = 512;  // poses, weights, CSV text

bool wants(const std::vector<std::string>& formats, const char* format) {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

}  // namespace

std::uint64_t estimateBakeMemory(const scene::Scene& scene, const BakeOptions& options) {
  const std::vector<std::string>& formats = options.formats ? *options.formats : scene.output.formats;
  const scene::FrameRange frames = options.frames.value_or(scene.animation.range);
  const auto frameCount = static_cast<std::uint64_t>(std::max(1, frames.count()));
  subdiv::RefinerOptions refinerOptions;
  refinerOptions.level = std::clamp(options.level.value_or(scene.output.level), 0, 6);
  refinerOptions.limit = options.limit.value_or(scene.output.limit);

  std::uint64_t bytes = saturatingMulAdd(kSampleBytesPerFramePerLayer * (scene.layers.size() + 1), frameCount);
  bytes = saturatingMulAdd(1, deformer::estimateGltfShotBytes(scene.animation), bytes);
  const bool glb = wants(formats, "glb"), obj = wants(formats, "obj");
  if (!glb && !obj) return bytes;
  bytes = saturatingMulAdd(1, subdiv::estimateRefinerBytes(scene.cage, refinerOptions), bytes);
  const std::uint64_t vertices = subdiv::countRefinement(scene.cage, refinerOptions.level).vertices;
  if (obj) {
    const auto threads = static_cast<std::uint64_t>(std::clamp(options.threads, 1, 64));
    bytes = saturatingMulAdd(saturatingMulAdd(threads, vertices), 24 + kObjBytesPerVertex, bytes);
  }
  if (glb) {
    // The base mesh and a target being written, and one being refined per thread.
    const auto buffers = static_cast<std::uint64_t>(2 + std::clamp(options.threads, 1, 64));
    bytes = saturatingMulAdd(saturatingMulAdd(vertices, buffers), kGlbBytesPerVertexPerTarget, bytes);
    bytes = saturatingMulAdd(vertices, kGlbIndexBytesPerVertex, bytes);
    if (const cage::GltfCharacter* character = scene.animation.gltf.character.get()) {
      // The refined skin (export_glb_skin.cpp): each refined vertex's list of
      // influences while it is made (a vector and 8 bytes an influence), then
      // 24 bytes per set of four; at most every joint, in sets of four.
      const auto sets = static_cast<std::uint64_t>(detail::maxSkinSets(*character));
      bytes = saturatingMulAdd(vertices, 24 + 8 * 4 * sets + 24 * sets, bytes);
    }
  }
  return bytes;
}

}  // namespace squashpose::bake
