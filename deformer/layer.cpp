#include "deformer/layer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/error.h"
#include "base/memory_limit.h"
#include "base/number_text.h"
#include "deformer/per_vertex.h"
#include "deformer/weight_mode.h"

namespace squashpose::deformer {
namespace {

bool sameLatticeSpec(const scene::LatticeSpec& a, const scene::LatticeSpec& b) {
  return a.points == b.points && a.padding == b.padding && a.basis == b.basis;
}

/// Where messages about the layer point: `layers[2] "squash"`.
std::string layerWhere(const scene::Layer& layer, int layerIndex) {
  return "layers[" + std::to_string(layerIndex) + "] \"" + layer.name + "\"";
}

void checkRbfParameters(const scene::Layer& layer, const std::string& where) {
  if (layer.sigma && !(*layer.sigma > 0 && std::isfinite(*layer.sigma)))
    throw InputError(where + ": sigma must be > 0, got " + readableNumber(*layer.sigma));
  if (!(layer.lambda >= 0 && std::isfinite(layer.lambda)))
    throw InputError(where + ": lambda must be >= 0, got " + readableNumber(layer.lambda));
}

void compilePoseSpace(const scene::Layer& layer, const LayerContext& ctx, const std::string& where,
                      CompiledLayer& out) {
  std::vector<int> instanceFrames;
  for (const scene::PoseInstance& inst : layer.instances)
    if (inst.enabled) instanceFrames.push_back(inst.frame);
  if (ctx.sculpted) {
    // Instances from another clip: its poses and scales, this shot's poses divided by the same scales.
    const LayerContext& on = *ctx.sculpted;
    PoseTrack sculpted = computePoseTrack(layer.poseSpace, on.transforms, on.animation, on.rest, instanceFrames, where);
    scene::PoseSpaceSpec fixed = layer.poseSpace;
    fixed.normalisation = scene::Normalisation::Explicit;
    fixed.scales.assign(sculpted.scales.data(), sculpted.scales.data() + sculpted.scales.size());
    PoseTrack track = computePoseTrack(fixed, ctx.transforms, ctx.animation, ctx.rest, instanceFrames, where);
    out.info.dimensionNames = std::move(track.names);
    out.info.scales = track.scales;
    out.raw = std::move(track.raw);
    out.normalised = std::move(track.normalised);
    out.instancePoses = std::move(sculpted.normalised);
    out.instanceFirstFrame = on.animation.range.first;
    out.diagnostics.warnings = std::move(sculpted.warnings);
    return;
  }
  PoseTrack track = computePoseTrack(layer.poseSpace, ctx.transforms, ctx.animation, ctx.rest, instanceFrames, where);
  out.info.dimensionNames = std::move(track.names);
  out.info.scales = track.scales;
  out.raw = std::move(track.raw);
  out.normalised = std::move(track.normalised);
  out.instancePoses = out.normalised;
  out.instanceFirstFrame = ctx.animation.range.first;
  out.diagnostics.warnings = std::move(track.warnings);
}

/// Lattice: the carrier's rest shape, and the map of its deltas onto the cage;
/// the previous compile's when its spec is unchanged.
void compileLattice(const scene::Layer& layer, const LayerContext& ctx, const std::string& where,
                    const CompiledLayer* previous, CompiledLayer& out) {
  if (layer.carrier != scene::CarrierKind::Lattice) return;
  if (previous && previous->lattice && sameLatticeSpec(previous->lattice->spec, layer.lattice))
    out.lattice = previous->lattice;
  else
    out.lattice = std::make_shared<const Lattice>(buildLattice(ctx.rest, layer.lattice, where));
}

/// Matches the instances being compiled with the previous compile's, each
/// previous instance at most once (see layer.h for the rule).
class InstanceReuse {
 public:
  InstanceReuse(const CompiledLayer* previous, const std::vector<int>* edited, scene::CarrierKind carrier)
      : previous_(previous),
        edited_(edited),
        carrier_(carrier),
        used_(previous ? previous->instances.size() : 0, false) {}

