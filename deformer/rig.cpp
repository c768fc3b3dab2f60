#include "deformer/rig.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "base/error.h"
#include "base/memory_limit.h"
#include "deformer/animation.h"
#include "deformer/layer.h"
#include "deformer/per_vertex.h"
#include "deformer/skinning.h"
#include "scene/frame_range.h"
#include "scene/scene_validation.h"

namespace squashpose::deformer {

struct Rig::Impl {
  scene::FrameRange range;
  double fps = 24.0;
  Points3d rest;
  /// The shot's animation as compiled: a glTF source's skinned cages are its
  /// perVertex frames (one per frame of the shot), so base(t) is read one way.
  scene::Animation shot;
  /// A glTF shot's blended linear maps, one per frame (skinning.h); empty otherwise.
  std::vector<LinearMaps> bindMaps;
  /// The clip the instances were sculpted on, when the shot shows another
  /// (animation.gltf.scalesClip): its shot, maps and transforms.
  struct SculptedClip {
    scene::Animation shot;
    std::vector<LinearMaps> bindMaps;
    std::vector<Eigen::Affine3d> transforms;
  };
  std::optional<SculptedClip> sculpted;
  /// The shot of the clip `anim.gltf.scalesClip` names, over the frames that
  /// clip spans from the shot's first frame: the instances' own shot.
  static SculptedClip sculptedClipOf(const scene::Animation& anim);
  LayerContext sculptedContext() const { return {sculpted->shot, rest, sculpted->transforms, &sculpted->bindMaps}; }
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

  const std::vector<LinearMaps>* bindMapsOrNull() const { return bindMaps.empty() ? nullptr : &bindMaps; }
  int frameIndex(int frame) const { return std::clamp(frame, range.first, range.last) - range.first; }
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
  std::vector<Term> terms;             ///< capacity: all active instances; object space
  std::vector<Term> bindTerms;         ///< a glTF shot's cage-layer terms, in bind space
  Points3d bindSum;                    ///< #V by 3, Σ of the bind-space terms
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
    if (bindTerms.capacity() < active) bindTerms.reserve(active);
    if (!rig.bindMaps.empty() && bindSum.rows() != nv) bindSum.resize(nv, 3);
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

/// y += Σ terms, four deltas per sweep so the sum is read and written N/4
/// times instead of N (the deltas dominate the memory traffic).
void addTerms(double* y, std::size_t n, const std::vector<Term>& terms) {
  const Term* t = terms.data();
  std::size_t left = terms.size();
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
}

void checkLayerIndex(const Rig& rig, int layer) {
  assert(layer >= 0 && layer < rig.layerCount());
  (void)rig;
  (void)layer;
}

}  // namespace

Rig::Impl::SculptedClip Rig::Impl::sculptedClipOf(const scene::Animation& anim) {
  SculptedClip c;
  c.shot = anim;
  c.shot.gltf.clip = anim.gltf.scalesClip;
  c.shot.range = scene::gltfClipFrames(*anim.gltf.character, gltfClipIndex(anim, anim.gltf.scalesClip),
                                       anim.range.first, anim.fps);
  SkinnedShot skinned = skinGltfShot(c.shot);
  c.shot.perVertex = {"", c.shot.range.first, std::move(skinned.positions)};
  c.bindMaps = std::move(skinned.linear);
  for (int f = c.shot.range.first; f <= c.shot.range.last; ++f)
    c.transforms.push_back(evaluateTransform(anim.transform, f));
  return c;
}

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
    throw InputError("animation.range: last frame " + std::to_string(anim.range.last) + " is before first frame " +
                     std::to_string(anim.range.first));
  if (scene.cage.vertexCount() == 0) throw InputError("cage: has no vertices");
  if (!scene.cage.restPositions.allFinite()) throw InputError("cage: rest positions contain NaN or infinity");
  if (anim.gltf.empty()) validatePerVertex(anim.perVertex, anim.range, scene.cage.vertexCount());

