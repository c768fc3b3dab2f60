#pragma once
// Internal to the GLB exporter: the parts emitGlb (export_glb.cpp) puts
// together, in the order their accessors are laid out in the file: the mesh
// with its morph targets, the animation, the node and scene. Each part is in
// a file of its own: export_glb_targets.cpp, export_glb_mesh.cpp,
// export_glb_animation.cpp, export_glb_nodes.cpp.
#include <tiny_gltf.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "bake/export_glb.h"
#include "bake/export_glb_stream.h"
#include "deformer/instance_index.h"

namespace squashpose::bake::detail {

// ---- Targets (export_glb_targets.cpp)

/// An instance that becomes a morph target: one whose delta on the cage is not
/// all zero. A null instance (or a sculpt equal to its base) would be a target
/// whose deltas are all zero, which an importer shows as a shape key that does
/// nothing; its weight moves nothing.
struct MorphInstance {
  int layer = 0;
  deformer::EnabledInstanceIndex instance;
};
/// The morph instances, layer by layer in instance order.
std::vector<MorphInstance> morphInstances(const deformer::Rig& rig);

/// One morph target: the cage it refines (an instance's; a glTF character's
/// own morph target when sourceTarget >= 0; else a frame's base cage) and its
/// name in the file.
struct TargetJob {
  std::string name;
  int layer = -1;
  deformer::EnabledInstanceIndex instance;
  int frame = 0;
  int sourceTarget = -1;
};
/// Every target: a glTF character's own morph targets (options.character),
/// the morph instances layer by layer, then the frames when
/// options.perVertexFrames; names made unique with ".2", ".3", ...
std::vector<TargetJob> targetJobs(const deformer::Rig& rig, const deformer::ShotSamples& samples,
                                  const GlbOptions& options);

/// Unit normals (the validator requires unit NORMAL); a degenerate one, which
/// a valid cage does not produce, points up.
void normaliseRows(cage::Points3f& normals);

/// The targets' bytes, made when the file is written: each target refined
/// into one reused buffer as position and normal deltas from the base. Target
/// normal deltas are between unit normals, so base + delta is the target's own
/// unit normal at weight 1. A target's bytes depend only on the target.
class MorphTargets {
 public:
  /// The references must outlive the write; `character` (may be null) has
  /// the displacements of the jobs' source targets.
  MorphTargets(const deformer::Rig& rig, std::vector<TargetJob> jobs, const cage::Points3d& rest,
               const cage::Points3f& basePositions, const cage::Points3f& baseNormals,
               std::function<void(int, int)> progress, const cage::GltfCharacter* character = nullptr);

  const std::vector<TargetJob>& jobs() const { return jobs_; }
  int count() const { return static_cast<int>(jobs_.size()); }

  /// Refines target `j`, gives its POSITION bounds to `positionAccessor` and
  /// sends its position then normal deltas; reports progress.
  void produce(std::size_t j, GlbBinary& bin, int positionAccessor, const ByteSink& out);