  /// The index in previous->instances whose deltas `ci` keeps, or -1.
  int match(const CompiledInstance& ci) {
    if (!previous_ || !edited_ || previous_->carrier != carrier_ ||
        std::find(edited_->begin(), edited_->end(), ci.sceneIndex) != edited_->end())
      return -1;
    for (std::size_t p = 0; p < previous_->instances.size(); ++p) {
      const CompiledInstance& old = previous_->instances[p];
      if (used_[p] || old.name != ci.name || old.frame != ci.frame || old.kind != ci.kind ||
          old.shapeRows != ci.shapeRows || !old.carrierDelta)
        continue;
      used_[p] = true;
      return static_cast<int>(p);
    }
    return -1;
  }

 private:
  const CompiledLayer* previous_;
  const std::vector<int>* edited_;
  scene::CarrierKind carrier_;
  std::vector<bool> used_;
};

/// The enabled instances, checked, and for each the previous instance whose
/// deltas it keeps (-1: none). Their poses are recomputed from the current
/// animation and pose space, never taken from anywhere stored.
struct GatheredInstances {
  std::vector<int> reuseFrom;  ///< per compiled instance: index into previous->instances, or -1
  std::vector<RbfLabel> labels;
};

GatheredInstances gatherInstances(const scene::Layer& layer, const LayerContext& ctx, const std::string& where,
                                  InstanceReuse& reuse, CompiledLayer& out) {
  const scene::FrameRange range = ctx.instances().animation.range;
  const Eigen::Index dofs = out.lattice ? out.lattice->pointCount() : ctx.rest.rows();
  const char* dofWhat = out.lattice ? "lattice points" : "cage vertices";
  GatheredInstances g;
  for (std::size_t i = 0; i < layer.instances.size(); ++i) {
    const scene::PoseInstance& inst = layer.instances[i];
    if (!inst.enabled) continue;
    const std::string iwhere = where + ": instances[" + std::to_string(i) + "] \"" + inst.name + "\"";
    if (inst.frame < range.first || inst.frame > range.last)
      throw InputError(iwhere + ": frame " + std::to_string(inst.frame) + " is outside the shot (" +
                       std::to_string(range.first) + ".." + std::to_string(range.last) + ")");
    CompiledInstance ci;
    ci.sceneIndex = static_cast<int>(i);
    ci.name = inst.name;
    ci.frame = inst.frame;
    ci.kind = inst.kind;
    ci.shapeRows = inst.shape.rows();
    int from = -1;
    if (inst.kind != scene::InstanceShape::Null) {
      if (inst.shape.rows() != dofs)
        throw InputError(iwhere + ": " + (inst.kind == scene::InstanceShape::Sculpt ? "sculpt" : "delta") + " has " +
                         std::to_string(inst.shape.rows()) + " rows, the carrier has " + std::to_string(dofs) + " " +
                         dofWhat);
      from = reuse.match(ci);
      // A reused delta's shape was checked when it was compiled; reading every
      // shape again would cost more than the whole edit.
      if (from < 0 && !inst.shape.allFinite()) throw InputError(iwhere + ": shape contains NaN or infinity");
      if (from < 0 && ctx.instances().bindMaps && !out.lattice) {
        const std::string refusal =
            bindSpaceRefusal(inst, ctx.instances().animation.perVertex, *ctx.instances().bindMaps);
        if (!refusal.empty()) throw InputError(iwhere + ": " + refusal);
      }
    }
    g.reuseFrom.push_back(from);
    out.instances.push_back(std::move(ci));
    g.labels.push_back({static_cast<int>(i), inst.name, inst.frame});
  }
  return g;
}

/// The RBF over the instances' normalised poses, σ as given or suggested, and
/// the warnings its numbers call for.
void solveRbf(const scene::Layer& layer, const LayerContext&, const std::string& where,
              const std::vector<RbfLabel>& labels, CompiledLayer& out) {
  const Eigen::Index n = static_cast<Eigen::Index>(out.instances.size());
  // The RBF's n x n matrices (distances, system, factor, inverse and their
  // copies, the coincidence table): about 64 bytes per pair of instances.
  const auto count = static_cast<std::uint64_t>(n);
  checkMemoryEstimate(where + ": the RBF of " + std::to_string(n) + " instances", saturatingMulAdd(count * count, 64));
  Eigen::MatrixXd poses(n, out.normalised.cols());
  for (Eigen::Index k = 0; k < n; ++k)
    poses.row(k) = out.instancePoses.row(out.instances[static_cast<std::size_t>(k)].frame - out.instanceFirstFrame);

  LayerDiagnostics& diag = out.diagnostics;
  diag.suggestedSigma = suggestSigma(poses);
  if (layer.poseSpace.normalisation == scene::Normalisation::Instances)
    diag.suggestedSigma *= kInstanceUnitsSigmaFactor;
  diag.sigma = layer.sigma.value_or(diag.suggestedSigma);
  out.rbf = GaussianRbf(poses, diag.sigma, layer.lambda, labels, where);
  diag.conditionEstimate = out.rbf.conditionEstimate();
  diag.poseDistances = out.rbf.distances();
  std::vector<std::string> names;
  std::vector<int> frames;
  for (const CompiledInstance& ci : out.instances) {
    names.push_back(ci.name);
    frames.push_back(ci.frame);
  }
  diag.tooClose = tooCloseWarnings(names, frames, diag.poseDistances, diag.sigma);
  if (out.rbf.conditionEstimate() > 1e8)
    diag.warnings.push_back(where + ": the RBF system is ill-conditioned (condition ~" +
                            readableNumber(out.rbf.conditionEstimate()) +
                            "), so the deformation between instances may overshoot: set lambda > 0, reduce sigma, "
                            "or remove instances with nearly the same pose");
  if (layer.sigma && n >= 2) {
    const double ratio = *layer.sigma / diag.suggestedSigma;
    if (ratio > 10 || ratio < 0.1)
      diag.warnings.push_back(where + ": sigma " + readableNumber(*layer.sigma) + " is far from the suggested " +
                              readableNumber(diag.suggestedSigma) +
                              (ratio > 10 ? " (every instance will bleed into every frame)"
                                          : " (each instance will act only at its own frame)"));
  }
}

/// Every non-null instance's carrier and cage deltas, kept from `previous`
/// where gatherInstances matched them. Nothing here throws an InputError, so
/// reuse cannot leave a half state.
void compileDeltas(const scene::Layer& layer, const LayerContext& ctx, const CompiledLayer* previous,
                   const std::vector<int>& reuseFrom, CompiledLayer& out) {
  const bool latticeReused = previous && out.lattice && previous->lattice == out.lattice;
  for (std::size_t k = 0; k < out.instances.size(); ++k) {
    CompiledInstance& ci = out.instances[k];
    if (ci.kind == scene::InstanceShape::Null) continue;
    const scene::PoseInstance& inst = layer.instances[static_cast<std::size_t>(ci.sceneIndex)];
    if (reuseFrom[k] >= 0) {
      const CompiledInstance& old = previous->instances[static_cast<std::size_t>(reuseFrom[k])];
      ci.carrierDelta = old.carrierDelta;
      if (!out.lattice || latticeReused) {
        ci.cageDelta = old.cageDelta;
        ci.maxAbs = old.maxAbs;
      }
    }
    if (!ci.carrierDelta)
      ci.carrierDelta = std::make_shared<const Points3d>(carrierDeltaOfInstance(
          inst, out.lattice.get(), ctx.instances().animation.perVertex, ctx.rest, ctx.instances().bindMaps));
    if (!ci.cageDelta) {
      ci.maxAbs = -1;  // computed below
      // A lattice delta maps onto the cage through the rest-cage weights; with
      // per-vertex animation the same mapped delta is added to every frame's base.
      ci.cageDelta = out.lattice ? std::make_shared<const Points3d>(applyLattice(*out.lattice, *ci.carrierDelta))
                                 : ci.carrierDelta;
    }
    if (ci.maxAbs < 0) ci.maxAbs = ci.cageDelta->cwiseAbs().maxCoeff();
    out.active.push_back(static_cast<int>(k));
  }
}

/// Grows the last span of `spans` by `frame` when it ends the frame before,
/// else starts a new one; the span keeps the weight farthest out (`farther`).
void extendSpans(std::vector<FrameSpan>& spans, int frame, double weight, const std::string& instance,
                 bool (*farther)(double, double)) {
  if (spans.empty() || spans.back().last != frame - 1) {
    spans.push_back({frame, frame, frame, weight, instance});
    return;
  }
  FrameSpan& s = spans.back();
  s.last = frame;
  if (farther(weight, s.peakWeight)) {
    s.peakFrame = frame;
    s.peakWeight = weight;
    s.instance = instance;
  }
}

bool largerMagnitude(double a, double b) { return std::abs(a) > std::abs(b); }
/// How far a weight is outside [0, 1].
double overshootOf(double w) { return w < 0 ? -w : w > 1 ? w - 1 : 0.0; }
bool largerOvershoot(double a, double b) { return overshootOf(a) > overshootOf(b); }

/// The recurrences from each instance's spans of strong weight: every span
/// but the one holding the instance's own frame.
void keepRecurrences(const CompiledLayer& layer, std::vector<std::vector<FrameSpan>>& strong, LayerDiagnostics& d) {
  for (std::size_t k = 0; k < layer.instances.size(); ++k) {
    const CompiledInstance& ci = layer.instances[k];
    if (ci.kind == scene::InstanceShape::Null) continue;
    Recurrence r{ci.sceneIndex, ci.name, ci.frame, {}};
    for (FrameSpan& s : strong[k])
      if (ci.frame < s.first || ci.frame > s.last) r.spans.push_back(std::move(s));
    if (!r.spans.empty()) d.recurrences.push_back(std::move(r));
  }
}

/// Over every frame of the shot: the range of the layer's weights as used and
/// as solved, where the sculpts act strongly (LayerDiagnostics::recurrences)
/// and where exact weights overshoot.
void measureWeights(CompiledLayer& layer, int firstFrame) {
  const Eigen::Index n = static_cast<Eigen::Index>(layer.instances.size());
  if (n == 0) return;
  LayerDiagnostics& d = layer.diagnostics;
  d.weightMin = d.exactWeightMin = std::numeric_limits<double>::infinity();
  d.weightMax = d.exactWeightMax = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<FrameSpan>> strong(static_cast<std::size_t>(n));
  Eigen::VectorXd used(n), exact(n);
  for (Eigen::Index f = 0; f < layer.normalised.rows(); ++f) {
    const int frame = firstFrame + static_cast<int>(f);
    layer.rbf.alphas(layer.normalised.row(f).data(), exact);
    layerAlphas(layer, f, used);
    d.exactWeightMin = std::min(d.exactWeightMin, exact.minCoeff());
    d.exactWeightMax = std::max(d.exactWeightMax, exact.maxCoeff());
    d.weightMin = std::min(d.weightMin, used.minCoeff());
    d.weightMax = std::max(d.weightMax, used.maxCoeff());
    // The sculpts acting together count: two stretches at 0.4 each are most
    // of a stretch. The frame goes to the one with the largest weight.
    Eigen::Index worst = 0, dominant = -1;
    double together = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (layer.instances[static_cast<std::size_t>(k)].kind != scene::InstanceShape::Null) {
        together += std::abs(used[k]);
        if (dominant < 0 || std::abs(used[k]) > std::abs(used[dominant])) dominant = k;
      }
      if (overshootOf(exact[k]) > overshootOf(exact[worst])) worst = k;
    }
    if (dominant >= 0 && together >= kActsStrongly)
      extendSpans(strong[static_cast<std::size_t>(dominant)], frame, together, "", largerMagnitude);
    if (overshootOf(exact[worst]) > kWeightSlack)
      extendSpans(d.overshoots, frame, exact[worst], layer.instances[static_cast<std::size_t>(worst)].name,
                  largerOvershoot);
  }
  keepRecurrences(layer, strong, d);
}

}  // namespace

