#include "viewer/core/frame_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "base/error.h"
#include "viewer/core/mesh_volume.h"

// The display surfaces, and the current frame evaluated through the Rig: the
// deformed cage (with the sculpt in progress), the display surface, the
// undeformed comparison and the volume curve.
namespace squashpose::viewer {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The surface the viewport draws: triangulated, at `level`, limit or not.
std::unique_ptr<subdiv::Refiner> displayRefiner(const cage::Cage& cage, int level, bool limit) {
  subdiv::RefinerOptions ro;
  ro.level = level;
  ro.limit = limit;
  ro.triangulate = true;
  return std::make_unique<subdiv::Refiner>(cage, ro);
}

std::vector<std::uint32_t> trianglesOf(const subdiv::Refiner& refiner) {
  return {refiner.outputFaceIndices().begin(), refiner.outputFaceIndices().end()};
}

}  // namespace

FrameView::FrameView(Document& document, Status& status) : document_(document), status_(status) {}
FrameView::~FrameView() = default;

// ------------------------------------------------------------ a new scene

FrameView::Surface FrameView::prepare(const scene::Scene& scene) const {
  Surface surface;
  surface.display = display_;
  surface.display.level = std::clamp(scene.output.viewportLevel.value_or(scene.output.level), 0, 5);
  surface.display.limit = scene.output.limit;
  surface.refiner = displayRefiner(scene.cage, surface.display.level, surface.display.limit);
  return surface;
}

void FrameView::adopt(Surface surface) {
  forgetMovingSurface();
  refiner_ = std::move(surface.refiner);
  display_ = surface.display;
  triangles_ = trianglesOf(*refiner_);
  ++surfaceRevision_;
  const scene::FrameRange shot = rig().frames();
  timeline_.setRange(shot.first, shot.last, rig().fps());
  timeline_.stop();
  timeline_.setFrame(shot.first);
  lastEdit_ = {};
}

void FrameView::followShotRange() {
  const scene::FrameRange shot = rig().frames();
  const int frame = std::clamp(timeline_.frame(), shot.first, shot.last);
  timeline_.setRange(shot.first, shot.last, rig().fps());
  timeline_.setFrame(frame);
}

// ---------------------------------------------------------------- display

bool FrameView::setDisplay(const DisplaySettings& display, bool keepInScene) {
  if (!document_.hasScene()) return false;
  DisplaySettings d = display;
  d.level = std::clamp(d.level, 0, 5);
  try {
    auto refiner = displayRefiner(document_.scene().cage, d.level, d.limit);
    forgetMovingSurface();
    refiner_ = std::move(refiner);
  } catch (const InputError& e) {
    status_.error = e.what();
    return false;
  }
  display_ = d;
  if (keepInScene) document_.setViewportLevel(d.level);
  triangles_ = trianglesOf(*refiner_);
  surfaceChanged();
  return true;
}

void FrameView::setMotionPolicy(MotionPolicy policy, int movingLevel) {
  const int level = std::clamp(movingLevel, 0, 5);
  if (policy == display_.whileMoving && level == display_.movingLevel) return;
  const bool wasLowered = lowered_;
  forgetMovingSurface();
  display_.whileMoving = policy;
  display_.movingLevel = level;
  if (wasLowered) surfaceChanged();
  followMotion();
}

void FrameView::forgetMovingSurface() {
  // While lowered the display surface is the parked one: bring it back first.
  if (lowered_) {
    std::swap(refiner_, parkedRefiner_);
    std::swap(triangles_, parkedTriangles_);
    lowered_ = false;
  }
  parkedRefiner_.reset();
  parkedTriangles_.clear();
}

void FrameView::followMotion() {
  if (!document_.hasScene()) return;
  const bool lower =
      timeline_.moving() && display_.whileMoving == MotionPolicy::LowerLevel && display_.movingLevel < display_.level;
  if (lower == lowered_) return;
  if (!parkedRefiner_) {
    try {
      parkedRefiner_ = displayRefiner(document_.scene().cage, display_.movingLevel, display_.limit);
    } catch (const InputError& e) {
      status_.error = e.what();
      return;
    }
    parkedTriangles_ = trianglesOf(*parkedRefiner_);
  }
  std::swap(refiner_, parkedRefiner_);
  std::swap(triangles_, parkedTriangles_);
  lowered_ = lower;
  surfaceChanged();
}

void FrameView::surfaceChanged() {
  ++surfaceRevision_;
  evaluate(lastEdit_);
}

// ------------------------------------------------------------- evaluation

deformer::Rig::Workspace& FrameView::workspace() {
  return *workspace_.get(document_.rigRevision(), [&](auto& ws) { ws = rig().makeWorkspace(); });
}

// The carrier's world points: the (deformed) cage itself, or the active
// lattice at rest plus `carrierDelta`, placed by M(frame).
void FrameView::placeCarrier(int frame, const Points3d& carrierDelta, FrameOutput& out) const {
  if (rig().lattice(lastEdit_.layer)) {
    out.carrierWorld.resize(carrierDelta.rows(), 3);
    rig().placeInWorld(frame, rig().carrierOriginal(lastEdit_.layer, frame) + carrierDelta, out.carrierWorld);
  } else {
    out.carrierWorld = out.worldCage;
  }
}

