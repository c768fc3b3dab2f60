#pragma once
// The bake as glTF 2.0 binary (GLB): a blend-shape animation that reproduces
// the deformed surface (docs/design.md §3, coefficient form).
//
//  - mesh: the refined rest cage (level-L vertices or limit surface, as the
//    Rig's refiner is set), triangulated, with normals;
//  - one morph target per enabled pose instance with a shape, layer by layer
//    (a null instance, whose delta is zero, has none): the refined
//    instance delta refine(rest + d) − refine(rest), exact for positions
//    because refinement is linear in the cage. Normals are not linear: the
//    target's normal delta is the difference at α = 1, so normals are
//    approximate between instances;
//  - per-vertex animated cages (skinning, capture): one more morph target per
//    baked frame, refine(base(t)) − refine(rest), driven one-hot;
//  - one animation, sampled on every frame, LINEAR: node translation, rotation
//    and scale from M(t), and the morph weights (α_i(t), then the one-hot frames).
//
// Time is seconds since the shot's first frame: t = (frame − shot.first) / fps.
// The scene's extras carry {"squashpose": {fps, shotFirstFrame, firstFrame,
// lastFrame, level, limit, instanceTargets, frameTargets}} for importers that
// want frame numbers back.
#include <cstdint>
#include <functional>
#include <string>

#include "deformer/shot_samples.h"
#include "cage/gltf.h"
#include "deformer/rig.h"

namespace squashpose::bake {

struct GlbOptions {
  std::string name = "squashpose";           ///< node and mesh name; default "squashpose"
  bool perVertexFrames = false;              ///< add the per-frame base targets; default false
  const cage::Points3d* restCage = nullptr;  ///< #V by 3 object-local rest cage; required
  /// Called after each target is refined and written (done, total targets),
  /// on the calling thread.
  std::function<void(int, int)> progress;
  /// A glTF character's scene: the GLB keeps its rig (export_glb_rig.cpp,
  /// docs/bake.md "A glTF character's GLB"): the character's nodes, skin and
  /// inverse bind matrices, the refined mesh skinned by refined weights, its
  /// own morph targets and the instances' bind-space deltas as targets, and
  /// the clip `clip` (-1: the rest pose) resampled at every baked frame.
  const cage::GltfCharacter* character = nullptr;
  int clip = -1;
};

/// Sizes of the GLB a bake would write, known before any refinement.
struct GlbPlan {
  int vertexCount = 0;
  int triangleCount = 0;
  int instanceTargets = 0;
  int frameTargets = 0;
  int characterTargets = 0;  ///< a glTF character's own morph targets
  std::uint64_t bytes = 0;   ///< upper estimate of the file size
};

/// The Rig must be compiled with its refiner. Throws InputError when the file
/// would exceed glTF's 4 GiB limit (naming the size and what to lower).
/// With `character`, the GLB that keeps its rig (GlbOptions::character).
GlbPlan planGlb(const deformer::Rig& rig, scene::FrameRange frames, bool perVertexFrames,
                const cage::GltfCharacter* character = nullptr);

/// GLB bytes of the bake over samples.frames. Deterministic: the same inputs
/// give the same bytes, whatever the Refiner's thread count.
std::string exportGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options);

/// The same bytes written to `path` (atomically: a temporary beside it, then
/// renamed), the binary chunk streamed from the refined arrays: the file is
/// never whole in memory. Returns its size. Throws as exportGlb, and
/// InputError naming `path` if it cannot be written (nothing left behind).
std::uint64_t writeGlbFile(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options,
                           const std::string& path);

/// M = T·R·S split into glTF's translation, rotation (x, y, z, w) and scale.
/// A negative determinant goes into the x scale.
void decomposeTrs(const Eigen::Affine3d& m, Eigen::Vector3d& translation, Eigen::Quaterniond& rotation,
                  Eigen::Vector3d& scale);

}  // namespace squashpose::bake