  Rig rig;
  Impl& r = *rig.impl_;
  r.range = anim.range;
  r.fps = anim.fps;
  r.rest = scene.cage.restPositions;
  r.shot = anim;
  if (!anim.gltf.empty()) {
    if (anim.gltf.character->cage.vertexCount() != scene.cage.vertexCount())
      throw InputError("cage: the glTF character has " + std::to_string(anim.gltf.character->cage.vertexCount()) +
                       " vertices, the scene's cage " + std::to_string(scene.cage.vertexCount()));
    checkMemoryEstimate("skinning the glTF clip", estimateGltfShotBytes(anim));
    SkinnedShot skinned = skinGltfShot(anim);
    r.shot.perVertex = {"", r.range.first, std::move(skinned.positions)};
    r.bindMaps = std::move(skinned.linear);
    if (!anim.gltf.scalesClip.empty() && anim.gltf.scalesClip != anim.gltf.clip)
      r.sculpted = Impl::sculptedClipOf(anim);
  }
  r.zero = Points3d::Zero(r.rest.rows(), 3);
  double magnitude = r.rest.cwiseAbs().maxCoeff();
  for (const Points3d& p : r.shot.perVertex.positions) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  r.negligible = 1e-15 * std::max(magnitude, 1e-300);
  r.transforms.reserve(static_cast<std::size_t>(r.range.count()));
  for (int f = r.range.first; f <= r.range.last; ++f) {
    r.transforms.push_back(evaluateTransform(anim.transform, f));
    if (!r.transforms.back().matrix().allFinite())
      throw InputError("animation.transform: NaN or infinity at frame " + std::to_string(f));
  }

  LayerContext ctx{r.shot, r.rest, r.transforms, r.bindMapsOrNull()};
  const std::optional<LayerContext> sculptedCtx =
      r.sculpted ? std::optional<LayerContext>(r.sculptedContext()) : std::nullopt;
  if (sculptedCtx) ctx.sculpted = &*sculptedCtx;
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
      scene.animation.range.last != range.last || scene.cage.vertexCount() != rest.rows() || scene.animation.fps != fps)
    throw InputError(
        "recompileLayer: the scene's layers, shot or cage changed since the rig "
        "was compiled; compile it again");
  // The layer, and the animation it samples (a per-vertex sequence replaced
  // since the compile must still cover the shot).
  scene::ValidationScope scope;
  scope.cage = scope.output = false;
  scope.layer = static_cast<std::size_t>(layerIndex);
  scene::validateScene(scene, scope);
  // A glTF shot's base cages are the compiled ones; otherwise the scene's
  // animation is read as given (its per-vertex frames are the compiled ones).
  LayerContext ctx{bindMaps.empty() ? scene.animation : shot, rest, transforms, bindMapsOrNull()};
  const std::optional<LayerContext> sculptedCtx =
      sculpted ? std::optional<LayerContext>(sculptedContext()) : std::nullopt;
  if (sculptedCtx) ctx.sculpted = &*sculptedCtx;
  const std::size_t l = static_cast<std::size_t>(layerIndex);
  CompiledLayer fresh = compileLayer(scene.layers[l], layerIndex, ctx, &layers[l], edited);
  const CompiledLayer previous = std::exchange(layers[l], std::move(fresh));
  addEditorData(scene.layers[l], l, &previous);
}

void Rig::recompileLayer(const scene::Scene& scene, int layerIndex) { impl_->recompile(scene, layerIndex, nullptr); }

void Rig::recompileLayer(const scene::Scene& scene, int layerIndex,
                         std::span<const SceneInstanceIndex> editedInstances) {
  std::vector<int> edited;
  for (const SceneInstanceIndex i : editedInstances) edited.push_back(i.value());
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
const std::string& Rig::instanceName(int layer, EnabledInstanceIndex i) const {
  return impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i.value())].name;
}
int Rig::instanceFrame(int layer, EnabledInstanceIndex i) const {
  return impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i.value())].frame;
}
SceneInstanceIndex Rig::instanceSceneIndex(int layer, EnabledInstanceIndex i) const {
  return SceneInstanceIndex(
      impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i.value())].sceneIndex);
}
const PoseSpaceInfo& Rig::poseSpace(int layer) const { return impl_->layers[static_cast<std::size_t>(layer)].info; }
const LayerDiagnostics& Rig::diagnostics(int layer) const {
  return impl_->layers[static_cast<std::size_t>(layer)].diagnostics;
}

