// A rigged GLB's animation, nodes and skin: the character's node tree under a
// root node that carries the shot's object transform, its clip resampled at
// every baked frame (LINEAR keys, so every player shows the specification's
// STEP, LINEAR and CUBICSPLINE values at the frames), and the mesh weights.
#include "bake/export_glb_parts.h"
#include "deformer/gltf_clip.h"
#include "deformer/skinning.h"

namespace squashpose::bake::detail {

namespace {

using tinygltf::Value;

const char* channelPath(cage::GltfChannelPath path) {
  switch (path) {
    case cage::GltfChannelPath::Translation:
      return "translation";
    case cage::GltfChannelPath::Rotation:
      return "rotation";
    case cage::GltfChannelPath::Scale:
      return "scale";
    case cage::GltfChannelPath::Weights:
      return "weights";
  }
  return "translation";
}

/// One node channel at every frame; rotations on the shorter arc from the
/// previous frame, so the player's interpolation between frames turns the short way.
RigTracks::Channel resampled(const cage::GltfChannel& channel, const std::vector<double>& times) {
  RigTracks::Channel out;
  out.node = channel.node;
  out.path = channelPath(channel.path);
  out.components = channel.width;
  std::vector<double> value(static_cast<std::size_t>(channel.width));
  for (std::size_t k = 0; k < times.size(); ++k) {
    deformer::sampleGltfChannel(channel, times[k], value.data());
    if (channel.path == cage::GltfChannelPath::Rotation && k > 0) {
      const float* previous = out.values.data() + out.values.size() - 4;
      double dot = 0.0;
      for (int c = 0; c < 4; ++c) dot += previous[c] * value[static_cast<std::size_t>(c)];
      if (dot < 0)
        for (double& v : value) v = -v;
    }
    for (double v : value) out.values.push_back(static_cast<float>(v));
  }
  return out;
}

tinygltf::Node copiedNode(const cage::GltfNode& source, int offset) {
  tinygltf::Node node;
  node.name = source.name;
  for (int child : source.children) node.children.push_back(child + offset);
  if (source.matrix) {
    node.matrix.assign(source.matrix->data(), source.matrix->data() + 16);  // column-major, as glTF's
    return node;
  }
  if (!source.translation.isZero(0.0))
    node.translation.assign(source.translation.data(), source.translation.data() + 3);
  if (!source.rotation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 0.0))
    node.rotation.assign(source.rotation.coeffs().data(), source.rotation.coeffs().data() + 4);  // x, y, z, w
  if (!source.scale.isOnes(0.0)) node.scale.assign(source.scale.data(), source.scale.data() + 3);
  return node;
}

int addSkin(tinygltf::Model& model, GlbBinary& bin, const cage::GltfCharacter& character, const RigTracks& rig,
            int offset) {
  tinygltf::Skin skin;
  for (int joint : character.jointNodes) skin.joints.push_back(joint + offset);
  skin.inverseBindMatrices = bin.addAccessor(rig.inverseBinds.data(), character.jointNodes.size(),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 16, 0);
  model.skins.push_back(std::move(skin));
  return static_cast<int>(model.skins.size()) - 1;
}

}  // namespace

RigTracks rigTracks(const cage::GltfCharacter& character, int clip, const deformer::ShotSamples& samples,
                    const FrameTracks& tracks) {
  RigTracks out;
  const int frames = samples.frameCount();
  std::vector<double> seconds;
  for (int f = samples.frames.first; f <= samples.frames.last; ++f) seconds.push_back(samples.time(f));
  if (clip >= 0)
    for (const cage::GltfChannel& channel : character.clips[static_cast<std::size_t>(clip)].channels)
      if (channel.path != cage::GltfChannelPath::Weights) out.channels.push_back(resampled(channel, seconds));
  for (const Eigen::Matrix4d& m : character.inverseBindMatrices) {
    const Eigen::Matrix4f f = m.cast<float>();
    out.inverseBinds.insert(out.inverseBinds.end(), f.data(), f.data() + 16);  // column-major, as glTF's
  }
  const std::size_t own = character.morphTargets.size();
  const std::size_t all = own + static_cast<std::size_t>(tracks.targetCount);
  out.weights.reserve(all * static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const deformer::GltfPose pose = deformer::sampleGltfPose(character, clip, seconds[static_cast<std::size_t>(k)]);
    for (std::size_t t = 0; t < own; ++t) out.weights.push_back(static_cast<float>(pose.morphWeights[t]));
    for (int i = 0; i < tracks.targetCount; ++i)
      out.weights.push_back(tracks.weights[static_cast<std::size_t>(k) * tracks.targetCount + i]);
  }
  return out;
}