void FrameView::composeCage(FrameOutput& out) {
  const int frame = timeline_.frame();
  out.worldCage.resize(rig().cageVertexCount(), 3);
  // Unedited, the frame is exactly the rig's; a sculpt in progress (stored
  // or not, or a move being previewed) replaces the active layer's share of it.
  if (lastEdit_.replacesLayer)
    rig().evaluateEditedCage(frame, {lastEdit_.layer, lastEdit_.delta, true}, workspace(), out.worldCage);
  else
    rig().evaluateCage(frame, workspace(), out.worldCage);
  placeCarrier(frame, *lastEdit_.delta, out);
}

void FrameView::refine(FrameOutput& out) const {
  const int n = refiner_->outputVertexCount();
  if (out.positions.rows() != n) {
    out.positions.resize(n, 3);
    out.normals.resize(n, 3);
  }
  refiner_->evaluate(out.worldCage, out.positions, out.normals);
  ++out.positionsVersion;
}

void FrameView::evaluate(const CarrierEdit& edit) {
  lastEdit_ = edit;
  if (!ready()) return;
  const auto key = std::make_tuple(document_.rigRevision(), surfaceRevision_, edit.layer, timeline_.frame(),
                                   edit.revision, edit.replacesLayer);
  output_.get(key, [&](FrameOutput& out) {
    const auto t0 = Clock::now();
    composeCage(out);
    refine(out);
    const double undeformedVol = undeformedVolume(timeline_.frame());
    const double vol = meshVolume(out.positions, triangles_);
    out.volumeRatio = std::abs(undeformedVol) > 0 ? vol / undeformedVol : 1.0;
    out.evaluateMs = msSince(t0);
  });
}

std::vector<double>& FrameView::undeformedVolumes() {
  return undeformedVolumes_.get(surfaceRevision_,
                                [&](std::vector<double>& v) { v.assign(rig().frames().count(), kNaN); });
}

double FrameView::undeformedVolume(int frame) {
  std::vector<double>& volumes = undeformedVolumes();
  const int idx = frame - timeline_.first();
  if (idx < 0 || idx >= static_cast<int>(volumes.size())) return 0.0;
  if (!rig().hasPerVertexAnimation()) {
    // The rest surface moved rigidly (or scaled) by M: its volume is det(M) times the rest's.
    const double rest = restVolume_.get(surfaceRevision_, [&](double& v) {
      Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(rig().restCage(), p, n);
      v = meshVolume(p, triangles_);
    });
    return rest * rig().objectTransform(frame).linear().determinant();
  }
  if (std::isnan(volumes[idx])) {
    Points3d cage(rig().cageVertexCount(), 3);
    rig().evaluateUndeformedCage(frame, cage);
    Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
    refiner_->evaluate(cage, p, n);
    volumes[idx] = meshVolume(p, triangles_);
  }
  return volumes[idx];
}

const FrameOutput& FrameView::undeformed() {
  if (!ready()) return undeformed_.value();
  const int frame = timeline_.frame();
  const RigFrame key{document_.rigRevision(), surfaceRevision_, lastEdit_.layer, frame};
  return undeformed_.get(key, [&](FrameOutput& out) {
    out.worldCage.resize(rig().cageVertexCount(), 3);
    rig().evaluateUndeformedCage(frame, out.worldCage);
    placeCarrier(frame, Points3d::Zero(rig().carrierPointCount(lastEdit_.layer), 3), out);
    refine(out);
    out.volumeRatio = 1.0;
    out.evaluateMs = output().evaluateMs;
  });
}

std::vector<double>& FrameView::volumes() {
  if (!document_.hasScene()) return volumeCurve_.value();
  return volumeCurve_.get({document_.rigRevision(), surfaceRevision_},
                          [&](std::vector<double>& v) { v.assign(rig().frames().count(), kNaN); });
}

bool FrameView::advanceVolumeCurve(double budgetMs) {
  if (!document_.hasScene()) return false;
  std::vector<double>& curve = volumes();
  deformer::Rig::Workspace& ws =
      *curveWorkspace_.get(document_.rigRevision(), [&](auto& w) { w = rig().makeWorkspace(); });
  const auto t0 = Clock::now();
  for (int i = 0; i < static_cast<int>(curve.size()); ++i) {
    if (!std::isnan(curve[i])) continue;
    if (msSince(t0) > budgetMs) return true;
    const int frame = timeline_.first() + i;
    const int n = refiner_->outputVertexCount();
    curveCage_.resize(rig().cageVertexCount(), 3);
    rig().evaluateCage(frame, ws, curveCage_);
    curvePositions_.resize(n, 3);
    curveNormals_.resize(n, 3);
    refiner_->evaluate(curveCage_, curvePositions_, curveNormals_);
    const double u = undeformedVolume(frame);
    curve[i] = std::abs(u) > 0 ? meshVolume(curvePositions_, triangles_) / u : 1.0;
  }
  return false;
}

}  // namespace squashpose::viewer