void layerAlphas(const CompiledLayer& layer, Eigen::Index frameIndex, Eigen::Ref<Eigen::VectorXd> out) {
  layer.rbf.alphas(layer.normalised.row(frameIndex).data(), out);
  applyWeightMode(layer.weights, out);
}

namespace {

/// Vertex v's blended linear map at the frame.
Eigen::Matrix3d linearMapOf(const LinearMaps& maps, Eigen::Index v) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(maps.row(v).data());
}

/// A map is refused when its determinant is below 1e-12 of its scale cubed
/// (the scale: its Frobenius norm / √3, 1 for a rotation): relative, so a
/// character modelled in millimetres is judged as one modelled in metres.
bool invertible(const Eigen::Matrix3d& m) {
  const double scale = m.norm() / std::sqrt(3.0);
  return scale > 0 && std::abs(m.determinant()) > 1e-12 * scale * scale * scale;
}

const LinearMaps& mapsAt(const std::vector<LinearMaps>& bindMaps, const scene::PerVertexAnimation& perVertex,
                         int frame) {
  return bindMaps[static_cast<std::size_t>(frame - perVertex.firstFrame)];
}

}  // namespace

std::string bindSpaceRefusal(const scene::PoseInstance& instance, const scene::PerVertexAnimation& perVertex,
                             const std::vector<LinearMaps>& bindMaps) {
  if (instance.kind != scene::InstanceShape::Sculpt) return "";
  const Points3d& base = perVertex.positions[static_cast<std::size_t>(instance.frame - perVertex.firstFrame)];
  const LinearMaps& maps = mapsAt(bindMaps, perVertex, instance.frame);
  std::vector<Eigen::Index> bad;
  for (Eigen::Index v = 0; v < base.rows(); ++v)
    if (instance.shape.row(v) != base.row(v) && !invertible(linearMapOf(maps, v))) bad.push_back(v);
  if (bad.empty()) return "";
  std::string list;
  for (std::size_t i = 0; i < bad.size() && i < 8; ++i) list += (i ? ", " : "") + std::to_string(bad[i]);
  if (bad.size() > 8) list += ", ...";
  return "at frame " + std::to_string(instance.frame) + " the skinning of " + std::to_string(bad.size()) +
         " sculpted vertices (" + list +
         ") flattens space (their blended joint matrices cannot be inverted), so the sculpt cannot be "
         "stored in bind space: sculpt at another frame, or leave those vertices unmoved";
}

