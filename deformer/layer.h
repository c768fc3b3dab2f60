#pragma once
// One compiled layer: its pose space sampled over the shot, the RBF of its
// enabled instances, and every instance's delta on the cage. Internal to the
// rig (rig.cpp), kept in its own file so the per-layer work — which is what
// recompileLayer redoes — reads in one place.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "deformer/diagnostics.h"
#include "deformer/lattice.h"
#include "deformer/pose_features.h"
#include "deformer/rbf.h"
#include "deformer/skinning.h"
#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

struct CompiledInstance {
  int sceneIndex = 0;  ///< index in Layer::instances
  std::string name;
  int frame = 0;
  scene::InstanceShape kind = scene::InstanceShape::Null;
  Eigen::Index shapeRows = 0;  ///< rows of the scene's shape (for reuse matching)
  /// Shared so that a recompile can keep an unedited instance's deltas without copying.
  std::shared_ptr<const Points3d> carrierDelta;  ///< carrier dofs by 3; null for Null
  std::shared_ptr<const Points3d> cageDelta;     ///< #V by 3; null for Null
  double maxAbs = 0.0;                           ///< largest |component| of cageDelta: bounds what α·delta can add
};

struct CompiledLayer {
  std::string name;
  bool enabled = false;
  scene::CarrierKind carrier = scene::CarrierKind::Cage;
  scene::WeightMode weights = scene::WeightMode::Exact;
  PoseSpaceInfo info;
  PoseTable raw;         ///< frames by D
  PoseTable normalised;  ///< frames by D
  /// The normalised poses of the shot the instances were sculpted on (frames
  /// by D; the same as `normalised` unless they come from another clip).
  PoseTable instancePoses;
  int instanceFirstFrame = 0;               ///< the frame of instancePoses' first row
  std::vector<CompiledInstance> instances;  ///< enabled instances, scene order
  std::vector<int> active;                  ///< instances with a delta (not Null)
  GaussianRbf rbf;
  std::shared_ptr<const Lattice> lattice;  ///< Lattice carrier only
  LayerDiagnostics diagnostics;
};

/// α of `layer` at the shot's frame index `frameIndex`: the RBF's solved
/// weights, then the layer's weight mode. The one place α is computed: the
/// Rig's α, its per-frame cage and the diagnostics' weight ranges all call it.
/// out: instances.size() entries. Allocation-free.
void layerAlphas(const CompiledLayer& layer, Eigen::Index frameIndex, Eigen::Ref<Eigen::VectorXd> out);

/// What a layer compile reads besides the layer itself (fixed at Rig::compile).
struct LayerContext {
  const scene::Animation& animation;               ///< its perVertex holds the shot's base cages
  const Points3d& rest;                            ///< #V by 3
  const std::vector<Eigen::Affine3d>& transforms;  ///< one per frame of the shot
  /// A glTF shot's blended linear maps, one per frame (skinning.h); null
  /// otherwise. With them a cage layer's deltas are in bind space.
  const std::vector<LinearMaps>* bindMaps = nullptr;
  /// When the instances were sculpted on another clip (animation.gltf.scalesClip):
  /// that clip's shot, on which their frames, poses and shapes are read and the
  /// pose scales measured. Null: the instances belong to this shot.
  const LayerContext* sculpted = nullptr;
  const LayerContext& instances() const { return sculpted ? *sculpted : *this; }
};

/// The delta on the carrier's points that `instance` stands for: its deltas; a
/// sculpt minus the carrier's original shape at its frame — the rest lattice
/// (it rides with the object transform) or base(frame) for the cage; zero for
/// a null. `lattice` is the layer's, or nullptr for a cage layer. With
/// `bindMaps` (a glTF shot) a cage layer's sculpt delta is taken into bind
/// space: vertex v's delta through the inverse of its blended linear map at
/// the instance's frame (deltas given as such are bind space already). The
/// maps must be invertible where the delta is not zero (bindSpaceRefusal).
Points3d carrierDeltaOfInstance(const scene::PoseInstance& instance, const Lattice* lattice,
                                const scene::PerVertexAnimation& perVertex, const Points3d& rest,
                                const std::vector<LinearMaps>* bindMaps = nullptr);

/// "" when every vertex a cage sculpt moves has an invertible blended map at
/// the sculpt's frame, else the message naming the vertices that have not.
std::string bindSpaceRefusal(const scene::PoseInstance& instance, const scene::PerVertexAnimation& perVertex,
                             const std::vector<LinearMaps>& bindMaps);

/// Compiles `layer` (the scene's layers[layerIndex]). With `previous` (the same
/// layer compiled before), the lattice is reused if its spec is unchanged, and —
/// only when `edited` is given — every instance not listed in it keeps its deltas
/// when its name, frame, kind and shape size match a previous instance; `edited`
/// lists scene indices of instances whose shapes changed in place. Everything
/// that can throw happens before anything of `previous` is reused, and
/// `previous` is never modified. Throws InputError as Rig::compile documents.
CompiledLayer compileLayer(const scene::Layer& layer, int layerIndex, const LayerContext& ctx,
                           const CompiledLayer* previous, const std::vector<int>* edited);

}  // namespace squashpose::deformer