scene::WeightMode Rig::weightMode(int layer) const { return impl_->layers[static_cast<std::size_t>(layer)].weights; }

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
  return baseCageAt(impl_->shot.perVertex, impl_->rest, impl_->range.first + impl_->frameIndex(frame));
}
const Points3d& Rig::instanceCageDelta(int layer, EnabledInstanceIndex i) const {
  const CompiledInstance& ci =
      impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i.value())];
  return ci.cageDelta ? *ci.cageDelta : impl_->zero;
}
const Lattice* Rig::lattice(int layer) const { return impl_->layers[static_cast<std::size_t>(layer)].lattice.get(); }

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
  bindTerms.clear();
  for (std::size_t l = 0; l < r.layers.size(); ++l) {
    const CompiledLayer& L = r.layers[l];
    // A cage layer of a glTF shot holds bind-space deltas (docs/design.md §3.5).
    std::vector<Term>& into = !r.bindMaps.empty() && !L.lattice ? bindTerms : terms;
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
      if (maxAbs > r.negligible) into.push_back({1.0, delta});
      continue;
    }
    if (edited && !edited->otherLayers) continue;
    if (L.active.empty()) continue;
    layerAlphas(L, fi, alpha[l]);
    for (int k : L.active) {
      const CompiledInstance& ci = L.instances[static_cast<std::size_t>(k)];
      const double a = alpha[l][k];
      if (std::abs(a) * ci.maxAbs > r.negligible) into.push_back({a, ci.cageDelta->data()});
    }
  }
}

void Rig::Workspace::Scratch::compose(const Impl& r, int fi, Eigen::Ref<Points3d> worldCage) {
  const Points3d& base = baseCageAt(r.shot.perVertex, r.rest, r.range.first + fi);
  const std::size_t n = static_cast<std::size_t>(base.size());
  std::copy(base.data(), base.data() + n, local.data());
  addTerms(local.data(), n, terms);
  if (!bindTerms.empty()) {
    // Bind-space deltas ride the bones: each vertex's sum through its blended map at this frame.
    bindSum.setZero();
    addTerms(bindSum.data(), n, bindTerms);
    const LinearMaps& maps = r.bindMaps[static_cast<std::size_t>(fi)];
    for (Eigen::Index v = 0; v < local.rows(); ++v)
      local.row(v).noalias() += (Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(maps.row(v).data()) *
                                 bindSum.row(v).transpose())
                                    .transpose();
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

void Rig::evaluate(int frame, Workspace& ws, Eigen::Ref<Points3f> positions, Eigen::Ref<Points3f> normals) const {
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
bool Rig::hasPerVertexAnimation() const { return !impl_->shot.perVertex.empty(); }
bool Rig::hasBindSpace() const { return !impl_->bindMaps.empty(); }
const LinearMaps& Rig::bindMaps(int frame) const {
  assert(hasBindSpace());
  return impl_->bindMaps[static_cast<std::size_t>(impl_->frameIndex(frame))];
}

int Rig::carrierPointCount(int layer) const {
  const Lattice* lat = lattice(layer);
  return lat ? lat->pointCount() : cageVertexCount();
}

const Points3d& Rig::carrierOriginal(int layer, int frame) const {
  if (const Lattice* lat = lattice(layer)) return lat->restPoints;
  return baseCage(frame);
}

const Points3d& Rig::instanceCarrierDelta(int layer, EnabledInstanceIndex i) const {
  const CompiledInstance& ci =
      impl_->layers[static_cast<std::size_t>(layer)].instances[static_cast<std::size_t>(i.value())];
  if (ci.carrierDelta) return *ci.carrierDelta;
  return impl_->carrierZeros[static_cast<std::size_t>(layer)];
}

Points3d Rig::carrierDeltaOf(int layer, const scene::PoseInstance& instance) const {
  assert(instance.kind == scene::InstanceShape::Null || instance.shape.rows() == carrierPointCount(layer));
  const Impl& r = *impl_;
  if (r.sculpted)
    return carrierDeltaOfInstance(instance, lattice(layer), r.sculpted->shot.perVertex, r.rest, &r.sculpted->bindMaps);
  return carrierDeltaOfInstance(instance, lattice(layer), r.shot.perVertex, r.rest, r.bindMapsOrNull());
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