Points3d carrierDeltaOfInstance(const scene::PoseInstance& instance, const Lattice* lattice,
                                const scene::PerVertexAnimation& perVertex, const Points3d& rest,
                                const std::vector<LinearMaps>* bindMaps) {
  switch (instance.kind) {
    case scene::InstanceShape::Delta:
      return instance.shape;
    case scene::InstanceShape::Sculpt: {
      if (lattice) return instance.shape - lattice->restPoints;
      Points3d delta = instance.shape - baseCageAt(perVertex, rest, instance.frame);
      if (!bindMaps) return delta;
      const LinearMaps& maps = mapsAt(*bindMaps, perVertex, instance.frame);
      for (Eigen::Index v = 0; v < delta.rows(); ++v)
        if (delta.row(v).squaredNorm() != 0.0)
          delta.row(v) = linearMapOf(maps, v).partialPivLu().solve(delta.row(v).transpose()).transpose();
      return delta;
    }
    case scene::InstanceShape::Null:
      break;
  }
  return Points3d::Zero(lattice ? lattice->pointCount() : rest.rows(), 3);
}

CompiledLayer compileLayer(const scene::Layer& layer, int layerIndex, const LayerContext& ctx,
                           const CompiledLayer* previous, const std::vector<int>* edited) {
  const std::string where = layerWhere(layer, layerIndex);
  CompiledLayer out;
  out.name = layer.name;
  out.enabled = layer.enabled;
  out.carrier = layer.carrier;
  out.weights = layer.weights;
  out.diagnostics.label = where;
  // A disabled layer contributes nothing and is not checked, so that switching a
  // broken layer off is a way to get the rest of the shot working.
  if (!layer.enabled) return out;

  checkRbfParameters(layer, where);
  compilePoseSpace(layer, ctx, where, out);
  compileLattice(layer, ctx, where, previous, out);
  InstanceReuse reuse(previous, edited, out.carrier);
  const GatheredInstances gathered = gatherInstances(layer, ctx, where, reuse, out);
  solveRbf(layer, ctx, where, gathered.labels, out);
  measureWeights(out, ctx.animation.range.first);
  compileDeltas(layer, ctx, previous, gathered.reuseFrom, out);
  return out;
}

}  // namespace squashpose::deformer
