// The glTF node tree, the skin and the animation clips, read into plain data.
#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "base/text_quote.h"
#include "cage/gltf_accessor.h"
#include "cage/gltf_parts.h"

namespace squashpose::cage {
namespace {

std::string nodePath(int n) { return "nodes[" + std::to_string(n) + "]"; }

GltfNode restOfNode(const tinygltf::Node& n, const std::string& at) {
  GltfNode node;
  node.name = n.name;
  auto finite = [&](const std::vector<double>& v, std::size_t size, const char* key) {
    if (v.empty()) return false;
    if (v.size() != size)
      throw InputError(at + "." + key + ": " + std::to_string(v.size()) + " numbers, " + std::to_string(size) +
                       " expected");
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(at + "." + key + ": not a finite number");
    return true;
  };
  if (finite(n.matrix, 16, "matrix")) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 16; ++c) m(c % 4, c / 4) = n.matrix[static_cast<std::size_t>(c)];  // column-major
    node.matrix = m;
  }
  if (finite(n.translation, 3, "translation"))
    node.translation = {n.translation[0], n.translation[1], n.translation[2]};
  if (finite(n.rotation, 4, "rotation")) {
    node.rotation = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (node.rotation.norm() < 1e-12) throw InputError(at + ".rotation: a zero quaternion");
    node.rotation.normalize();
  }
  if (finite(n.scale, 3, "scale")) node.scale = {n.scale[0], n.scale[1], n.scale[2]};
  return node;
}

GltfChannelPath channelPath(const std::string& path, const std::string& at) {
  if (path == "translation") return GltfChannelPath::Translation;
  if (path == "rotation") return GltfChannelPath::Rotation;
  if (path == "scale") return GltfChannelPath::Scale;
  if (path == "weights") return GltfChannelPath::Weights;
  throw InputError(at + ": unknown target path \"" + path + "\" (translation, rotation, scale or weights)");
}

GltfInterpolation samplerInterpolation(const std::string& name, const std::string& at) {
  if (name == "LINEAR" || name.empty()) return GltfInterpolation::Linear;
  if (name == "STEP") return GltfInterpolation::Step;
  if (name == "CUBICSPLINE") return GltfInterpolation::CubicSpline;
  throw InputError(at + ": unknown interpolation " + quotedToken(name) + " (LINEAR, STEP or CUBICSPLINE)");
}

GltfChannel readChannel(const tinygltf::Model& model, const tinygltf::Animation& anim, std::size_t c,
                        const std::string& file, const std::string& where) {
  const tinygltf::AnimationChannel& ch = anim.channels[c];
  const std::string cw = where + ".channels[" + std::to_string(c) + "]";
  if (ch.sampler < 0 || ch.sampler >= static_cast<int>(anim.samplers.size()))
    throw InputError(file + ": " + cw + ".sampler: " + std::to_string(ch.sampler) + " does not exist");
  const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(ch.sampler)];
  const std::string sw = where + ".samplers[" + std::to_string(ch.sampler) + "]";
  GltfChannel out;
  out.node = ch.target_node;
  out.path = channelPath(ch.target_path, file + ": " + cw + ".target.path");
  out.interpolation = samplerInterpolation(s.interpolation, file + ": " + sw + ".interpolation");
  out.times = readAccessor(model, s.input, {1, false, true}, file, sw + ".input");
  if (out.times.empty()) throw InputError(file + ": " + sw + ".input: a sampler needs at least one key");
  for (std::size_t k = 1; k < out.times.size(); ++k)
    if (out.times[k] < out.times[k - 1])
      throw InputError(file + ": " + sw + ".input: key " + std::to_string(k) + " is before the key before it");
  const std::size_t keys = out.times.size();
  const std::size_t perKey = out.interpolation == GltfInterpolation::CubicSpline ? 3 : 1;
  const std::size_t outputs = accessorCount(model, s.output, file, sw + ".output");
  if (out.path == GltfChannelPath::Weights) {
    if (outputs % (keys * perKey) != 0 || outputs == 0)
      throw InputError(file + ": " + sw + ".output: " + std::to_string(outputs) +
                       " weights are not a whole number per key (" + std::to_string(keys * perKey) + " keys)");
    out.width = static_cast<int>(outputs / (keys * perKey));
    out.values = readAccessor(model, s.output, {1, true, false}, file, sw + ".output");
  } else {
    out.width = out.path == GltfChannelPath::Rotation ? 4 : 3;
    if (outputs != keys * perKey)
      throw InputError(file + ": " + sw + ".output: " + std::to_string(outputs) + " values for " +
                       std::to_string(keys) + " keys (" + std::to_string(keys * perKey) + " expected)");
    out.values =
        readAccessor(model, s.output, {out.width, true, out.path != GltfChannelPath::Rotation}, file, sw + ".output");
  }
  return out;
}

}  // namespace

