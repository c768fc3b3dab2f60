#pragma once
// Reads a baked GLB back with tinygltf and evaluates it as a glTF player
// would at one keyframe: base + Σ w_i · target_i, then the node's T·R·S.
// Independent of the exporter's code, so a test can compare the two.
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace squashpose::test {

inline std::vector<float> accessorFloats(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const int components = tinygltf::GetNumComponentsInType(a.type);
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("not float");
  std::vector<float> out(a.count * components);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
  return out;
}

struct LoadedGlb {
  tinygltf::Model model;
  std::vector<float> times;
};

inline LoadedGlb loadGlb(const std::string& bytes) {
  LoadedGlb g;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&g.model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned int>(bytes.size())))
    throw std::runtime_error("tinygltf: " + err);
  const tinygltf::Animation& a = g.model.animations.at(0);
  g.times = accessorFloats(g.model, a.samplers.at(0).input);
  return g;
}

/// World-space positions at keyframe `k` of the only animation.
inline std::vector<Eigen::Vector3d> evaluateGlb(const LoadedGlb& g, int k) {
  const tinygltf::Model& m = g.model;
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const std::vector<float> base = accessorFloats(m, p.attributes.at("POSITION"));
  const std::size_t targetCount = p.targets.size();
  std::vector<double> weights(targetCount, 0.0);
  Eigen::Vector3d t(0, 0, 0), s(1, 1, 1);
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (const tinygltf::AnimationChannel& c : m.animations.at(0).channels) {
    const std::vector<float> out = accessorFloats(m, m.animations[0].samplers.at(c.sampler).output);
    if (c.target_path == "translation") t = Eigen::Vector3d(out[3 * k], out[3 * k + 1], out[3 * k + 2]);
    if (c.target_path == "scale") s = Eigen::Vector3d(out[3 * k], out[3 * k + 1], out[3 * k + 2]);
    if (c.target_path == "rotation")
      r = Eigen::Quaterniond(out[4 * k + 3], out[4 * k], out[4 * k + 1], out[4 * k + 2]).normalized();
    if (c.target_path == "weights")
      for (std::size_t i = 0; i < targetCount; ++i) weights[i] = out[k * targetCount + i];
  }
  std::vector<Eigen::Vector3d> local(base.size() / 3);
  for (std::size_t v = 0; v < local.size(); ++v)
    local[v] = Eigen::Vector3d(base[3 * v], base[3 * v + 1], base[3 * v + 2]);
  for (std::size_t i = 0; i < targetCount; ++i) {
    if (weights[i] == 0.0) continue;
    const std::vector<float> d = accessorFloats(m, p.targets[i].at("POSITION"));
    for (std::size_t v = 0; v < local.size(); ++v)
      local[v] += weights[i] * Eigen::Vector3d(d[3 * v], d[3 * v + 1], d[3 * v + 2]);
  }
  Eigen::Affine3d M = Eigen::Translation3d(t) * r * Eigen::Scaling(s);
  for (Eigen::Vector3d& v : local) v = M * v;
  return local;
}

}  // namespace squashpose::test