 private:
  const deformer::Rig& rig_;
  std::vector<TargetJob> jobs_;
  const cage::Points3d& rest_;
  const cage::Points3f& basePositions_;
  const cage::Points3f& baseNormals_;
  std::function<void(int, int)> progress_;
  const cage::GltfCharacter* character_;
  cage::Points3d cage_;
  cage::Points3f positions_, normals_;
  int produced_ = 0;
};

// ---- Mesh (export_glb_mesh.cpp)

/// The mesh named `name`: the refined rest cage (`basePositions`,
/// `baseNormals`, rows of `refiner`'s output) as `triangleCount` triangles,
/// and one morph target per job of `targets`, whose bytes `targets` makes when
/// the file is written. The arrays must outlive the write.
tinygltf::Mesh glbMesh(GlbBinary& bin, const subdiv::Refiner& refiner, const cage::Points3f& basePositions,
                       const cage::Points3f& baseNormals, int triangleCount, MorphTargets& targets,
                       const std::string& name);

// ---- Animation (export_glb_animation.cpp)

/// The animation's values at every baked frame: time, node TRS (rotation
/// x, y, z, w, on the shortest path from the previous frame) and the morph
/// weights, targetCount per frame.
struct FrameTracks {
  int targetCount = 0;
  std::vector<float> times, translations, rotations, scales, weights;
};
/// The weights are α of each morph instance, then, when `frameTargetsFrom` >= 0,
/// the one-hot frame targets from that column.
FrameTracks frameTracks(const deformer::ShotSamples& samples, const std::vector<MorphInstance>& morphed,
                        int targetCount, int frameTargetsFrom);
/// The animation "bake" of node 0, LINEAR: translation, rotation, scale and,
/// with targets, weights. The tracks must outlive the write.
tinygltf::Animation glbAnimation(GlbBinary& bin, const FrameTracks& tracks);
/// The frames' times as an animation input (with its min and max).
int glbTimes(GlbBinary& bin, const std::vector<float>& times);
/// One LINEAR channel of `node`'s `path` ("translation", "rotation", "scale",
/// "weights") over the input `times`, `components` floats per key (1: weights).
/// The values must outlive the write.
void addLinearChannel(GlbBinary& bin, tinygltf::Animation& animation, int times, const std::vector<float>& values,
                      int components, int node, const char* path);
/// The tracks' translation, rotation and scale as `node`'s channels.
void addNodeTracks(GlbBinary& bin, tinygltf::Animation& animation, int times, const FrameTracks& tracks, int node);

// ---- Node and scene (export_glb_nodes.cpp)

/// {"squashpose": {fps, shotFirstFrame, firstFrame, lastFrame, level, limit,
/// instanceTargets, frameTargets}} (export_glb.h).
tinygltf::Value sceneExtras(const deformer::Rig& rig, const deformer::ShotSamples& samples, int instanceTargets,
                            int frameTargets);

/// Puts `mesh`, its one node and `animation` into `model`, with the scene of
/// that node carrying `extras`. The node and the mesh's default weights
/// show the first baked frame to viewers that do not play the animation.
void addNodeAndScene(tinygltf::Model& model, tinygltf::Mesh mesh, tinygltf::Animation animation,
                     const FrameTracks& tracks, tinygltf::Value extras, const std::string& name);

// ---- A glTF character's rig (export_glb_skin.cpp, export_glb_rig.cpp)

/// The refined mesh's skin: the character's per-joint weights refined as the
/// positions are (a linear map of the cage, so partition of unity and
/// non-negativity carry over), each refined vertex's non-zero weights in
/// decreasing order in `sets` JOINTS_n/WEIGHTS_n sets of four, unused slots
/// joint 0 at weight 0 (the validator warns of another joint at weight 0).
struct RefinedSkin {
  int sets = 0;
  std::vector<std::vector<std::uint16_t>> joints;  ///< per set, 4 per refined vertex
  std::vector<std::vector<float>> weights;         ///< per set, 4 per refined vertex, summing to 1
};
RefinedSkin refineSkin(const subdiv::Refiner& refiner, const cage::GltfCharacter& character);
/// Sets of four a refined vertex may need at most: the bound planGlb uses.
int maxSkinSets(const cage::GltfCharacter& character);

/// The per-frame values a rigged GLB animates, made before the write and held
/// through it: the clip's channels resampled at every baked frame, the mesh
/// weights (the character's own, then α).
struct RigTracks {
  struct Channel {
    int node = 0;  ///< a character node
    const char* path = "translation";
    int components = 3;
    std::vector<float> values;
  };
  std::vector<Channel> channels;
  std::vector<float> weights;       ///< per frame: the character's targets, then the instances
  std::vector<float> inverseBinds;  ///< the skin's, 16 per joint
};
RigTracks rigTracks(const cage::GltfCharacter& character, int clip, const deformer::ShotSamples& samples,
                    const FrameTracks& tracks);

/// Nodes, skin, the mesh's node and the scene of a rigged GLB: node 0 the
/// shot's object transform M(t) over the character's node tree; the mesh on
/// a root node of its own with the skin (a skinned mesh ignores its node),
/// else on the character's mesh node; the animation named after the clip.
void addRiggedNodesAndScene(tinygltf::Model& model, GlbBinary& bin, tinygltf::Mesh mesh, const RefinedSkin& skin,
                            const cage::GltfCharacter& character, const std::string& clipName,
                            const FrameTracks& tracks, const RigTracks& rig, tinygltf::Value extras,
                            const std::string& name);

}  // namespace squashpose::bake::detail
