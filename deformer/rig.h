#pragma once
// Rig: the immutable evaluation data compiled from a Scene — refiner tables,
// per-frame pose features of every layer, per-layer RBF coefficients, lattice
// weights. compile() runs once (and recompileLayer() after an edit); evaluate()
// runs per frame, is const, and allocates nothing: scratch lives in a Workspace
// owned by the caller, so several threads can evaluate one Rig at once.
//
// Frames outside the shot (docs/design.md, "Frames outside the shot"): every
// per-frame query below takes any frame and holds the shot's ends — a frame
// before frames().first is evaluated as frames().first, one after
// frames().last as frames().last — because these calls run per frame and do
// not throw. Entry points that take a range from a user (bake, sampleShot,
// the limit tables) refuse one outside the shot (scene::requireFramesInShot).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "subdiv/refiner.h"
#include "deformer/diagnostics.h"
#include "deformer/instance_index.h"
#include "deformer/lattice.h"
#include "deformer/pose_features.h"
#include "deformer/skinning.h"
#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

using cage::Points3f;

struct RigOptions {
  bool buildRefiner = true;   ///< false: cage-only rig (pose, α, cage positions); default true
  std::optional<int> level;   ///< overrides scene.output.level; default: the scene's
  std::optional<bool> limit;  ///< overrides scene.output.limit; default: the scene's
  bool triangulate = false;   ///< refiner output as triangles (GLB needs them); default false
};

class Rig {
 public:
  /// Compiles the whole scene. Throws InputError for bad data (bad σ or λ, a
  /// sculpt of the wrong size, coincident instance poses — naming both
  /// instances and frames and what to do).
  static Rig compile(const scene::Scene& scene, const RigOptions& options = {});

  /// After an edit of layer `layerIndex` (instances added/removed/re-sculpted,
  /// σ, λ, pose space, carrier): redoes only that layer's pose features, N×N
  /// solve and instance deltas; the lattice weights only if the lattice spec
  /// changed. The refiner and the other layers are untouched. The scene's cage,
  /// animation and number of layers must be those compiled (otherwise compile
  /// again; a mismatch in frames, vertex count or layer count is an InputError).
  /// Same errors as compile(); on an error the rig is unchanged.
  void recompileLayer(const scene::Scene& scene, int layerIndex);

  /// The same, when the caller knows which instances' shapes were edited in
  /// place: `editedInstances` are their places in scene.layers[layerIndex].instances.
  /// Every other instance keeps its compiled delta when its name, frame, kind and
  /// shape size are unchanged (instances added, removed, reordered, moved in time
  /// or disabled are detected without being listed), which makes an edit of one
  /// instance cost one delta instead of N. An unlisted in-place shape edit is
  /// not seen: list it, or call the overload above.
  void recompileLayer(const scene::Scene& scene, int layerIndex, std::span<const SceneInstanceIndex> editedInstances);

  Rig(Rig&&) noexcept;
  Rig& operator=(Rig&&) noexcept;
  ~Rig();

  scene::FrameRange frames() const;
  double fps() const;
  int cageVertexCount() const;
  int layerCount() const;
  /// The layer's enabled instances, in scene order: what α has rows for and
  /// the instance queries below take (deformer/instance_index.h).
  int instanceCount(int layer) const;
  EnabledInstances enabledInstances(int layer) const { return EnabledInstances(instanceCount(layer)); }
  const std::string& instanceName(int layer, EnabledInstanceIndex i) const;
  int instanceFrame(int layer, EnabledInstanceIndex i) const;
  /// Where the enabled instance `i` is in scene.layers[layer].instances.
  SceneInstanceIndex instanceSceneIndex(int layer, EnabledInstanceIndex i) const;
  const PoseSpaceInfo& poseSpace(int layer) const;
  const LayerDiagnostics& diagnostics(int layer) const;
  scene::WeightMode weightMode(int layer) const;  ///< as compiled from the scene layer

  /// Pose of `layer` at `frame` (held at the shot's ends), raw (scene units per
  /// second) and normalised (divided by the scales). Dimension count by 1.
  Eigen::VectorXd rawPose(int layer, int frame) const;
  Eigen::VectorXd normalisedPose(int layer, int frame) const;

  /// The layer's weights at `frame`: the coefficient form (Φ+λI)⁻¹ φ(p(frame)),
  /// then the layer's weight mode (exact, clamped, normalised) — the weights the
  /// deformed cage uses. out must have instanceCount(layer) rows (row i: EnabledInstanceIndex(i)).
  void alphas(int layer, int frame, Eigen::Ref<Eigen::VectorXd> out) const;

  /// Object transform M(frame) (identity without transform animation).
  Eigen::Affine3d objectTransform(int frame) const;
  /// Object-local base cage at frame: rest cage, or the per-vertex animation frame.
  const Points3d& baseCage(int frame) const;
  /// Instance i of layer's delta on the cage vertices (lattice deltas mapped
  /// through the lattice weights), object-local, #V by 3. For exporters. With
  /// per-vertex animation a lattice delta is mapped through the weights of the
  /// rest cage and added to every frame's base alike (the lattice is built
  /// around the rest cage and moves with the object transform).
  const Points3d& instanceCageDelta(int layer, EnabledInstanceIndex i) const;
  /// The layer's lattice (rest points, weights), or nullptr for a cage layer.
  const Lattice* lattice(int layer) const;

  /// Only when compiled with buildRefiner.
  const subdiv::Refiner& refiner() const;