void addRiggedNodesAndScene(tinygltf::Model& model, GlbBinary& bin, tinygltf::Mesh mesh, const RefinedSkin& skin,
                            const cage::GltfCharacter& character, const std::string& clipName,
                            const FrameTracks& tracks, const RigTracks& rig, tinygltf::Value extras,
                            const std::string& name) {
  constexpr int kOffset = 1;  // node 0 is the root; the character's node n is node n + 1
  tinygltf::Node root;
  root.name = name;
  root.translation = {tracks.translations[0], tracks.translations[1], tracks.translations[2]};
  root.rotation = {tracks.rotations[0], tracks.rotations[1], tracks.rotations[2], tracks.rotations[3]};
  root.scale = {tracks.scales[0], tracks.scales[1], tracks.scales[2]};
  for (std::size_t n = 0; n < character.nodes.size(); ++n)
    if (character.nodes[n].parent < 0) root.children.push_back(static_cast<int>(n) + kOffset);
  model.nodes.push_back(std::move(root));
  for (std::size_t n = 0; n < character.nodes.size(); ++n) {
    tinygltf::Node node = copiedNode(character.nodes[n], kOffset);
    // tinygltf writes a node with no property as null, which is not a node:
    // an unnamed leaf at rest (the mesh's old node) gets its index as name.
    if (node.name.empty() && node.children.empty() && node.matrix.empty() && node.translation.empty() &&
        node.rotation.empty() && node.scale.empty())
      node.name = "node " + std::to_string(n);
    model.nodes.push_back(std::move(node));
  }

  const std::size_t targets = mesh.primitives[0].targets.size();
  for (std::size_t t = 0; t < targets; ++t) mesh.weights.push_back(rig.weights[t]);
  for (std::size_t set = 0; set < static_cast<std::size_t>(skin.sets); ++set) {
    const std::string n = std::to_string(set);
    mesh.primitives[0].attributes["JOINTS_" + n] =
        bin.addAccessor(skin.joints[set].data(), skin.joints[set].size() / 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                        TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    mesh.primitives[0].attributes["WEIGHTS_" + n] =
        bin.addAccessor(skin.weights[set].data(), skin.weights[set].size() / 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                        TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  model.meshes.push_back(std::move(mesh));

  tinygltf::Scene scene;
  scene.name = name;
  scene.nodes = {0};
  int meshNode = character.meshNode >= 0 ? character.meshNode + kOffset : -1;
  if (character.skinned || meshNode < 0) {
    // A skinned mesh ignores its node's transform: a root of its own, not
    // moved, as the validator asks; an unplaced mesh hangs under the root.
    tinygltf::Node holder;
    holder.name = name + " mesh";
    model.nodes.push_back(std::move(holder));
    meshNode = static_cast<int>(model.nodes.size()) - 1;
    if (character.skinned)
      scene.nodes.push_back(meshNode);
    else
      model.nodes[0].children.push_back(meshNode);
  }
  model.nodes[static_cast<std::size_t>(meshNode)].mesh = 0;
  if (character.skinned)
    model.nodes[static_cast<std::size_t>(meshNode)].skin = addSkin(model, bin, character, rig, kOffset);

  tinygltf::Animation animation;
  animation.name = clipName;
  const int times = glbTimes(bin, tracks.times);
  addNodeTracks(bin, animation, times, tracks, 0);
  for (const RigTracks::Channel& channel : rig.channels)
    addLinearChannel(bin, animation, times, channel.values, channel.components, channel.node + kOffset, channel.path);
  if (targets > 0) addLinearChannel(bin, animation, times, rig.weights, 1, meshNode, "weights");
  model.animations.push_back(std::move(animation));

  scene.extras = std::move(extras);
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
}

}  // namespace squashpose::bake::detail
