#include "bake/export_glb.h"

#include <tiny_gltf.h>

#include <cmath>
#include <sstream>
#include <string_view>

#include "bake/export_glb_parts.h"
#include "bake/export_glb_stream.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "base/version.h"

namespace squashpose::bake {

namespace {

constexpr std::uint64_t kGlbLimit = 0xFFFFFFFFull;

}  // namespace

void decomposeTrs(const Eigen::Affine3d& m, Eigen::Vector3d& translation, Eigen::Quaterniond& rotation,
                  Eigen::Vector3d& scale) {
  translation = m.translation();
  Eigen::Matrix3d linear = m.linear();
  for (int c = 0; c < 3; ++c) scale[c] = linear.col(c).norm();
  if (linear.determinant() < 0) scale.x() = -scale.x();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (std::abs(scale.x()) > 1e-300 && std::abs(scale.y()) > 1e-300 && std::abs(scale.z()) > 1e-300)
    r = linear * scale.cwiseInverse().asDiagonal();
  rotation = Eigen::Quaterniond(r).normalized();
}

GlbPlan planGlb(const deformer::Rig& rig, scene::FrameRange frames, bool perVertexFrames,
                const cage::GltfCharacter* character) {
  const subdiv::Refiner& refiner = rig.refiner();
  GlbPlan plan;
  plan.vertexCount = refiner.outputVertexCount();
  const int n = refiner.outputVerticesPerFace();
  plan.triangleCount = static_cast<int>(refiner.outputFaceIndices().size() / n) * (n - 2);
  plan.instanceTargets = static_cast<int>(detail::morphInstances(rig).size());
  plan.frameTargets = perVertexFrames ? frames.count() : 0;
  plan.characterTargets = character ? static_cast<int>(character->morphTargets.size()) : 0;
  const std::uint64_t v = plan.vertexCount;
  const std::uint64_t targets = plan.instanceTargets + plan.frameTargets + plan.characterTargets;
  const std::uint64_t frameCount = frames.count();
  plan.bytes = v * 24 * (1 + targets)                        // positions + normals, base and targets
               + std::uint64_t(plan.triangleCount) * 12      // indices
               + frameCount * 4 * (1 + 3 + 4 + 3 + targets)  // times, TRS, weights
               + 4096 + targets * 512;                       // JSON
  if (character) {
    // JOINTS (8 bytes) and WEIGHTS (16) per set of four, at most every joint;
    // the skin's matrices; each clip channel at every frame, its JSON.
    std::uint64_t channels = 0;
    for (const cage::GltfClip& clip : character->clips)
      channels = std::max<std::uint64_t>(channels, clip.channels.size());
    plan.bytes += v * 24 * static_cast<std::uint64_t>(detail::maxSkinSets(*character)) +
                  character->jointNodes.size() * 64 + channels * (frameCount * 16 + 512) +
                  character->nodes.size() * 256;
  }
  if (plan.bytes > kGlbLimit) {
    std::ostringstream message;
    message << "GLB of " << plan.vertexCount << " vertices with " << targets << " morph targets would be "
            << (plan.bytes >> 20) << " MiB, over glTF's 4 GiB limit: lower the level, bake fewer frames"
            << (perVertexFrames ? " (a per-vertex animated cage costs one target per frame)" : "")
            << ", or bake the obj format";
    throw InputError(message.str());
  }
  return plan;
}

namespace {

/// The refined rest surface the morph targets are measured from, unit normals.
struct RestSurface {
  cage::Points3f positions, normals;
};

RestSurface refineRest(const subdiv::Refiner& refiner, const cage::Points3d& restCage) {
  RestSurface rest{cage::Points3f(refiner.outputVertexCount(), 3), cage::Points3f(refiner.outputVertexCount(), 3)};
  refiner.evaluate(restCage, rest.positions, rest.normals);
  detail::normaliseRows(rest.normals);
  return rest;
}

/// What every GLB the bake writes says of itself.
void describeAsset(tinygltf::Model& model) {
  model.asset.version = "2.0";
  model.asset.generator = std::string("squashpose ") + kVersion;
}

/// A glTF character's GLB, which keeps its rig (export_glb.h, GlbOptions::character).
void emitRiggedGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options,
                   const detail::GlbOutput& out) {
  const cage::GltfCharacter& character = *options.character;
  const GlbPlan plan = planGlb(rig, samples.frames, false, &character);
  const subdiv::Refiner& refiner = rig.refiner();
  const RestSurface rest = refineRest(refiner, *options.restCage);
  detail::MorphTargets targets(rig, detail::targetJobs(rig, samples, options), *options.restCage, rest.positions,
                               rest.normals, options.progress, &character);
  const detail::RefinedSkin skin = detail::refineSkin(refiner, character);

  tinygltf::Model model;
  describeAsset(model);
  detail::GlbBinary bin(model);
  tinygltf::Mesh mesh =
      detail::glbMesh(bin, refiner, rest.positions, rest.normals, plan.triangleCount, targets, options.name);
  const std::vector<detail::MorphInstance> morphed = detail::morphInstances(rig);
  const detail::FrameTracks tracks = detail::frameTracks(samples, morphed, static_cast<int>(morphed.size()), -1);
  const detail::RigTracks rigTracks = detail::rigTracks(character, options.clip, samples, tracks);
  tinygltf::Value extras = detail::sceneExtras(rig, samples, plan.instanceTargets, 0);
  const std::string clipName = options.clip >= 0 ? cage::gltfClipLabel(character, options.clip) : "rest";
  detail::addRiggedNodesAndScene(model, bin, std::move(mesh), skin, character, clipName, tracks, rigTracks,
                                 std::move(extras), options.name);
  detail::writeGlb(bin, out);
}

// The GLB's bytes, in order, to `out`: the mesh and its targets, the
// animation, the node and scene (export_glb_parts.h). Every array the binary
// chunk is made of is held here until the end, so the chunk is never copied whole.
void emitGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options,
             const detail::GlbOutput& out) {
  if (!options.restCage) throw InputError("GLB export: no rest cage given");
  if (options.character) return emitRiggedGlb(rig, samples, options, out);
  const GlbPlan plan = planGlb(rig, samples.frames, options.perVertexFrames);
  const subdiv::Refiner& refiner = rig.refiner();
  const RestSurface rest = refineRest(refiner, *options.restCage);
  detail::MorphTargets targets(rig, detail::targetJobs(rig, samples, options), *options.restCage, rest.positions,
                               rest.normals, options.progress);

  tinygltf::Model model;
  describeAsset(model);
  detail::GlbBinary bin(model);
  tinygltf::Mesh mesh =
      detail::glbMesh(bin, refiner, rest.positions, rest.normals, plan.triangleCount, targets, options.name);
  const detail::FrameTracks tracks = detail::frameTracks(samples, detail::morphInstances(rig), targets.count(),
                                                         options.perVertexFrames ? plan.instanceTargets : -1);
  detail::addNodeAndScene(model, std::move(mesh), detail::glbAnimation(bin, tracks), tracks,
                          detail::sceneExtras(rig, samples, plan.instanceTargets, plan.frameTargets), options.name);
  detail::writeGlb(bin, out);
}

}  // namespace

std::string exportGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options) {
  std::string bytes;
  const detail::GlbOutput out{
      [&](std::string_view piece) { bytes += piece; },
      [&](std::uint64_t at, std::string_view piece) { bytes.replace(at, piece.size(), piece); }};
  emitGlb(rig, samples, options, out);
  return bytes;
}

std::uint64_t writeGlbFile(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options,
                           const std::string& path) {
  AtomicFile file(path);
  const detail::GlbOutput out{[&](std::string_view piece) { file.write(piece); },
                              [&](std::uint64_t at, std::string_view piece) { file.writeAt(at, piece); }};
  emitGlb(rig, samples, options, out);
  file.commit();
  return file.bytesWritten();
}

}  // namespace squashpose::bake