  bool hasRefiner() const;

  /// Per-caller scratch for the per-frame path. A workspace made before a
  /// recompileLayer() that changed the layer's instance count still works; its
  /// next use resizes it once (the only allocation on the per-frame path).
  /// (Complete here, with opaque contents, so that callers can own and destroy it.)
  class Workspace {
   public:
    ~Workspace();
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;

   private:
    friend class Rig;
    Workspace();
    struct Scratch;
    std::unique_ptr<Scratch> scratch_;
  };
  std::unique_ptr<Workspace> makeWorkspace() const;

  /// World-space deformed cage M(t)·(base(t) + Σ_layers Σ_i α_i d_i). out: #V by 3.
  /// A frame outside the shot is held at its nearer end. Allocation-free.
  void evaluateCage(int frame, Workspace& ws, Eigen::Ref<Points3d> worldCage) const;
  /// Deformed cage, then refined/limit positions and normals (refiner().outputVertexCount() by 3).
  /// Allocation-free.
  void evaluate(int frame, Workspace& ws, Eigen::Ref<Points3f> positions, Eigen::Ref<Points3f> normals) const;

  // ----------------------------------------------------------- for editors
  // What an authoring tool (the viewer) needs to show a shot and sculpt one
  // layer without evaluating anything itself. Shapes are object-local unless
  // said; "carrier" is the layer's lattice points, or the cage vertices.

  const std::string& layerName(int layer) const;  ///< the scene layer's name
  bool layerEnabled(int layer) const;             ///< a disabled layer adds nothing
  const Points3d& restCage() const;               ///< #V by 3
  /// True when base(t) is the shot's per-vertex frame, not the rest cage
  /// (per-vertex files, or a glTF source's skinned cages).
  bool hasPerVertexAnimation() const;
  /// True for a glTF shot: its cage layers' deltas (instanceCageDelta,
  /// instanceCarrierDelta, carrierDeltaOf, an edit's carrierDelta) are in bind
  /// space, and a frame adds vertex v's delta through bindMaps(frame) row v.
  /// Lattice layers stay in object space (added to the skinned cage as they are).
  bool hasBindSpace() const;
  /// Per vertex, the linear part of its blended skinning matrix at `frame`
  /// (row-major 3×3 per row; skinning.h). Only with hasBindSpace().
  const LinearMaps& bindMaps(int frame) const;
  /// The layer's carrier degrees of freedom: its lattice points, or #V.
  /// A disabled lattice layer has its lattice too (when its spec builds), so
  /// that it can be sculpted before it is switched on.
  int carrierPointCount(int layer) const;
  /// The carrier's undeformed points at `frame`: the rest lattice, or
  /// base(frame). carrierPointCount(layer) by 3. A sculpt is these plus a delta.
  const Points3d& carrierOriginal(int layer, int frame) const;
  /// Instance i's delta on the carrier (zero for a null), carrierPointCount by 3.
  const Points3d& instanceCarrierDelta(int layer, EnabledInstanceIndex i) const;
  /// The carrier delta a scene instance of `layer` stands for, by compile()'s
  /// rule (its deltas; a sculpt minus carrierOriginal at its frame; zero for a
  /// null) — also for an instance compile() leaves out (a disabled one).
  /// carrierPointCount by 3; the instance's shape must have that many rows.
  Points3d carrierDeltaOf(int layer, const scene::PoseInstance& instance) const;
  /// Σ_i α_i(frame) d_i of one layer on its carrier: what the layer gives at
  /// `frame` (zero for a disabled layer). out: carrierPointCount by 3. Allocation-free.
  void layerCarrierDelta(int layer, int frame, Workspace& ws, Eigen::Ref<Points3d> out) const;
  /// World-space tracker of the layer at every frame of the shot (#frames by 3):
  /// the point its pose features are measured on. Empty for a disabled layer
  /// whose tracker names vertices the cage does not have.
  const Trajectory& trackerPath(int layer) const;
  /// ‖p(frameA) − p(frameB)‖ in the layer's normalised pose space (what φ sees).
  double poseDistance(int layer, int frameA, int frameB) const;

  /// An edit in progress on one layer, for evaluateEditedCage().
  struct LayerEdit {
    int layer = 0;  ///< the layer whose Σ_i α_i d_i is replaced
    /// carrierPointCount(layer) by 3, object-local; a lattice delta goes
    /// through the layer's lattice weights. Must stay alive during the call.
    const Points3d* carrierDelta = nullptr;
    bool otherLayers = true;  ///< false: only this delta is added (a lone sculpt)
  };
  /// evaluateCage() with edit.layer's Σ_i α_i d_i replaced by edit.carrierDelta
  /// (nothing, if that layer is disabled). With otherLayers, bit for bit the
  /// evaluateCage() of a rig whose edit.layer holds the one Delta instance
  /// carrierDelta at `frame` (its α is exactly 1 there). out: #V by 3. Allocation-free.
  void evaluateEditedCage(int frame, const LayerEdit& edit, Workspace& ws, Eigen::Ref<Points3d> worldCage) const;
  /// M(frame)·base(frame): the cage without any layer's deformation. #V by 3.
  void evaluateUndeformedCage(int frame, Eigen::Ref<Points3d> worldCage) const;
  /// M(frame) applied to object-local points (#P by 3 each), e.g. lattice points.
  void placeInWorld(int frame, Eigen::Ref<const Points3d> local, Eigen::Ref<Points3d> world) const;

 private:
  Rig();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squashpose::deformer
