#include "bake/export_glb.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

#include "bake/export_glb_stream.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "base/version.h"


namespace squashpose::bake {

namespace {

using tinygltf::Value;

constexpr std::uint64_t kGlbLimit = 0xFFFFFFFFull;

// One morph target: the cage it refines (an instance's, or a frame's base
// cage when layer < 0) and its name in the file.
struct TargetJob {
  std::string name;
  int layer = -1;
  deformer::EnabledInstanceIndex instance;
  int frame = 0;
};

// Per-thread buffers of one target's refinement.
struct TargetScratch {
  cage::Points3d cage;
  cage::Points3f positions, normals;
};

// The refiner's faces as triangle indices, fanned (0,1,2), (0,2,3) — the
// refiner's own split — a block of faces at a time into a small reused
// buffer, so the GLB never holds its indices whole.
void sendTriangles(const cage::Refiner& refiner, const detail::ByteSink& out) {
  constexpr std::size_t kBlockFaces = 4096;
  const std::vector<int>& faces = refiner.outputFaceIndices();
  const std::size_t n = static_cast<std::size_t>(refiner.outputVerticesPerFace());
  std::vector<std::uint32_t> block;
  block.reserve(kBlockFaces * (n - 2) * 3);
  for (std::size_t f = 0; f + n <= faces.size();) {
    block.clear();
    for (std::size_t end = std::min(faces.size() / n * n, f + kBlockFaces * n); f < end; f += n)
      for (std::size_t k = 1; k + 1 < n; ++k) {
        block.push_back(static_cast<std::uint32_t>(faces[f]));
        block.push_back(static_cast<std::uint32_t>(faces[f + k]));
        block.push_back(static_cast<std::uint32_t>(faces[f + k + 1]));
      }
    out({reinterpret_cast<const char*>(block.data()), block.size() * sizeof(std::uint32_t)});
  }
}

// Unit normals for the base mesh (the validator requires unit NORMAL); a
// degenerate one, which a valid cage does not produce, points up.
void normaliseRows(cage::Points3f& normals) {
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const float length = normals.row(v).norm();
    if (length > 1e-20f && std::isfinite(length))
      normals.row(v) /= length;
    else
      normals.row(v) << 0.0f, 1.0f, 0.0f;
  }
}

// The instances that become morph targets, layer by layer in instance order:
// those whose delta on the cage is not all zero. A null instance (or a sculpt
// equal to its base) would be a target whose deltas are all zero, which an
// importer shows as a shape key that does nothing; its weight moves nothing.
struct MorphInstance {
  int layer = 0;
  deformer::EnabledInstanceIndex instance;
};

std::vector<MorphInstance> morphInstances(const deformer::Rig& rig) {
  std::vector<MorphInstance> out;
  for (int l = 0; l < rig.layerCount(); ++l)
    for (const deformer::EnabledInstanceIndex i : rig.enabledInstances(l))
      if (!rig.instanceCageDelta(l, i).isZero(0.0)) out.push_back({l, i});
  return out;
}

// Every target: the morph instances layer by layer, then the frames.
std::vector<TargetJob> targetJobs(const deformer::Rig& rig, const deformer::ShotSamples& samples,
                                  const GlbOptions& options) {
  std::vector<TargetJob> jobs;
  std::set<std::string> used;
  auto uniqueName = [&](std::string name) {
    std::string candidate = name;
    for (int k = 2; used.count(candidate); ++k) candidate = name + "." + std::to_string(k);
    used.insert(candidate);
    return candidate;
  };
  for (const MorphInstance& m : morphInstances(rig))
    jobs.push_back({uniqueName(samples.layers[m.layer].name + "/" + rig.instanceName(m.layer, m.instance)),
                    m.layer, m.instance, 0});
  if (options.perVertexFrames)
    for (int f = samples.frames.first; f <= samples.frames.last; ++f) {
      char label[32];
      std::snprintf(label, sizeof label, "frame %04d", f);
      jobs.push_back({uniqueName(label), -1, {}, f});
    }
  return jobs;
}

// Refines targets into position and normal deltas from the base. Target
// normal deltas are between unit normals, so base + delta is the target's own
// unit normal at weight 1. The result depends only on the target, so it is
// the same each time a target is refined, on any thread.
class TargetRefiner {
 public:
  TargetRefiner(const deformer::Rig& rig, const cage::Points3d& rest, const cage::Points3f& basePositions,
                const cage::Points3f& baseNormals)
      : rig_(rig), rest_(rest), basePositions_(basePositions), baseNormals_(baseNormals) {}

