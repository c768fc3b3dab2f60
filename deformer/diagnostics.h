#pragma once
// What a compiled rig reports about its layers besides evaluating them: each
// pose space's dimensions and scales, the numbers of each solve, and the
// warnings `squashpose inspect`, the bake and the viewer show. The rules for
// those warnings live here, so every front end shows the same ones.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace squashpose::deformer {

class Rig;

/// What one layer's pose space is, for reports (`squashpose inspect`, the viewer).
struct PoseSpaceInfo {
  std::vector<std::string> dimensionNames;  ///< e.g. "position.y", "direction.y", "speed", "exhale"
  Eigen::VectorXd scales;                   ///< s_d the raw dimension is divided by (1 for None)
};

/// Instances closer than this many σ are reported: φ > 0.995 there, so the two
/// rows of Φ are nearly equal and the solve amplifies their difference.
constexpr double kTooCloseInSigma = 0.1;

/// Numerical facts about one layer's solve. Never silently wrong: the caller
/// looks at these (the CLI prints warnings; the viewer shows them).
struct LayerDiagnostics {
  std::string label;               ///< how messages name the layer: `layers[2] "squash"`
  double sigma = 0.0;              ///< σ used (given, or the suggestion)
  double suggestedSigma = 0.0;     ///< suggestSigma() of the instance poses
  double conditionEstimate = 1.0;  ///< of (Φ + λI), 1-norm estimate; 1 when N <= 1
  Eigen::MatrixXd poseDistances;   ///< N by N distances between enabled instance poses
  /// One line per pair of enabled instances whose poses are closer than
  /// kTooCloseInSigma·σ, naming both and their frames (not prefixed with the label).
  std::vector<std::string> tooClose;
  /// One line each, prefixed with the label: the pose space's (a constant
  /// dimension, …), then the solve's (ill-conditioned, σ far from the suggestion).
  std::vector<std::string> warnings;
  /// Range of the layer's weights α over every frame of the shot: as used
  /// (after the layer's weight mode) and as solved (what the exact mode uses).
  /// All 0 without enabled instances.
  double weightMin = 0.0;
  double weightMax = 0.0;
  double exactWeightMin = 0.0;
  double exactWeightMax = 0.0;
};

/// The tooClose lines for instances named `names` at `frames` with the given
/// pose distances (N by N) and σ.
std::vector<std::string> tooCloseWarnings(const std::vector<std::string>& names,
                                          const std::vector<int>& frames,
                                          const Eigen::MatrixXd& distances, double sigma);

/// Per layer of `scene` (enabled or not), one line per instance whose frame is
/// outside the shot: it has no pose there. Rig::compile refuses such an
/// instance when it and its layer are enabled; the line says so.
std::vector<std::vector<std::string>> outOfShotWarnings(const scene::Scene& scene);

/// Disables every instance outside the shot, so the rest of `scene` compiles
/// (as `squashpose inspect` does, after reporting them).
void disableOutOfShotInstances(scene::Scene& scene);

/// Every warning about `scene` compiled into `rig`, as one flat list, each line
/// naming its layer: per layer, instances outside the shot, instances too
/// close, then LayerDiagnostics::warnings. For the bake and the viewer.
std::vector<std::string> shotWarnings(const scene::Scene& scene, const Rig& rig);

}  // namespace squashpose::deformer
