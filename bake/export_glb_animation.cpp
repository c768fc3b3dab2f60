// The GLB's animation: node TRS and morph weights sampled at every baked frame.
#include "bake/export_glb_parts.h"

namespace squashpose::bake::detail {

FrameTracks frameTracks(const deformer::ShotSamples& samples, const std::vector<MorphInstance>& morphed,
                        int targetCount, int frameTargetsFrom) {
  const int frameCount = samples.frameCount();
  FrameTracks tracks;
  tracks.targetCount = targetCount;
  tracks.times.resize(frameCount);
  tracks.translations.resize(3 * frameCount);
  tracks.rotations.resize(4 * frameCount);
  tracks.scales.resize(3 * frameCount);
  tracks.weights.assign(std::size_t(frameCount) * targetCount, 0.0f);
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int k = 0; k < frameCount; ++k) {
    const int frame = samples.frames.first + k;
    tracks.times[k] = static_cast<float>(samples.time(frame));
    Eigen::Vector3d t, s;
    Eigen::Quaterniond q;
    decomposeTrs(samples.transforms[k], t, q, s);
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();  // shortest path for the slerp
    previous = q;
    for (int c = 0; c < 3; ++c) {
      tracks.translations[3 * k + c] = static_cast<float>(t[c]);
      tracks.scales[3 * k + c] = static_cast<float>(s[c]);
    }
    Eigen::Vector4f xyzw = q.coeffs().cast<float>();
    xyzw /= xyzw.norm();
    for (int c = 0; c < 4; ++c) tracks.rotations[4 * k + c] = xyzw[c];
    float* row = tracks.weights.data() + std::size_t(k) * targetCount;
    int column = 0;
    for (const MorphInstance& m : morphed)
      row[column++] =
          static_cast<float>(samples.layers[static_cast<std::size_t>(m.layer)].alphas(k, m.instance.value()));
    if (frameTargetsFrom >= 0) row[frameTargetsFrom + k] = 1.0f;
  }
  return tracks;
}

int glbTimes(GlbBinary& bin, const std::vector<float>& times) {
  return bin.addAccessor(times.data(), times.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0,
                         {static_cast<double>(times.front())}, {static_cast<double>(times.back())});
}

void addLinearChannel(GlbBinary& bin, tinygltf::Animation& animation, int times, const std::vector<float>& values,
                      int components, int node, const char* path) {
  const int type = components == 4 ? TINYGLTF_TYPE_VEC4 : components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR;
  tinygltf::AnimationSampler sampler;
  sampler.input = times;
  sampler.output =
      bin.addAccessor(values.data(), values.size() / components, TINYGLTF_COMPONENT_TYPE_FLOAT, type, components, 0);
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

void addNodeTracks(GlbBinary& bin, tinygltf::Animation& animation, int times, const FrameTracks& tracks, int node) {
  addLinearChannel(bin, animation, times, tracks.translations, 3, node, "translation");
  addLinearChannel(bin, animation, times, tracks.rotations, 4, node, "rotation");
  addLinearChannel(bin, animation, times, tracks.scales, 3, node, "scale");
}

tinygltf::Animation glbAnimation(GlbBinary& bin, const FrameTracks& tracks) {
  const int times = glbTimes(bin, tracks.times);
  tinygltf::Animation animation;
  animation.name = "bake";
  addNodeTracks(bin, animation, times, tracks, 0);
  if (tracks.targetCount > 0) addLinearChannel(bin, animation, times, tracks.weights, 1, 0, "weights");
  return animation;
}

}  // namespace squashpose::bake::detail