void readGltfNodes(const tinygltf::Model& model, const std::string& file, GltfCharacter& out) {
  const int count = static_cast<int>(model.nodes.size());
  out.nodes.clear();
  for (int n = 0; n < count; ++n)
    out.nodes.push_back(restOfNode(model.nodes[static_cast<std::size_t>(n)], file + ": " + nodePath(n)));
  for (int n = 0; n < count; ++n) {
    const std::vector<int>& children = model.nodes[static_cast<std::size_t>(n)].children;
    for (std::size_t i = 0; i < children.size(); ++i) {
      const int c = children[i];
      const std::string at = file + ": " + nodePath(n) + ".children[" + std::to_string(i) + "]: ";
      if (c < 0 || c >= count) throw InputError(at + "node " + std::to_string(c) + " does not exist");
      GltfNode& child = out.nodes[static_cast<std::size_t>(c)];
      if (child.parent >= 0 || c == n)
        throw InputError(at + "node " + std::to_string(c) + " already has a parent (the nodes must form trees)");
      child.parent = n;
      out.nodes[static_cast<std::size_t>(n)].children.push_back(c);
    }
  }
  // One parent each, so a cycle is a walk up that never reaches a root.
  for (int n = 0; n < count; ++n) {
    int up = n;
    for (int steps = 0; up >= 0; ++steps, up = out.nodes[static_cast<std::size_t>(up)].parent)
      if (steps > count) throw InputError(file + ": " + nodePath(n) + ": the node is its own ancestor (a cycle)");
  }
  for (const GltfNode& node : out.nodes)
    if (node.matrix && (node.translation != Eigen::Vector3d::Zero() || node.scale != Eigen::Vector3d::Ones() ||
                        !node.rotation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs())))
      throw InputError(file + ": " + nodePath(static_cast<int>(&node - out.nodes.data())) +
                       ": gives both a matrix and TRS");
}

void readGltfSkin(const tinygltf::Model& model, const std::string& file, GltfCharacter& out) {
  out.skinned = false;
  if (out.meshNode < 0) return;
  const int skin = model.nodes[static_cast<std::size_t>(out.meshNode)].skin;
  if (skin < 0) return;
  const std::string where = "skins[" + std::to_string(skin) + "]";
  if (skin >= static_cast<int>(model.skins.size()))
    throw InputError(file + ": " + nodePath(out.meshNode) + ".skin: " + std::to_string(skin) + " does not exist");
  const tinygltf::Skin& s = model.skins[static_cast<std::size_t>(skin)];
  if (s.joints.empty()) throw InputError(file + ": " + where + ".joints: a skin needs at least one joint");
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    if (s.joints[j] < 0 || s.joints[j] >= static_cast<int>(out.nodes.size()))
      throw InputError(file + ": " + where + ".joints[" + std::to_string(j) + "]: node " + std::to_string(s.joints[j]) +
                       " does not exist");
  out.skinned = true;
  out.jointNodes = s.joints;
  out.inverseBindMatrices.assign(s.joints.size(), Eigen::Matrix4d::Identity());
  if (s.inverseBindMatrices < 0) return;
  const std::vector<double> m =
      readAccessor(model, s.inverseBindMatrices, {16, false, true}, file, where + ".inverseBindMatrices");
  if (m.size() < 16 * s.joints.size())
    throw InputError(file + ": " + where + ".inverseBindMatrices: " + std::to_string(m.size() / 16) + " matrices for " +
                     std::to_string(s.joints.size()) + " joints");
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    out.inverseBindMatrices[j] = Eigen::Map<const Eigen::Matrix4d>(m.data() + 16 * j);  // column-major
}

void readGltfClips(const tinygltf::Model& model, const std::string& file, GltfCharacter& out) {
  out.clips.clear();
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& anim = model.animations[a];
    const std::string where = "animations[" + std::to_string(a) + "]";
    GltfClip clip;
    clip.name = anim.name;
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const int node = anim.channels[c].target_node;
      if (node < 0) continue;  // a channel without a node targets an extension's object
      if (node >= static_cast<int>(out.nodes.size()))
        throw InputError(file + ": " + where + ".channels[" + std::to_string(c) +
                         "].target.node: " + std::to_string(node) + " does not exist");
      clip.channels.push_back(readChannel(model, anim, c, file, where));
      if (clip.channels.back().path != GltfChannelPath::Weights && out.nodes[static_cast<std::size_t>(node)].matrix)
        throw InputError(file + ": " + where + ".channels[" + std::to_string(c) + "]: animates " + nodePath(node) +
                         ", which is given by a matrix (the specification allows TRS animation only on TRS nodes)");
      clip.duration = std::max(clip.duration, clip.channels.back().times.back());
    }
    out.clips.push_back(std::move(clip));
  }
}

}  // namespace squashpose::cage
