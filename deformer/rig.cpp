#include "deformer/rig.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "base/error.h"
#include "deformer/animation.h"
#include "deformer/layer.h"
#include "deformer/per_vertex.h"
#include "scene/scene_validation.h"

namespace squashpose::deformer {

struct Rig::Impl {
  scene::FrameRange range;
  double fps = 24.0;
  Points3d rest;
  scene::PerVertexAnimation perVertex;
  std::vector<Eigen::Affine3d> transforms;  ///< one per frame of the shot
  std::vector<CompiledLayer> layers;
  std::vector<Trajectory> trackerPaths;  ///< per layer, world space, one row per frame
  std::vector<Points3d> carrierZeros;    ///< per layer, what a Null instance's carrier delta is
  std::optional<subdiv::Refiner> refiner;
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
  void addEditorData(const scene::Layer& layer, std::size_t l, const CompiledLayer* previous);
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
  Points3d edit;                       ///< #V by 3, an edited lattice delta on the cage

  /// ws.terms = every (α_i, d_i) of the frame, layers in order; with `edit`,
  /// its layer's terms are the one (1, edited delta).
  void gatherTerms(const Impl& rig, int fi, const LayerEdit* edited);
  /// worldCage = M · (base + Σ terms).
  void compose(const Impl& rig, int fi, Eigen::Ref<Points3d> worldCage);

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
    if (edit.rows() != nv) edit.resize(nv, 3);
  }
};