  TargetScratch scratch() const {
    const int n = rig_.refiner().outputVertexCount();
    return {cage::Points3d(rest_.rows(), 3), cage::Points3f(n, 3), cage::Points3f(n, 3)};
  }

  void refine(const TargetJob& job, TargetScratch& s) const {
    if (job.layer >= 0)
      s.cage = rest_ + rig_.instanceCageDelta(job.layer, job.instance);
    else
      s.cage = rig_.baseCage(job.frame);
    rig_.refiner().evaluate(s.cage, s.positions, s.normals);
    normaliseRows(s.normals);
    s.positions -= basePositions_;
    s.normals -= baseNormals_;
  }

 private:
  const deformer::Rig& rig_;
  const cage::Points3d& rest_;
  const cage::Points3f& basePositions_;
  const cage::Points3f& baseNormals_;
};

// A target's POSITION bounds (the glTF validator requires them).
struct Bounds {
  std::vector<double> lo, hi;
};

Bounds boundsOf(const cage::Points3f& rows) {
  Bounds b{std::vector<double>(3, 0.0), std::vector<double>(3, 0.0)};
  if (rows.rows() > 0)
    for (int c = 0; c < 3; ++c) {
      b.lo[c] = static_cast<double>(rows.col(c).minCoeff());
      b.hi[c] = static_cast<double>(rows.col(c).maxCoeff());
    }
  return b;
}

std::string_view bytesOf(const cage::Points3f& rows) {
  return {reinterpret_cast<const char*>(rows.data()), static_cast<std::size_t>(rows.size()) * sizeof(float)};
}

Value extrasObject(const deformer::Rig& rig, const deformer::ShotSamples& samples, int instanceTargets,
                   int frameTargets) {
  const cage::RefinerOptions& refinerOptions = rig.refiner().options();
  Value::Object info;
  info["fps"] = Value(samples.fps);
  info["shotFirstFrame"] = Value(samples.shot.first);
  info["firstFrame"] = Value(samples.frames.first);
  info["lastFrame"] = Value(samples.frames.last);
  info["level"] = Value(refinerOptions.level);
  info["limit"] = Value(refinerOptions.limit);
  info["instanceTargets"] = Value(instanceTargets);
  info["frameTargets"] = Value(frameTargets);
  Value::Object root;
  root["squashpose"] = Value(std::move(info));
  return Value(std::move(root));
}

}  // namespace

void decomposeTrs(const Eigen::Affine3d& m, Eigen::Vector3d& translation,
                  Eigen::Quaterniond& rotation, Eigen::Vector3d& scale) {
  translation = m.translation();
  Eigen::Matrix3d linear = m.linear();
  for (int c = 0; c < 3; ++c) scale[c] = linear.col(c).norm();
  if (linear.determinant() < 0) scale.x() = -scale.x();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (std::abs(scale.x()) > 1e-300 && std::abs(scale.y()) > 1e-300 && std::abs(scale.z()) > 1e-300)
    r = linear * scale.cwiseInverse().asDiagonal();
  rotation = Eigen::Quaterniond(r).normalized();
}

