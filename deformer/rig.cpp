#include "deformer/rig.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/error.h"
#include "deformer/animation.h"
#include "deformer/layer.h"
#include "deformer/per_vertex.h"

namespace squashpose::deformer {

struct Rig::Impl {
  scene::FrameRange range;
  double fps = 24.0;
  Points3d rest;
  scene::PerVertexAnimation perVertex;
  std::vector<Eigen::Affine3d> transforms;  ///< one per frame of the shot
  std::vector<CompiledLayer> layers;
  std::optional<cage::Refiner> refiner;
  Points3d zero;  ///< what a Null instance's delta is
  /// A term α_i·d_i whose every component is below this is skipped per frame:
  /// 1e-15 of the cage's largest coordinate, under double rounding of the
  /// result, so skipping is exact to double precision. Gaussian weights of far
  /// instances fall below it, and then their deltas need not be read at all.
  double negligible = 0.0;

  int frameIndex(int frame) const {
    return std::clamp(frame, range.first, range.last) - range.first;
  }
  void recompile(const scene::Scene& scene, int layerIndex, const std::vector<int>* edited);
};

/// One weighted delta of the per-frame sum.
struct Term {
  double weight;
  const double* delta;  ///< 3V contiguous doubles
};

struct Rig::Workspace::Scratch {
  std::vector<Eigen::VectorXd> alpha;  ///< per layer, N
  std::vector<Term> terms;             ///< capacity: all active instances
  Points3d local;                      ///< #V by 3, object-local deformed cage
  Points3d world;                      ///< #V by 3, for evaluate()