namespace {

/// world = M · local, per point (#P by 3 each).
void applyTransform(const Eigen::Affine3d& m, const Eigen::Ref<const Points3d>& local, Eigen::Ref<Points3d> world) {
  const Eigen::Matrix3d lin = m.linear();
  const Eigen::Vector3d tr = m.translation();
  for (Eigen::Index v = 0; v < local.rows(); ++v)
    world.row(v).noalias() = (lin * local.row(v).transpose() + tr).transpose();
}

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
  scene::validateScene(scene);  // what the loader refuses, however the scene was made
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
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    r.layers.push_back(compileLayer(scene.layers[l], static_cast<int>(l), ctx, nullptr, nullptr));
    r.addEditorData(scene.layers[l], l, nullptr);
  }

  if (options.buildRefiner) {
    subdiv::RefinerOptions ro;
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
  // The layer, and the animation it samples (a per-vertex sequence replaced
  // since the compile must still cover the shot).
  scene::ValidationScope scope;
  scope.cage = scope.output = false;
  scope.layer = static_cast<std::size_t>(layerIndex);
  scene::validateScene(scene, scope);
  const LayerContext ctx{scene.animation, rest, transforms};
  const std::size_t l = static_cast<std::size_t>(layerIndex);
  CompiledLayer fresh = compileLayer(scene.layers[l], layerIndex, ctx, &layers[l], edited);
  const CompiledLayer previous = std::exchange(layers[l], std::move(fresh));
  addEditorData(scene.layers[l], l, &previous);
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

const subdiv::Refiner& Rig::refiner() const {
  assert(impl_->refiner);
  return *impl_->refiner;
}
bool Rig::hasRefiner() const { return impl_->refiner.has_value(); }

std::unique_ptr<Rig::Workspace> Rig::makeWorkspace() const {
  std::unique_ptr<Workspace> ws(new Workspace());
  ws->scratch_->fit(*impl_);
  return ws;
}

void Rig::Workspace::Scratch::gatherTerms(const Impl& r, int fi, const LayerEdit* edited) {
  // α per layer, then one flat list of (α_i, d_i) over all layers: the layers' deltas add.
  terms.clear();
  for (std::size_t l = 0; l < r.layers.size(); ++l) {
    const CompiledLayer& L = r.layers[l];
    if (edited && static_cast<int>(l) == edited->layer) {
      if (!L.enabled) continue;
      // As a compiled Delta instance with α = 1: mapped by the lattice
      // weights, skipped when negligible, at this layer's place in the sum.
      const double* delta = edited->carrierDelta->data();
      if (L.lattice) {
        edit.noalias() = L.lattice->weights * *edited->carrierDelta;
        delta = edit.data();
      }
      const std::size_t n = static_cast<std::size_t>(r.rest.size());
      double maxAbs = 0.0;
      for (std::size_t i = 0; i < n; ++i) maxAbs = std::max(maxAbs, std::abs(delta[i]));
      if (maxAbs > r.negligible) terms.push_back({1.0, delta});
      continue;
    }
    if (edited && !edited->otherLayers) continue;
    if (L.active.empty()) continue;
    layerAlphas(L, fi, alpha[l]);
    for (int k : L.active) {
      const CompiledInstance& ci = L.instances[static_cast<std::size_t>(k)];
      const double a = alpha[l][k];
      if (std::abs(a) * ci.maxAbs > r.negligible) terms.push_back({a, ci.cageDelta->data()});
    }
  }
}

void Rig::Workspace::Scratch::compose(const Impl& r, int fi, Eigen::Ref<Points3d> worldCage) {
  // local = base + Σ α_i d_i, four deltas per sweep so the sum is read and
  // written N/4 times instead of N (the deltas dominate the memory traffic).
  const Points3d& base = baseCageAt(r.perVertex, r.rest, r.range.first + fi);
  const std::size_t n = static_cast<std::size_t>(base.size());
  double* y = local.data();
  const double* b = base.data();
  const Term* t = terms.data();
  std::size_t left = terms.size();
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

  applyTransform(r.transforms[static_cast<std::size_t>(fi)], local, worldCage);  // world space
}

void Rig::evaluateCage(int frame, Workspace& workspace, Eigen::Ref<Points3d> worldCage) const {
  const Impl& r = *impl_;
  Workspace::Scratch& ws = *workspace.scratch_;
  assert(worldCage.rows() == r.rest.rows());
  ws.fit(r);
  const int fi = r.frameIndex(frame);
  ws.gatherTerms(r, fi, nullptr);
  ws.compose(r, fi, worldCage);
}

void Rig::evaluate(int frame, Workspace& ws, Eigen::Ref<Points3f> positions,
                   Eigen::Ref<Points3f> normals) const {
  assert(impl_->refiner);
  Workspace::Scratch& scratch = *ws.scratch_;
  scratch.fit(*impl_);
  evaluateCage(frame, ws, scratch.world);
  impl_->refiner->evaluate(scratch.world, positions, normals);
}

// ------------------------------------------------------------- for editors

void Rig::Impl::addEditorData(const scene::Layer& layer, std::size_t l, const CompiledLayer* previous) {
  CompiledLayer& L = layers[l];
  // A disabled layer is not compiled (nor checked), but an editor sculpts its
  // carrier's points: give a disabled lattice layer its lattice when it builds.
  if (!L.enabled && layer.carrier == scene::CarrierKind::Lattice) {
    if (previous && previous->lattice && previous->lattice->spec.points == layer.lattice.points &&
        previous->lattice->spec.padding == layer.lattice.padding &&
        previous->lattice->spec.basis == layer.lattice.basis) {
      L.lattice = previous->lattice;
    } else {
      try {
        L.lattice = std::make_shared<const Lattice>(buildLattice(rest, layer.lattice, layer.name));
      } catch (const InputError&) {
        L.lattice.reset();  // switching the layer on reports it
      }
    }
  }
  if (trackerPaths.size() <= l) trackerPaths.resize(l + 1);
  if (carrierZeros.size() <= l) carrierZeros.resize(l + 1);
  carrierZeros[l] = L.lattice ? Points3d::Zero(L.lattice->pointCount(), 3) : zero;
  scene::Animation shot;
  shot.range = range;
  shot.fps = fps;
  shot.perVertex = perVertex;
  try {
    trackerPaths[l] = trackerTrajectory(layer.poseSpace.tracker, transforms, shot, rest, layer.name);
  } catch (const InputError&) {
    trackerPaths[l].resize(0, 3);  // a disabled layer's tracker is not checked
  }
}

const std::string& Rig::layerName(int layer) const {
  checkLayerIndex(*this, layer);
  return impl_->layers[static_cast<std::size_t>(layer)].name;
}
bool Rig::layerEnabled(int layer) const {
  checkLayerIndex(*this, layer);
  return impl_->layers[static_cast<std::size_t>(layer)].enabled;
}
const Points3d& Rig::restCage() const { return impl_->rest; }
bool Rig::hasPerVertexAnimation() const { return !impl_->perVertex.empty(); }

int Rig::carrierPointCount(int layer) const {
  const Lattice* lat = lattice(layer);
  return lat ? lat->pointCount() : cageVertexCount();
}

const Points3d& Rig::carrierOriginal(int layer, int frame) const {
  if (const Lattice* lat = lattice(layer)) return lat->restPoints;
  return baseCage(frame);
}

const Points3d& Rig::instanceCarrierDelta(int layer, int i) const {
  const CompiledInstance& ci =
      impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i)];
  if (ci.carrierDelta) return *ci.carrierDelta;
  return impl_->carrierZeros[static_cast<std::size_t>(layer)];
}

