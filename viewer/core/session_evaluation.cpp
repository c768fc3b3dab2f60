#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "viewer/core/mesh_volume.h"
#include "viewer/core/session.h"
#include "viewer/core/session_caches.h"

// The current frame, evaluated through the Rig: the deformed cage (with the
// sculpt in progress), the display surface, the undeformed comparison and the
// volume curve.
namespace squashpose::viewer {

using session_detail::Clock;
using session_detail::kNaN;
using session_detail::msSince;

// --------------------------------------------------------------- compiling

bool Session::compileAll(std::string* error) {
  try {
    deformer::RigOptions options;
    options.buildRefiner = false;
    auto rig = std::make_unique<deformer::Rig>(deformer::Rig::compile(scene_, options));
    rig_ = std::move(rig);
    workspace_ = rig_->makeWorkspace();
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  invalidateRig();
  return true;
}

bool Session::resolveLayer(int layer, const std::vector<int>* edited, std::string* error) {
  try {
    if (edited)
      rig_->recompileLayer(scene_, layer, *edited);
    else
      rig_->recompileLayer(scene_, layer);
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  invalidateRig();
  return true;
}

void Session::invalidateRig() {
  ++rigVersion_;
  cageDirty_ = true;
  undeformedFrame_ = -1;
  const int frames = rig_ ? rig_->frames().count() : 0;
  volumeCurve_.assign(frames, kNaN);
  undeformedVolumes_.resize(frames, kNaN);
}

// ------------------------------------------------------------- evaluation

void Session::refreshFrameCache() {
  const int frame = timeline_.frame();
  if (!editPending_) {
    // The sculpt starts from what the layer gives at this frame.
    editDelta_.resize(rig_->carrierPointCount(activeLayer_), 3);
    rig_->layerCarrierDelta(activeLayer_, frame, *workspace_, editDelta_);
  }
  cachedFrame_ = frame;
  cachedLayer_ = activeLayer_;
  cachedRigVersion_ = rigVersion_;
  cageDirty_ = true;
}

// The carrier's world points: the (deformed) cage itself, or the active
// lattice at rest plus `carrierDelta`, placed by M(frame).
void Session::placeCarrier(int frame, const Points3d& carrierDelta, FrameOutput& out) const {
  if (rig_->lattice(activeLayer_)) {
    out.carrierWorld.resize(carrierDelta.rows(), 3);
    rig_->placeInWorld(frame, rig_->carrierOriginal(activeLayer_, frame) + carrierDelta, out.carrierWorld);
  } else {
    out.carrierWorld = out.worldCage;
  }
}

void Session::composeCage() {
  const int frame = timeline_.frame();
  output_.worldCage.resize(rig_->cageVertexCount(), 3);
  // Unedited, the frame is exactly the rig's; a sculpt in progress (stored
  // or not, or a move being previewed) replaces the active layer's share of it.
  if (editPending_ || tool_.active())
    rig_->evaluateEditedCage(frame, {activeLayer_, &editDelta_, true}, *workspace_, output_.worldCage);
  else
    rig_->evaluateCage(frame, *workspace_, output_.worldCage);
  placeCarrier(frame, editDelta_, output_);
  selection_.resize(carrierPointCount());
}

void Session::refine(FrameOutput& out) const {
  const int n = refiner_->outputVertexCount();
  if (out.positions.rows() != n) {
    out.positions.resize(n, 3);
    out.normals.resize(n, 3);
  }
  refiner_->evaluate(out.worldCage, out.positions, out.normals);
  ++out.positionsVersion;
}

void Session::refineCurrent() {
  refine(output_);
  const double undeformedVol = undeformedVolume(timeline_.frame());
  const double vol = meshVolume(output_.positions, triangles_);
  output_.volumeRatio = std::abs(undeformedVol) > 0 ? vol / undeformedVol : 1.0;
}

void Session::evaluate() {
  if (!rig_) return;
  const auto t0 = Clock::now();
  if (cachedFrame_ != timeline_.frame() || cachedLayer_ != activeLayer_ || cachedRigVersion_ != rigVersion_)
    refreshFrameCache();
  if (!cageDirty_) return;
  composeCage();
  refineCurrent();
  cageDirty_ = false;
  output_.evaluateMs = msSince(t0);
}

double Session::undeformedVolume(int frame) {
  Caches& c = *caches_;
  const int idx = frame - timeline_.first();
  if (idx < 0 || idx >= static_cast<int>(undeformedVolumes_.size())) return 0.0;
  if (!rig_->hasPerVertexAnimation()) {
    // The rest surface moved rigidly (or scaled) by M: its volume is det(M) times the rest's.
    if (c.restVolumeTopology != topologyVersion_) {
      Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(rig_->restCage(), p, n);
      c.restVolume = meshVolume(p, triangles_);
      c.restVolumeTopology = topologyVersion_;
    }
    return c.restVolume * rig_->objectTransform(frame).linear().determinant();
  }
  if (std::isnan(undeformedVolumes_[idx])) {
    Points3d cage(rig_->cageVertexCount(), 3);
    rig_->evaluateUndeformedCage(frame, cage);
    Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
    refiner_->evaluate(cage, p, n);
    undeformedVolumes_[idx] = meshVolume(p, triangles_);
  }
  return undeformedVolumes_[idx];
}

const FrameOutput& Session::undeformed() {
  const std::uint64_t key = rigVersion_ * 1000003ull + topologyVersion_ * 31ull + static_cast<std::uint64_t>(activeLayer_);
  if (rig_ && (undeformedFrame_ != timeline_.frame() || undeformedRig_ != key)) {
    const int frame = timeline_.frame();
    undeformed_.worldCage.resize(rig_->cageVertexCount(), 3);
    rig_->evaluateUndeformedCage(frame, undeformed_.worldCage);
    placeCarrier(frame, Points3d::Zero(rig_->carrierPointCount(activeLayer_), 3), undeformed_);
    refine(undeformed_);
    undeformed_.volumeRatio = 1.0;
    undeformed_.evaluateMs = output_.evaluateMs;
    undeformedFrame_ = frame;
    undeformedRig_ = key;
  }
  return undeformed_;
}

bool Session::advanceVolumeCurve(double budgetMs) {
  if (!rig_) return false;
  Caches& c = *caches_;
  if (!c.curveWorkspace || c.curveKey != rigVersion_) {
    c.curveWorkspace = rig_->makeWorkspace();
    c.curveKey = rigVersion_;
  }
  const auto t0 = Clock::now();
  for (int i = 0; i < static_cast<int>(volumeCurve_.size()); ++i) {
    if (!std::isnan(volumeCurve_[i])) continue;
    if (msSince(t0) > budgetMs) return true;
    const int frame = timeline_.first() + i;
    const int n = refiner_->outputVertexCount();
    c.curveCage.resize(rig_->cageVertexCount(), 3);
    rig_->evaluateCage(frame, *c.curveWorkspace, c.curveCage);
    c.curvePositions.resize(n, 3);
    c.curveNormals.resize(n, 3);
    refiner_->evaluate(c.curveCage, c.curvePositions, c.curveNormals);
    const double u = undeformedVolume(frame);
    volumeCurve_[i] = std::abs(u) > 0 ? meshVolume(c.curvePositions, triangles_) / u : 1.0;
  }
  return false;
}

}  // namespace squashpose::viewer