  void fit(const Impl& rig) {
    const Eigen::Index nv = rig.rest.rows();
    if (alpha.size() != rig.layers.size()) alpha.resize(rig.layers.size());
    std::size_t active = 0;
    for (std::size_t l = 0; l < rig.layers.size(); ++l) {
      const Eigen::Index n = static_cast<Eigen::Index>(rig.layers[l].instances.size());
      if (alpha[l].size() != n) alpha[l].resize(n);
      active += rig.layers[l].active.size();
    }
    if (terms.capacity() < active) terms.reserve(active);
    if (local.rows() != nv) local.resize(nv, 3);
    if (world.rows() != nv) world.resize(nv, 3);
  }
};

namespace {

void checkLayerIndex(const Rig& rig, int layer) {
  assert(layer >= 0 && layer < rig.layerCount());
  (void)rig;
  (void)layer;
}

}  // namespace

Rig::Workspace::Workspace() : scratch_(std::make_unique<Scratch>()) {}
Rig::Workspace::~Workspace() = default;
Rig::Workspace::Workspace(Workspace&&) noexcept = default;
Rig::Workspace& Rig::Workspace::operator=(Workspace&&) noexcept = default;

Rig::Rig() : impl_(std::make_unique<Impl>()) {}
Rig::Rig(Rig&&) noexcept = default;
Rig& Rig::operator=(Rig&&) noexcept = default;
Rig::~Rig() = default;

Rig Rig::compile(const scene::Scene& scene, const RigOptions& options) {
  const scene::Animation& anim = scene.animation;
  if (!(anim.fps > 0) || !std::isfinite(anim.fps))
    throw InputError("animation.fps: must be > 0, got " + std::to_string(anim.fps));
  if (anim.range.last < anim.range.first)
    throw InputError("animation.range: last frame " + std::to_string(anim.range.last) +
                     " is before first frame " + std::to_string(anim.range.first));
  if (scene.cage.vertexCount() == 0) throw InputError("cage: has no vertices");
  if (!scene.cage.restPositions.allFinite())
    throw InputError("cage: rest positions contain NaN or infinity");
  validatePerVertex(anim.perVertex, anim.range, scene.cage.vertexCount());

  Rig rig;
  Impl& r = *rig.impl_;
  r.range = anim.range;
  r.fps = anim.fps;
  r.rest = scene.cage.restPositions;
  r.perVertex = anim.perVertex;
  r.zero = Points3d::Zero(r.rest.rows(), 3);
  double magnitude = r.rest.cwiseAbs().maxCoeff();
  for (const Points3d& p : r.perVertex.positions) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  r.negligible = 1e-15 * std::max(magnitude, 1e-300);
  r.transforms.reserve(static_cast<std::size_t>(r.range.count()));
  for (int f = r.range.first; f <= r.range.last; ++f) {
    r.transforms.push_back(evaluateTransform(anim.transform, f));
    if (!r.transforms.back().matrix().allFinite())
      throw InputError("animation.transform: NaN or infinity at frame " + std::to_string(f));
  }

  const LayerContext ctx{anim, r.rest, r.transforms};
  r.layers.reserve(scene.layers.size());
  for (std::size_t l = 0; l < scene.layers.size(); ++l)
    r.layers.push_back(compileLayer(scene.layers[l], static_cast<int>(l), ctx, nullptr, nullptr));

  if (options.buildRefiner) {
    cage::RefinerOptions ro;
    ro.level = options.level.value_or(scene.output.level);
    ro.limit = options.limit.value_or(scene.output.limit);
    ro.triangulate = options.triangulate;
    r.refiner.emplace(scene.cage, ro);
  }
  return rig;
}

void Rig::Impl::recompile(const scene::Scene& scene, int layerIndex, const std::vector<int>* edited) {
  if (layerIndex < 0 || layerIndex >= static_cast<int>(layers.size()))
    throw InputError("layers[" + std::to_string(layerIndex) + "]: no such layer in the compiled rig");
  if (scene.layers.size() != layers.size() || scene.animation.range.first != range.first ||
      scene.animation.range.last != range.last || scene.cage.vertexCount() != rest.rows() ||
      scene.animation.fps != fps)
    throw InputError("recompileLayer: the scene's layers, shot or cage changed since the rig "
                     "was compiled; compile it again");
  const LayerContext ctx{scene.animation, rest, transforms};
  const std::size_t l = static_cast<std::size_t>(layerIndex);
  CompiledLayer fresh = compileLayer(scene.layers[l], layerIndex, ctx, &layers[l], edited);
  layers[l] = std::move(fresh);
}

void Rig::recompileLayer(const scene::Scene& scene, int layerIndex) {
  impl_->recompile(scene, layerIndex, nullptr);
}

void Rig::recompileLayer(const scene::Scene& scene, int layerIndex, std::span<const int> editedInstances) {
  const std::vector<int> edited(editedInstances.begin(), editedInstances.end());
  impl_->recompile(scene, layerIndex, &edited);
}

scene::FrameRange Rig::frames() const { return impl_->range; }
double Rig::fps() const { return impl_->fps; }
int Rig::cageVertexCount() const { return static_cast<int>(impl_->rest.rows()); }
int Rig::layerCount() const { return static_cast<int>(impl_->layers.size()); }

int Rig::instanceCount(int layer) const {
  checkLayerIndex(*this, layer);
  return static_cast<int>(impl_->layers[static_cast<std::size_t>(layer)].instances.size());
}
const std::string& Rig::instanceName(int layer, int i) const {
  return impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i)].name;
}
int Rig::instanceFrame(int layer, int i) const {
  return impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i)].frame;
}
int Rig::instanceSceneIndex(int layer, int i) const {
  return impl_->layers[static_cast<std::size_t>(layer)]
      .instances[static_cast<std::size_t>(i)]
      .sceneIndex;
}
const PoseSpaceInfo& Rig::poseSpace(int layer) const {
  return impl_->layers[static_cast<std::size_t>(layer)].info;
}
const LayerDiagnostics& Rig::diagnostics(int layer) const {
  return impl_->layers[static_cast<std::size_t>(layer)].diagnostics;
}

scene::WeightMode Rig::weightMode(int layer) const {
  return impl_->layers[static_cast<std::size_t>(layer)].weights;
}

Eigen::VectorXd Rig::rawPose(int layer, int frame) const {
  const CompiledLayer& L = impl_->layers[static_cast<std::size_t>(layer)];
  if (L.raw.rows() == 0) return {};
  return L.raw.row(impl_->frameIndex(frame)).transpose();
}
Eigen::VectorXd Rig::normalisedPose(int layer, int frame) const {
  const CompiledLayer& L = impl_->layers[static_cast<std::size_t>(layer)];
  if (L.normalised.rows() == 0) return {};
  return L.normalised.row(impl_->frameIndex(frame)).transpose();
}

void Rig::alphas(int layer, int frame, Eigen::Ref<Eigen::VectorXd> out) const {
  const CompiledLayer& L = impl_->layers[static_cast<std::size_t>(layer)];
  assert(out.size() == static_cast<Eigen::Index>(L.instances.size()));
  if (L.instances.empty()) return;
  layerAlphas(L, impl_->frameIndex(frame), out);
}