Points3d Rig::carrierDeltaOf(int layer, const scene::PoseInstance& instance) const {
  assert(instance.kind == scene::InstanceShape::Null || instance.shape.rows() == carrierPointCount(layer));
  return carrierDeltaOfInstance(instance, lattice(layer), impl_->perVertex, impl_->rest);
}

void Rig::layerCarrierDelta(int layer, int frame, Workspace& workspace, Eigen::Ref<Points3d> out) const {
  const CompiledLayer& L = impl_->layers[static_cast<std::size_t>(layer)];
  Workspace::Scratch& ws = *workspace.scratch_;
  assert(out.rows() == carrierPointCount(layer));
  ws.fit(*impl_);
  out.setZero();
  if (L.active.empty()) return;
  Eigen::VectorXd& alpha = ws.alpha[static_cast<std::size_t>(layer)];
  layerAlphas(L, impl_->frameIndex(frame), alpha);
  for (int k : L.active)
    if (alpha[k] != 0.0) out += alpha[k] * *L.instances[static_cast<std::size_t>(k)].carrierDelta;
}

const Trajectory& Rig::trackerPath(int layer) const {
  checkLayerIndex(*this, layer);
  return impl_->trackerPaths[static_cast<std::size_t>(layer)];
}

double Rig::poseDistance(int layer, int frameA, int frameB) const {
  const CompiledLayer& L = impl_->layers[static_cast<std::size_t>(layer)];
  if (L.normalised.rows() == 0) return 0.0;
  return (L.normalised.row(impl_->frameIndex(frameA)) - L.normalised.row(impl_->frameIndex(frameB))).norm();
}

void Rig::evaluateEditedCage(int frame, const LayerEdit& edit, Workspace& workspace,
                             Eigen::Ref<Points3d> worldCage) const {
  const Impl& r = *impl_;
  Workspace::Scratch& ws = *workspace.scratch_;
  checkLayerIndex(*this, edit.layer);
  assert(edit.carrierDelta && edit.carrierDelta->rows() == carrierPointCount(edit.layer));
  assert(worldCage.rows() == r.rest.rows());
  ws.fit(r);
  const int fi = r.frameIndex(frame);
  ws.gatherTerms(r, fi, &edit);
  ws.compose(r, fi, worldCage);
}

void Rig::evaluateUndeformedCage(int frame, Eigen::Ref<Points3d> worldCage) const {
  placeInWorld(frame, baseCage(frame), worldCage);
}

void Rig::placeInWorld(int frame, Eigen::Ref<const Points3d> local, Eigen::Ref<Points3d> world) const {
  assert(world.rows() == local.rows());
  applyTransform(impl_->transforms[static_cast<std::size_t>(impl_->frameIndex(frame))], local, world);
}

}  // namespace squashpose::deformer
