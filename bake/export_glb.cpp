#include "bake/export_glb.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "base/error.h"
#include "base/version.h"


namespace squashpose::bake {

namespace {

using tinygltf::Value;

constexpr std::uint64_t kGlbLimit = 0xFFFFFFFFull;

// One refined morph target: position and normal deltas, #V by 3 each.
struct Target {
  std::string name;
  cage::Points3f positions;
  cage::Points3f normals;
};

// Appends tightly packed arrays to the single binary buffer, one bufferView
// per accessor, every view 4-byte aligned (all components are 4 bytes).
class BinaryBuilder {
 public:
  explicit BinaryBuilder(tinygltf::Model& model) : model_(model) {
    model_.buffers.resize(1);
  }

  int addAccessor(const void* bytes, std::size_t count, int componentType, int type,
                  int components, int target, std::vector<double> minValues = {},
                  std::vector<double> maxValues = {}) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    const std::size_t length = count * components * 4;
    const std::size_t offset = data.size();
    data.resize(offset + length);
    if (length > 0) std::memcpy(data.data() + offset, bytes, length);

    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = length;
    view.target = target;
    model_.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType = componentType;
    accessor.count = count;
    accessor.type = type;
    accessor.minValues = std::move(minValues);
    accessor.maxValues = std::move(maxValues);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  // Float VEC3 rows, with min/max when `bounds` (POSITION requires them).
  int addVec3(const cage::Points3f& rows, int target, bool bounds) {
    std::vector<double> lo, hi;
    if (bounds) {
      lo.assign(3, 0.0);
      hi.assign(3, 0.0);
      if (rows.rows() > 0) {
        for (int c = 0; c < 3; ++c) {
          lo[c] = static_cast<double>(rows.col(c).minCoeff());
          hi[c] = static_cast<double>(rows.col(c).maxCoeff());
        }
      }
    }
    return addAccessor(rows.data(), rows.rows(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                       3, target, std::move(lo), std::move(hi));
  }

  void reserve(std::uint64_t bytes) { model_.buffers[0].data.reserve(bytes); }

 private:
  tinygltf::Model& model_;
};

std::vector<int> triangles(const cage::Refiner& refiner) {
  const std::vector<int>& faces = refiner.outputFaceIndices();
  const int n = refiner.outputVerticesPerFace();
  if (n == 3) return faces;
  std::vector<int> tris;
  tris.reserve(faces.size() / n * (n - 2) * 3);
  for (std::size_t f = 0; f + n <= faces.size(); f += n)
    for (int k = 1; k + 1 < n; ++k) {  // fan: (0,1,2), (0,2,3) — the refiner's own split
      tris.push_back(faces[f]);
      tris.push_back(faces[f + k]);
      tris.push_back(faces[f + k + 1]);
    }
  return tris;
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

// Refines every target (instances first, then frames) on `threads` threads.
// Each target is written only by the thread that took it, so the result does
// not depend on the thread count.
std::vector<Target> refineTargets(const deformer::Rig& rig, const deformer::ShotSamples& samples,
                                  const GlbOptions& options, const cage::Points3f& basePositions,
                                  const cage::Points3f& baseNormals) {
  const cage::Refiner& refiner = rig.refiner();
  const cage::Points3d& rest = *options.restCage;
  const int outputCount = refiner.outputVertexCount();

  struct Job {
    int layer = -1, instance = -1, frame = 0;
  };
  std::vector<Job> jobs;
  std::vector<Target> targets;
  std::set<std::string> used;
  auto uniqueName = [&](std::string name) {
    std::string candidate = name;
    for (int k = 2; used.count(candidate); ++k) candidate = name + "." + std::to_string(k);
    used.insert(candidate);
    return candidate;
  };
  for (int l = 0; l < rig.layerCount(); ++l)
    for (int i = 0; i < rig.instanceCount(l); ++i) {
      jobs.push_back({l, i, 0});
      targets.push_back({uniqueName(samples.layers[l].name + "/" + rig.instanceName(l, i)), {}, {}});
    }
  if (options.perVertexFrames)
    for (int f = samples.frames.first; f <= samples.frames.last; ++f) {
      char label[32];
      std::snprintf(label, sizeof label, "frame %04d", f);
      jobs.push_back({-1, -1, f});
      targets.push_back({uniqueName(label), {}, {}});
    }

  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progressMutex;
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    try {
      cage::Points3d cagePositions(rest.rows(), 3);
      for (int j = next++; j < static_cast<int>(jobs.size()); j = next++) {
        const Job& job = jobs[j];
        if (job.layer >= 0)
          cagePositions = rest + rig.instanceCageDelta(job.layer, job.instance);
        else
          cagePositions = rig.baseCage(job.frame);
        Target& target = targets[j];
        target.positions.resize(outputCount, 3);
        target.normals.resize(outputCount, 3);
        refiner.evaluate(cagePositions, target.positions, target.normals);
        normaliseRows(target.normals);
        target.positions -= basePositions;
        target.normals -= baseNormals;
        const int count = ++done;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progressMutex);
          options.progress(count, static_cast<int>(jobs.size()));
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      next = static_cast<int>(jobs.size());
    }
  };
  const int threadCount = std::clamp(options.threads, 1, std::max(1, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threadCount; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  return targets;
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

// The mesh: the base (rest cage) refinement, its triangles, and one morph
// target per refined target.
tinygltf::Mesh meshOf(BinaryBuilder& bin, const cage::Refiner& refiner, const cage::Points3f& basePositions,
                      const cage::Points3f& baseNormals, const std::vector<Target>& targets,
                      const std::string& name) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = bin.addVec3(basePositions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = bin.addVec3(baseNormals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  const std::vector<int> tris = triangles(refiner);
  std::vector<std::uint32_t> indices(tris.begin(), tris.end());
  primitive.indices =
      bin.addAccessor(indices.data(), indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                      TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  Value::Array targetNames;
  for (const Target& target : targets) {
    std::map<std::string, int> attributes;
    attributes["POSITION"] = bin.addVec3(target.positions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    attributes["NORMAL"] = bin.addVec3(target.normals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    primitive.targets.push_back(std::move(attributes));
    targetNames.push_back(Value(target.name));
  }
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(primitive));
  if (!targets.empty()) {
    Value::Object extras;
    extras["targetNames"] = Value(std::move(targetNames));  // read by Blender and three.js
    mesh.extras = Value(std::move(extras));
  }
  return mesh;
}

// Per-frame samples: times, TRS, weights (instances layer by layer, then the
// one-hot frames), as the animation's accessors store them.
struct FrameTracks {
  std::vector<float> times, translations, rotations, scales, weights;
};

FrameTracks frameTracks(const deformer::ShotSamples& samples, int targetCount, int instanceTargets,
                        bool perVertexFrames) {
  const int frameCount = samples.frameCount();
  FrameTracks tracks;
  tracks.times.resize(frameCount);
  tracks.translations.resize(3 * frameCount);
  tracks.rotations.resize(4 * frameCount);
  tracks.scales.resize(3 * frameCount);
  tracks.weights.assign(std::size_t(frameCount) * targetCount, 0.0f);
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int k = 0; k < frameCount; ++k) {
    const int frame = samples.frames.first + k;
    tracks.times[k] = static_cast<float>(samples.time(frame));
    Eigen::Vector3d t, s;
    Eigen::Quaterniond q;
    decomposeTrs(samples.transforms[k], t, q, s);
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();  // shortest path for the slerp
    previous = q;
    for (int c = 0; c < 3; ++c) {
      tracks.translations[3 * k + c] = static_cast<float>(t[c]);
      tracks.scales[3 * k + c] = static_cast<float>(s[c]);
    }
    Eigen::Vector4f xyzw = q.coeffs().cast<float>();
    xyzw /= xyzw.norm();
    for (int c = 0; c < 4; ++c) tracks.rotations[4 * k + c] = xyzw[c];
    float* row = tracks.weights.data() + std::size_t(k) * targetCount;
    int column = 0;
    for (const deformer::LayerSamples& layer : samples.layers)
      for (Eigen::Index i = 0; i < layer.alphas.cols(); ++i)
        row[column++] = static_cast<float>(layer.alphas(k, i));
    if (perVertexFrames) row[instanceTargets + k] = 1.0f;
  }
  return tracks;
}

// The "bake" animation of node 0: linear translation, rotation, scale and, when
// there are targets, morph weights over the frame times.
tinygltf::Animation animationOf(BinaryBuilder& bin, const FrameTracks& tracks, int targetCount) {
  const std::vector<float>& times = tracks.times;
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
  addChannel(tracks.translations, TINYGLTF_TYPE_VEC3, 3, "translation");
  addChannel(tracks.rotations, TINYGLTF_TYPE_VEC4, 4, "rotation");
  addChannel(tracks.scales, TINYGLTF_TYPE_VEC3, 3, "scale");
  if (targetCount > 0) addChannel(tracks.weights, TINYGLTF_TYPE_SCALAR, 1, "weights");
  return animation;
}

// The node shows the first baked frame to viewers that do not play the animation.
tinygltf::Node firstFrameNode(const FrameTracks& tracks, const std::string& name) {
  tinygltf::Node node;
  node.name = name;
  node.mesh = 0;
  node.translation = {tracks.translations[0], tracks.translations[1], tracks.translations[2]};
  node.rotation = {tracks.rotations[0], tracks.rotations[1], tracks.rotations[2], tracks.rotations[3]};
  node.scale = {tracks.scales[0], tracks.scales[1], tracks.scales[2]};
  return node;
}

std::string glbBytes(const tinygltf::Model& model) {
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true) || !stream)
    throw InputError("GLB export: tinygltf could not serialise the model");
  return std::move(stream).str();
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
  for (int l = 0; l < rig.layerCount(); ++l) plan.instanceTargets += rig.instanceCount(l);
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

std::string exportGlb(const deformer::Rig& rig, const deformer::ShotSamples& samples, const GlbOptions& options) {
  if (!options.restCage) throw InputError("GLB export: no rest cage given");
  const GlbPlan plan = planGlb(rig, samples.frames, options.perVertexFrames);
  const cage::Refiner& refiner = rig.refiner();
  const int outputCount = refiner.outputVertexCount();

  cage::Points3f basePositions(outputCount, 3), baseNormals(outputCount, 3);
  refiner.evaluate(*options.restCage, basePositions, baseNormals);
  normaliseRows(baseNormals);
  // Target normal deltas are between unit normals, so base + delta is the
  // instance's own unit normal at weight 1.
  const std::vector<Target> targets =
      refineTargets(rig, samples, options, basePositions, baseNormals);
  const int targetCount = static_cast<int>(targets.size());

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("squashpose ") + kVersion;
  BinaryBuilder bin(model);
  bin.reserve(plan.bytes);
  // Accessor order (so the bytes) is: mesh, then animation.
  tinygltf::Mesh mesh = meshOf(bin, refiner, basePositions, baseNormals, targets, options.name);
  const FrameTracks tracks =
      frameTracks(samples, targetCount, plan.instanceTargets, options.perVertexFrames);
  model.animations.push_back(animationOf(bin, tracks, targetCount));
  for (int i = 0; i < targetCount; ++i) mesh.weights.push_back(tracks.weights[i]);
  model.meshes.push_back(std::move(mesh));
  model.nodes.push_back(firstFrameNode(tracks, options.name));

  tinygltf::Scene scene;
  scene.name = options.name;
  scene.nodes = {0};
  scene.extras = extrasObject(rig, samples, plan.instanceTargets, plan.frameTargets);
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
  return glbBytes(model);
}

}  // namespace squashpose::bake
