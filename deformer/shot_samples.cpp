#include "deformer/shot_samples.h"

#include "scene/frame_range.h"

namespace squashpose::deformer {

ShotSamples sampleShot(const Rig& rig, scene::FrameRange frames) {
  scene::requireFramesInShot(frames, rig.frames());
  ShotSamples samples;
  samples.frames = frames;
  samples.shot = rig.frames();
  samples.fps = rig.fps();
  const int count = frames.count();
  samples.transforms.reserve(count);
  for (int f = frames.first; f <= frames.last; ++f) samples.transforms.push_back(rig.objectTransform(f));

  for (int l = 0; l < rig.layerCount(); ++l) {
    LayerSamples layer;
    layer.name = rig.layerName(l);
    layer.weights = rig.weightMode(l);
    layer.dimensionNames = rig.poseSpace(l).dimensionNames;
    const int n = rig.instanceCount(l);
    for (const EnabledInstanceIndex i : rig.enabledInstances(l)) {
      layer.instanceNames.push_back(rig.instanceName(l, i));
      layer.instanceFrames.push_back(rig.instanceFrame(l, i));
    }
    const int dims = static_cast<int>(layer.dimensionNames.size());
    layer.raw.resize(count, dims);
    layer.normalised.resize(count, dims);
    layer.alphas.resize(count, n);
    Eigen::VectorXd alpha(n);
    for (int k = 0; k < count; ++k) {
      const int f = frames.first + k;
      // A layer without features has empty rows (Eigen's row() of a
      // zero-column matrix would offset a null pointer).
      if (dims > 0) {
        layer.raw.row(k) = rig.rawPose(l, f).transpose();
        layer.normalised.row(k) = rig.normalisedPose(l, f).transpose();
      }
      if (n > 0) {
        rig.alphas(l, f, alpha);
        layer.alphas.row(k) = alpha.transpose();
      }
    }
    samples.layers.push_back(std::move(layer));
  }
  return samples;
}

}  // namespace squashpose::deformer
