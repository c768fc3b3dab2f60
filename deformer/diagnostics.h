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

/// Exact weights further than this outside [0, 1] are reported: a hundredth of
/// a sculpt, applied inverted or beyond itself, is rounding; more is a shape the
/// artist did not make.
constexpr double kWeightSlack = 0.01;

/// A layer whose sculpted instances' weights (after its weight mode, as
/// magnitudes) add up to this at a frame acts there strongly: at least half a
/// sculpt is on the cage.
constexpr double kActsStrongly = 0.5;

/// A run of frames, first..last inclusive, and the frame in it where the
/// weight it is about is farthest from 0 (or from [0, 1], for an overshoot).
struct FrameSpan {
  int first = 0;
  int last = 0;
  int peakFrame = 0;
  double peakWeight = 0.0;
  std::string instance;  ///< the instance whose weight peaks there (overshoots only)
};

/// Where one sculpted instance comes back by itself: the runs of frames where
/// the layer acts strongly and this instance has the largest weight, except the
/// run around its own frame; a span's peak weight is the sculpts' summed
/// weight there. What the artist checks first when the effect shows where it
/// should not (a squash in mid-air); a null instance at a span's peak frame
/// stops it there.
struct Recurrence {
  int sceneIndex = 0;  ///< into the layer's instances
  std::string name;
  int frame = 0;  ///< its own frame
  std::vector<FrameSpan> spans;
};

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
  /// Per sculpted (non-null) instance that comes back anywhere, in scene order.
  std::vector<Recurrence> recurrences;
  /// The runs of frames where some exact weight leaves [-kWeightSlack, 1 + kWeightSlack].
  std::vector<FrameSpan> overshoots;
};

/// "36..38 (0.75 at 37), 55": spans as messages list them, at most `limit`
/// then "and N more".
std::string describeSpans(const std::vector<FrameSpan>& spans, std::size_t limit = 6);

/// The warning a layer whose exact weights overshoot deserves (empty when they
/// do not), naming the frames; `mode` says whether the layer uses them as they are.
std::string overshootWarning(const LayerDiagnostics& d, scene::WeightMode mode);

/// One line per recurrence: `"squash" (frame 13) comes back at 36..38 (0.75 at 37)`,
/// at most kMaxListedProblems, then a count.
std::vector<std::string> recurrenceLines(const LayerDiagnostics& d);

/// The tooClose lines for instances named `names` at `frames` with the given
/// pose distances (N by N) and σ.
std::vector<std::string> tooCloseWarnings(const std::vector<std::string>& names, const std::vector<int>& frames,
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
