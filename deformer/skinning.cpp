#include "deformer/skinning.h"

#include <thread>

#include "base/error.h"
#include "base/memory_limit.h"
#include "base/parallel.h"
#include "scene/frame_range.h"

namespace squashpose::deformer {

void skinGltfCage(const cage::GltfCharacter& c, const GltfPose& pose, Points3d& positions, LinearMaps* linear) {
  const Eigen::Index nv = c.cage.vertexCount();
  Points3d morphed = c.cage.restPositions;
  for (std::size_t k = 0; k < c.morphTargets.size(); ++k)
    if (pose.morphWeights[k] != 0.0) morphed += pose.morphWeights[k] * c.morphTargets[k];
  positions.resize(nv, 3);
  if (linear) linear->resize(nv, 9);
  std::vector<Eigen::Matrix4d> joint;
  if (c.skinned)
    for (std::size_t j = 0; j < c.jointNodes.size(); ++j)
      joint.push_back(pose.world[static_cast<std::size_t>(c.jointNodes[j])] * c.inverseBindMatrices[j]);
  const Eigen::Matrix4d placed =
      c.meshNode >= 0 ? pose.world[static_cast<std::size_t>(c.meshNode)] : Eigen::Matrix4d::Identity();
  for (Eigen::Index v = 0; v < nv; ++v) {
    Eigen::Matrix4d blend = Eigen::Matrix4d::Zero();
    if (c.skinned) {
      for (int k = c.skin.offsets[static_cast<std::size_t>(v)]; k < c.skin.offsets[static_cast<std::size_t>(v) + 1];
           ++k)
        blend += c.skin.weights[static_cast<std::size_t>(k)] *
                 joint[static_cast<std::size_t>(c.skin.joints[static_cast<std::size_t>(k)])];
    } else {
      blend = placed;
    }
    const Eigen::Vector4d p = blend * Eigen::Vector4d(morphed(v, 0), morphed(v, 1), morphed(v, 2), 1.0);
    positions.row(v) = p.head<3>().transpose();
    if (linear)
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) (*linear)(v, 3 * r + col) = blend(r, col);
  }
}

int gltfClipIndex(const scene::Animation& animation, const std::string& label) {
  if (label.empty()) return -1;
  return cage::findGltfClip(*animation.gltf.character, label);
}

SkinnedShot skinGltfShot(const scene::Animation& animation) {
  const cage::GltfCharacter& c = *animation.gltf.character;
  const int clip = gltfClipIndex(animation, animation.gltf.clip);
  const int frames = animation.range.count();
  SkinnedShot shot;
  shot.positions.resize(static_cast<std::size_t>(frames));
  shot.linear.resize(static_cast<std::size_t>(frames));
  parallelFor(frames, static_cast<int>(std::thread::hardware_concurrency()), [&](int i) {
    const double seconds = gltfClipSeconds(animation.range.first + i, animation.range.first, animation.fps);
    skinGltfCage(c, sampleGltfPose(c, clip, seconds), shot.positions[static_cast<std::size_t>(i)],
                 &shot.linear[static_cast<std::size_t>(i)]);
  });
  return shot;
}

std::uint64_t estimateGltfShotBytes(const scene::Animation& animation) {
  if (animation.gltf.empty()) return 0;
  constexpr std::uint64_t kBytesPerVertexPerFrame = 24 + 72;
  const auto vertices = static_cast<std::uint64_t>(animation.gltf.character->cage.vertexCount());
  std::uint64_t frames = static_cast<std::uint64_t>(std::max(1, animation.range.count()));
  if (!animation.gltf.scalesClip.empty() && animation.gltf.scalesClip != animation.gltf.clip)
    frames = saturatingMulAdd(
        1,
        scene::gltfClipFrames(*animation.gltf.character, gltfClipIndex(animation, animation.gltf.scalesClip),
                              animation.range.first, animation.fps)
            .count(),
        frames);
  return saturatingMulAdd(saturatingMulAdd(vertices, frames), kBytesPerVertexPerFrame);
}

Trajectory gltfJointPath(const scene::Animation& animation, const std::string& jointName, const std::string& where) {
  if (animation.gltf.empty()) throw InputError(where + ": poseSpace.tracker.joint: a joint tracker needs a glTF cage");
  const cage::GltfCharacter& c = *animation.gltf.character;
  const int joint = c.jointNamed(jointName);
  if (joint < 0)
    throw InputError(where + ": poseSpace.tracker.joint: no joint named \"" + jointName + "\" in " + c.file);
  const int clip = gltfClipIndex(animation, animation.gltf.clip);
  Trajectory x(animation.range.count(), 3);
  for (int i = 0; i < animation.range.count(); ++i) {
    const GltfPose pose =
        sampleGltfPose(c, clip, gltfClipSeconds(animation.range.first + i, animation.range.first, animation.fps));
    x.row(i) = pose.world[static_cast<std::size_t>(c.jointNodes[static_cast<std::size_t>(joint)])]
                   .block<3, 1>(0, 3)
                   .transpose();
  }
  return x;
}

}  // namespace squashpose::deformer
