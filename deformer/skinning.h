#pragma once
// A glTF character's cage per frame (docs/design.md §3.1, "Skinned animation"):
// morph targets first, then the skin — the glTF 2.0 specification's order —
//   p_v = rest_v + Σ_k w_k(t) target_k,v
//   skinned_v = Σ_j weight_vj · G_j(t) · IBM_j · p_v      (G_j: joint j's node's global transform)
// and for a mesh without a skin, G(mesh node)(t) · p_v. The skinned mesh
// node's own transform is ignored, as the specification says. The result is
// in the file's scene space, the object-local space of the Rig.
//
// Every vertex also has its blended matrix B_v(t) = Σ_j weight_vj G_j IBM_j
// (G(mesh node) without a skin): bind space is the mesh's own space, in which
// the morph targets live, and a delta d in bind space is B_v(t)'s linear part
// times d in object space.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "cage/gltf.h"
#include "deformer/gltf_clip.h"
#include "deformer/pose_features.h"
#include "scene/scene.h"

namespace squashpose::deformer {

/// Per vertex, the linear part of its blended matrix, row-major 3×3 in a row of 9.
using LinearMaps = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;

/// The seconds into the clip at frame `frame` of a shot starting at `first`.
inline double gltfClipSeconds(int frame, int first, double fps) { return (frame - first) / fps; }

/// The cage at `pose` (#V by 3) and, if `linear` is given, every vertex's blended linear map.
void skinGltfCage(const cage::GltfCharacter& character, const GltfPose& pose, Points3d& positions, LinearMaps* linear);

/// The shot's base cages from its glTF source: one per frame of the range.
struct SkinnedShot {
  std::vector<Points3d> positions;  ///< per frame, #V by 3, object-local
  std::vector<LinearMaps> linear;   ///< per frame, #V by 9
};

/// animation.gltf's clip (by name; none = the rest pose) over animation.range
/// at animation.fps. Throws InputError if the clip does not exist.
SkinnedShot skinGltfShot(const scene::Animation& animation);

/// What skinGltfShot and a shown clip's sculpted one (animation.gltf.scalesClip)
/// take: 96 bytes per cage vertex per frame (a position and a 3×3 map);
/// saturating, for checkMemoryEstimate before they are made. 0 without a glTF
/// source.
std::uint64_t estimateGltfShotBytes(const scene::Animation& animation);

/// The world position (before M(t)) of joint `jointName` at each frame of the
/// shot. Throws InputError ("where: poseSpace.tracker.joint: ...") if the shot
/// has no glTF source or no such joint.
Trajectory gltfJointPath(const scene::Animation& animation, const std::string& jointName, const std::string& where);

/// The index of the clip `label` names in the animation's character, or -1 for "".
int gltfClipIndex(const scene::Animation& animation, const std::string& label);

}  // namespace squashpose::deformer
