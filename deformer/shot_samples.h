#pragma once
// The per-frame scalars every exporter reads — object transform, and for each
// layer the raw and normalised pose and the instance weights α — sampled once
// from a Rig over a frame range. Pose features always come from the whole
// shot (the Rig computes them so), so a sub-range holds exactly the rows the
// whole range holds for those frames.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "deformer/rig.h"

namespace squashpose::deformer {

using cage::Points3d;

struct LayerSamples {
  std::string name;                                      ///< Rig::layerName
  scene::WeightMode weights = scene::WeightMode::Exact;  ///< the mode `alphas` are under
  std::vector<std::string> dimensionNames;               ///< from Rig::poseSpace
  std::vector<std::string> instanceNames;                ///< enabled instances, Rig order
  std::vector<int> instanceFrames;                       ///< frame each instance was sculpted at
  Eigen::MatrixXd raw;                                   ///< #frames by #dimensions, scene units per second
  Eigen::MatrixXd normalised;                            ///< #frames by #dimensions
  Eigen::MatrixXd alphas;                                ///< #frames by #instances, under the layer's weight mode
};

struct ShotSamples {
  scene::FrameRange frames;  ///< the sampled frames (a sub-range of the shot)
  scene::FrameRange shot;    ///< the whole shot; time 0 is shot.first
  double fps = 24.0;
  std::vector<Eigen::Affine3d> transforms;  ///< #frames, M(frame)
  std::vector<LayerSamples> layers;         ///< Rig::layerCount()

  int frameCount() const { return frames.count(); }
  /// Seconds since the shot's first frame.
  double time(int frame) const { return (frame - shot.first) / fps; }
};

/// Samples `frames` of every layer of the rig, disabled ones included (no
/// instances, so no α columns). `frames` must lie inside rig.frames(), else
/// InputError (scene::requireFramesInShot).
ShotSamples sampleShot(const Rig& rig, scene::FrameRange frames);

}  // namespace squashpose::deformer
