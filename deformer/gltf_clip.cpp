#include "deformer/gltf_clip.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace squashpose::deformer {
namespace {

using cage::GltfChannelPath;
using cage::GltfInterpolation;

/// A node's animated TRS, starting from its rest values.
struct NodeTrs {
  Eigen::Vector3d t;
  Eigen::Quaterniond r;
  Eigen::Vector3d s;
};

Eigen::Matrix4d localMatrix(const cage::GltfNode& node, const NodeTrs& trs) {
  if (node.matrix) return *node.matrix;
  Eigen::Affine3d m = Eigen::Translation3d(trs.t) * trs.r * Eigen::Scaling(trs.s);
  return m.matrix();
}

/// The keys k, k+1 around `seconds` and the fraction between them; false
/// when `seconds` is at or outside the ends (then `k` is the key to hold).
bool bracket(const std::vector<double>& times, double seconds, std::size_t& k, double& s) {
  if (seconds <= times.front()) {
    k = 0;
    return false;
  }
  if (seconds >= times.back()) {
    k = times.size() - 1;
    return false;
  }
  k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), seconds) - times.begin()) - 1;
  s = (seconds - times[k]) / (times[k + 1] - times[k]);
  return true;
}

void normaliseRotation(const cage::GltfChannel& ch, double* out) {
  if (ch.path != GltfChannelPath::Rotation) return;
  const double n = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
  if (n > 0)
    for (int c = 0; c < 4; ++c) out[c] /= n;
}

}  // namespace

void sampleGltfChannel(const cage::GltfChannel& ch, double seconds, double* out) {
  const std::size_t w = static_cast<std::size_t>(ch.width);
  const bool cubic = ch.interpolation == GltfInterpolation::CubicSpline;
  // CUBICSPLINE keys are (in-tangent, value, out-tangent); the value is the middle.
  auto value = [&](std::size_t k) { return ch.values.data() + (cubic ? (3 * k + 1) * w : k * w); };
  std::size_t k = 0;
  double s = 0;
  if (!bracket(ch.times, seconds, k, s) || ch.interpolation == GltfInterpolation::Step) {
    std::copy(value(k), value(k) + w, out);
  } else if (cubic) {
    const double td = ch.times[k + 1] - ch.times[k];
    const double s2 = s * s, s3 = s2 * s;
    const double* v0 = value(k);
    const double* b0 = ch.values.data() + (3 * k + 2) * w;  // out-tangent of key k
    const double* v1 = value(k + 1);
    const double* a1 = ch.values.data() + (3 * k + 3) * w;  // in-tangent of key k+1
    for (std::size_t c = 0; c < w; ++c)
      out[c] = (2 * s3 - 3 * s2 + 1) * v0[c] + td * (s3 - 2 * s2 + s) * b0[c] + (-2 * s3 + 3 * s2) * v1[c] +
               td * (s3 - s2) * a1[c];
  } else if (ch.path == GltfChannelPath::Rotation) {
    const double* q0 = value(k);
    const double* q1 = value(k + 1);
    const Eigen::Quaterniond a(q0[3], q0[0], q0[1], q0[2]), b(q1[3], q1[0], q1[1], q1[2]);
    const Eigen::Quaterniond q = a.normalized().slerp(s, b.normalized());  // Eigen takes the shorter arc
    out[0] = q.x();
    out[1] = q.y();
    out[2] = q.z();
    out[3] = q.w();
  } else {
    const double* v0 = value(k);
    const double* v1 = value(k + 1);
    for (std::size_t c = 0; c < w; ++c) out[c] = (1 - s) * v0[c] + s * v1[c];
  }
  normaliseRotation(ch, out);
}

GltfPose sampleGltfPose(const cage::GltfCharacter& character, int clip, double seconds) {
  const std::size_t n = character.nodes.size();
  std::vector<NodeTrs> trs(n);
  for (std::size_t i = 0; i < n; ++i)
    trs[i] = {character.nodes[i].translation, character.nodes[i].rotation, character.nodes[i].scale};
  GltfPose pose;
  pose.morphWeights = character.morphWeights;
  if (clip >= 0) {
    double v[4];
    for (const cage::GltfChannel& ch : character.clips[static_cast<std::size_t>(clip)].channels) {
      NodeTrs& node = trs[static_cast<std::size_t>(ch.node)];
      if (ch.path == GltfChannelPath::Weights) {
        if (ch.node != character.meshNode || static_cast<std::size_t>(ch.width) != pose.morphWeights.size()) continue;
        sampleGltfChannel(ch, seconds, pose.morphWeights.data());
        continue;
      }
      sampleGltfChannel(ch, seconds, v);
      if (ch.path == GltfChannelPath::Translation) node.t = {v[0], v[1], v[2]};
      if (ch.path == GltfChannelPath::Scale) node.s = {v[0], v[1], v[2]};
      if (ch.path == GltfChannelPath::Rotation) node.r = Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
    }
  }
  // Parents before children: walk each root's tree.
  pose.world.assign(n, Eigen::Matrix4d::Identity());
  std::vector<int> stack;
  for (std::size_t i = 0; i < n; ++i)
    if (character.nodes[i].parent < 0) stack.push_back(static_cast<int>(i));
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const cage::GltfNode& node = character.nodes[static_cast<std::size_t>(i)];
    const Eigen::Matrix4d local = localMatrix(node, trs[static_cast<std::size_t>(i)]);
    pose.world[static_cast<std::size_t>(i)] =
        node.parent < 0 ? local : Eigen::Matrix4d(pose.world[static_cast<std::size_t>(node.parent)] * local);
    for (int c : node.children) stack.push_back(c);
  }
  return pose;
}

}  // namespace squashpose::deformer