GlbPlan planGlb(const deformer::Rig& rig, scene::FrameRange frames, bool perVertexFrames) {
  const cage::Refiner& refiner = rig.refiner();
  GlbPlan plan;
  plan.vertexCount = refiner.outputVertexCount();
  const int n = refiner.outputVerticesPerFace();
  plan.triangleCount = static_cast<int>(refiner.outputFaceIndices().size() / n) * (n - 2);
  plan.instanceTargets = static_cast<int>(morphInstances(rig).size());
  plan.frameTargets = perVertexFrames ? frames.count() : 0;
  const std::uint64_t v = plan.vertexCount;
  const std::uint64_t targets = plan.instanceTargets + plan.frameTargets;
  const std::uint64_t frameCount = frames.count();
  plan.bytes = v * 24 * (1 + targets)                     // positions + normals, base and targets
               + std::uint64_t(plan.triangleCount) * 12   // indices
               + frameCount * 4 * (1 + 3 + 4 + 3 + targets)  // times, TRS, weights
               + 4096 + targets * 512;                    // JSON
  if (plan.bytes > kGlbLimit) {
    std::ostringstream message;
    message << "GLB of " << plan.vertexCount << " vertices with " << targets
            << " morph targets would be " << (plan.bytes >> 20)
            << " MiB, over glTF's 4 GiB limit: lower the level, bake fewer frames"
            << (perVertexFrames ? " (a per-vertex animated cage costs one target per frame)" : "")
            << ", or bake the obj format";
    throw InputError(message.str());
  }
  return plan;
}

