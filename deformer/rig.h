#pragma once
// Rig: the immutable evaluation data compiled from a Scene — refiner tables,
// per-frame pose features of every layer, per-layer RBF coefficients, lattice
// weights. compile() runs once (and recompileLayer() after an edit); evaluate()
// runs per frame, is const, and allocates nothing: scratch lives in a Workspace
// owned by the caller, so several threads can evaluate one Rig at once.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cage/refiner.h"
#include "deformer/scene.h"

namespace squashpose::deformer {

using cage::Points3f;

struct RigOptions {
  bool buildRefiner = true;     ///< false: cage-only rig (pose, α, cage positions); default true
  std::optional<int> level;     ///< overrides scene.output.level; default: the scene's
  std::optional<bool> limit;    ///< overrides scene.output.limit; default: the scene's
  bool triangulate = false;     ///< refiner output as triangles (GLB needs them); default false
};

/// What one layer's pose space is, for reports (`squashpose inspect`, the viewer).
struct PoseSpaceInfo {
  std::vector<std::string> dimensionNames;  ///< e.g. "position.y", "direction.y", "speed", "exhale"
  Eigen::VectorXd scales;                   ///< s_d the raw dimension is divided by (1 for None)
};

/// Numerical facts about one layer's solve. Never silently wrong: the caller
/// looks at these (the CLI prints warnings; the viewer shows them).
struct LayerDiagnostics {
  double sigma = 0.0;              ///< σ used (given, or the suggestion)
  double suggestedSigma = 0.0;     ///< suggestSigma() of the instance poses
  double conditionEstimate = 1.0;  ///< of (Φ + λI), 1-norm estimate; 1 when N <= 1
  Eigen::MatrixXd poseDistances;   ///< N by N distances between enabled instance poses
  std::vector<std::string> warnings;  ///< one line each (ill-conditioned, σ far from suggestion, …)
};

class Rig {
 public:
  /// Compiles the whole scene. Throws InputError for bad data (bad σ or λ, a
  /// sculpt of the wrong size, coincident instance poses — naming both
  /// instances and frames and what to do).
  static Rig compile(const Scene& scene, const RigOptions& options = {});

  /// After an edit of layer `layerIndex` (instances added/removed/re-sculpted,
  /// σ, λ, pose space): redoes only that layer's pose features and N×N solve.
  /// The refiner and the other layers are untouched. Same errors as compile().
  void recompileLayer(const Scene& scene, int layerIndex);

  Rig(Rig&&) noexcept;
  Rig& operator=(Rig&&) noexcept;
  ~Rig();

  FrameRange frames() const;
  double fps() const;
  int cageVertexCount() const;
  int layerCount() const;
  int instanceCount(int layer) const;              ///< enabled instances, in scene order
  const std::string& instanceName(int layer, int i) const;
  int instanceFrame(int layer, int i) const;
  const PoseSpaceInfo& poseSpace(int layer) const;
  const LayerDiagnostics& diagnostics(int layer) const;

  /// Pose of `layer` at `frame` (any frame of the shot), raw (scene units per
  /// second) and normalised (divided by the scales). Dimension count by 1.
  Eigen::VectorXd rawPose(int layer, int frame) const;
  Eigen::VectorXd normalisedPose(int layer, int frame) const;

  /// Coefficient form α(p(frame)) = (Φ+λI)⁻¹ φ(p): out must have instanceCount(layer) rows.
  void alphas(int layer, int frame, Eigen::Ref<Eigen::VectorXd> out) const;

  /// Object transform M(frame) (identity without transform animation).
  Eigen::Affine3d objectTransform(int frame) const;
  /// Object-local base cage at frame: rest cage, or the per-vertex animation frame.
  const Points3d& baseCage(int frame) const;
  /// Instance i of layer's delta on the cage vertices (lattice deltas mapped
  /// through the lattice weights), object-local, #V by 3. For exporters.
  const Points3d& instanceCageDelta(int layer, int i) const;

  /// Only when compiled with buildRefiner.
  const cage::Refiner& refiner() const;

  /// Per-caller scratch for the per-frame path.
  struct Workspace;
  std::unique_ptr<Workspace> makeWorkspace() const;

  /// World-space deformed cage M(t)·(base(t) + Σ_layers Σ_i α_i d_i). out: #V by 3.
  void evaluateCage(int frame, Workspace& ws, Eigen::Ref<Points3d> worldCage) const;
  /// Deformed cage, then refined/limit positions and normals (refiner().outputVertexCount() by 3).
  void evaluate(int frame, Workspace& ws, Eigen::Ref<Points3f> positions,
                Eigen::Ref<Points3f> normals) const;

 private:
  Rig();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squashpose::deformer