Eigen::Affine3d Rig::objectTransform(int frame) const {
  return impl_->transforms[static_cast<std::size_t>(impl_->frameIndex(frame))];
}
const Points3d& Rig::baseCage(int frame) const {
  return baseCageAt(impl_->perVertex, impl_->rest, impl_->range.first + impl_->frameIndex(frame));
}
const Points3d& Rig::instanceCageDelta(int layer, int i) const {
  const CompiledInstance& ci =
      impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i)];
  return ci.cageDelta ? *ci.cageDelta : impl_->zero;
}
const Lattice* Rig::lattice(int layer) const {
  return impl_->layers[static_cast<std::size_t>(layer)].lattice.get();
}

const cage::Refiner& Rig::refiner() const {
  assert(impl_->refiner);
  return *impl_->refiner;
}
bool Rig::hasRefiner() const { return impl_->refiner.has_value(); }

std::unique_ptr<Rig::Workspace> Rig::makeWorkspace() const {
  std::unique_ptr<Workspace> ws(new Workspace());
  ws->scratch_->fit(*impl_);
  return ws;
}

void Rig::evaluateCage(int frame, Workspace& workspace, Eigen::Ref<Points3d> worldCage) const {
  const Impl& r = *impl_;
  Workspace::Scratch& ws = *workspace.scratch_;
  assert(worldCage.rows() == r.rest.rows());
  ws.fit(r);
  const int fi = r.frameIndex(frame);

  // α per layer, then one flat list of (α_i, d_i) over all layers: the layers' deltas add.
  ws.terms.clear();
  for (std::size_t l = 0; l < r.layers.size(); ++l) {
    const CompiledLayer& L = r.layers[l];
    if (L.active.empty()) continue;
    layerAlphas(L, fi, ws.alpha[l]);
    for (int k : L.active) {
      const CompiledInstance& ci = L.instances[static_cast<std::size_t>(k)];
      const double a = ws.alpha[l][k];
      if (std::abs(a) * ci.maxAbs > r.negligible) ws.terms.push_back({a, ci.cageDelta->data()});
    }
  }

  // local = base + Σ α_i d_i, four deltas per sweep so the sum is read and
  // written N/4 times instead of N (the deltas dominate the memory traffic).
  const Points3d& base = baseCageAt(r.perVertex, r.rest, r.range.first + fi);
  const std::size_t n = static_cast<std::size_t>(base.size());
  double* y = ws.local.data();
  const double* b = base.data();
  const Term* t = ws.terms.data();
  std::size_t left = ws.terms.size();
  std::copy(b, b + n, y);
  for (; left >= 4; left -= 4, t += 4) {
    const double a0 = t[0].weight, a1 = t[1].weight, a2 = t[2].weight, a3 = t[3].weight;
    const double *d0 = t[0].delta, *d1 = t[1].delta, *d2 = t[2].delta, *d3 = t[3].delta;
    for (std::size_t i = 0; i < n; ++i) y[i] += a0 * d0[i] + a1 * d1[i] + a2 * d2[i] + a3 * d3[i];
  }
  for (; left > 0; --left, ++t) {
    const double a = t->weight;
    const double* d = t->delta;
    for (std::size_t i = 0; i < n; ++i) y[i] += a * d[i];
  }

  // World space: M(t) applied per vertex.
  const Eigen::Affine3d& m = r.transforms[static_cast<std::size_t>(fi)];
  const Eigen::Matrix3d lin = m.linear();
  const Eigen::Vector3d tr = m.translation();
  for (Eigen::Index v = 0; v < ws.local.rows(); ++v)
    worldCage.row(v).noalias() = (lin * ws.local.row(v).transpose() + tr).transpose();
}

void Rig::evaluate(int frame, Workspace& ws, Eigen::Ref<Points3f> positions,
                   Eigen::Ref<Points3f> normals) const {
  assert(impl_->refiner);
  Workspace::Scratch& scratch = *ws.scratch_;
  scratch.fit(*impl_);
  evaluateCage(frame, ws, scratch.world);
  impl_->refiner->evaluate(scratch.world, positions, normals);
}

}  // namespace squashpose::deformer