namespace {

// The GLB's bytes, in order, to `out`. Every array the binary chunk is made of
// is held here until the end, so the chunk is never copied whole.
void emitGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options,
             const detail::GlbOutput& out) {
  if (!options.restCage) throw InputError("GLB export: no rest cage given");
  const GlbPlan plan = planGlb(rig, samples.frames, options.perVertexFrames);
  const cage::Refiner& refiner = rig.refiner();
  const int outputCount = refiner.outputVertexCount();

  cage::Points3f basePositions(outputCount, 3), baseNormals(outputCount, 3);
  refiner.evaluate(*options.restCage, basePositions, baseNormals);
  normaliseRows(baseNormals);
  const std::vector<TargetJob> targets = targetJobs(rig, samples, options);
  const TargetRefiner targetRefiner(rig, *options.restCage, basePositions, baseNormals);
  int refined = 0;  // progress counts the targets refined
  TargetScratch scratch = targetRefiner.scratch();

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("squashpose ") + kVersion;
  detail::GlbBinary bin(model);

  // Mesh.
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = bin.addVec3(basePositions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = bin.addVec3(baseNormals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.indices = bin.addLaterAccessor(std::size_t(plan.triangleCount) * 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                           TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  bin.addProducer([&](const detail::ByteSink& out) { sendTriangles(refiner, out); });
  Value::Array targetNames;
  for (std::size_t j = 0; j < targets.size(); ++j) {
    std::map<std::string, int> attributes;
    const int position = bin.addLaterAccessorWithBounds(outputCount, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                         TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    attributes["POSITION"] = position;
    attributes["NORMAL"] = bin.addLaterAccessor(outputCount, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                                TINYGLTF_TARGET_ARRAY_BUFFER);
    bin.addProducer([&, j, position](const detail::ByteSink& out) {
      targetRefiner.refine(targets[j], scratch);
      Bounds bounds = boundsOf(scratch.positions);
      bin.setBounds(position, std::move(bounds.lo), std::move(bounds.hi));
      out(bytesOf(scratch.positions));
      out(bytesOf(scratch.normals));
      if (options.progress) options.progress(++refined, static_cast<int>(targets.size()));
    });
    primitive.targets.push_back(std::move(attributes));
    targetNames.push_back(Value(targets[j].name));
  }
  tinygltf::Mesh mesh;
  mesh.name = options.name;
  mesh.primitives.push_back(std::move(primitive));
  if (!targets.empty()) {
    Value::Object extras;
    extras["targetNames"] = Value(std::move(targetNames));  // read by Blender and three.js
    mesh.extras = Value(std::move(extras));
  }

  // Per-frame samples: times, TRS, weights (instances layer by layer, then the one-hot frames).
  const std::vector<MorphInstance> morphed = morphInstances(rig);
  const int frameCount = samples.frameCount();
  const int targetCount = static_cast<int>(targets.size());
  std::vector<float> times(frameCount), translations(3 * frameCount), rotations(4 * frameCount),
      scales(3 * frameCount), weights(std::size_t(frameCount) * targetCount, 0.0f);
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int k = 0; k < frameCount; ++k) {
    const int frame = samples.frames.first + k;
    times[k] = static_cast<float>(samples.time(frame));
    Eigen::Vector3d t, s;
    Eigen::Quaterniond q;
    decomposeTrs(samples.transforms[k], t, q, s);
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();  // shortest path for the slerp
    previous = q;
    for (int c = 0; c < 3; ++c) {
      translations[3 * k + c] = static_cast<float>(t[c]);
      scales[3 * k + c] = static_cast<float>(s[c]);
    }
    Eigen::Vector4f xyzw = q.coeffs().cast<float>();
    xyzw /= xyzw.norm();
    for (int c = 0; c < 4; ++c) rotations[4 * k + c] = xyzw[c];
    float* row = weights.data() + std::size_t(k) * targetCount;
    int column = 0;
    for (const MorphInstance& m : morphed)
      row[column++] = static_cast<float>(samples.layers[static_cast<std::size_t>(m.layer)].alphas(k, m.instance.value()));
    if (options.perVertexFrames) row[plan.instanceTargets + k] = 1.0f;
  }
  const int timeAccessor = bin.addAccessor(
      times.data(), times.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0,
      {static_cast<double>(times.front())}, {static_cast<double>(times.back())});

  tinygltf::Animation animation;
  animation.name = "bake";
  auto addChannel = [&](const std::vector<float>& values, int type, int components,
                        const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = timeAccessor;
    sampler.output = bin.addAccessor(values.data(), values.size() / components,
                                     TINYGLTF_COMPONENT_TYPE_FLOAT, type, components, 0);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = 0;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  addChannel(translations, TINYGLTF_TYPE_VEC3, 3, "translation");
  addChannel(rotations, TINYGLTF_TYPE_VEC4, 4, "rotation");
  addChannel(scales, TINYGLTF_TYPE_VEC3, 3, "scale");
  if (targetCount > 0) addChannel(weights, TINYGLTF_TYPE_SCALAR, 1, "weights");

  // The node shows the first baked frame to viewers that do not play the animation.
  tinygltf::Node node;
  node.name = options.name;
  node.mesh = 0;
  node.translation = {translations[0], translations[1], translations[2]};
  node.rotation = {rotations[0], rotations[1], rotations[2], rotations[3]};
  node.scale = {scales[0], scales[1], scales[2]};
  for (int i = 0; i < targetCount; ++i) mesh.weights.push_back(weights[i]);

  model.meshes.push_back(std::move(mesh));
  model.nodes.push_back(std::move(node));
  model.animations.push_back(std::move(animation));
  tinygltf::Scene scene;
  scene.name = options.name;
  scene.nodes = {0};
  scene.extras = extrasObject(rig, samples, plan.instanceTargets, plan.frameTargets);
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;

  detail::writeGlb(bin, out);
}

}  // namespace

std::string exportGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options) {
  std::string bytes;
  const detail::GlbOutput out{[&](std::string_view piece) { bytes += piece; },
                              [&](std::uint64_t at, std::string_view piece) { bytes.replace(at, piece.size(), piece); }};
  emitGlb(rig, samples, options, out);
  return bytes;
}

std::uint64_t writeGlbFile(const deformer::Rig& rig, const deformer::ShotSamples& samples,
                           const GlbOptions& options, const std::string& path) {
  AtomicFile file(path);
  const detail::GlbOutput out{[&](std::string_view piece) { file.write(piece); },
                              [&](std::uint64_t at, std::string_view piece) { file.writeAt(at, piece); }};
  emitGlb(rig, samples, options, out);
  file.commit();
  return file.bytesWritten();
}

}  // namespace squashpose::bake
