#include "viewer/core/sculpt.h"

#include <algorithm>

#include "viewer/core/instance_edits.h"
#include "viewer/core/overlay_geometry.h"

// Where the artist is, picking and selection, the transform tool, and the
// Sculpt's part of undo.
namespace squashpose::viewer {

Sculpt::Sculpt(Document& document, FrameView& view, Status& status)
    : document_(document), view_(view), status_(status) {
  document_.setEditor(this);
}

Sculpt::~Sculpt() { document_.setEditor(nullptr); }

void Sculpt::reset() {
  activeLayer_ = 0;
  editPending_ = false;
  delta_ = {};
  tool_.cancel();
  selection_ = Selection{};
  evaluate();
}

void Sculpt::evaluate() {
  if (!document_.hasScene()) return;
  const int frame = view_.frame();
  Points3d& delta = delta_.get({document_.rigRevision(), activeLayer_, frame}, [&](Points3d& d) {
    if (editPending_) return;  // the sculpt stays what the artist made it
    // The sculpt starts from what the layer gives at this frame.
    d.resize(rig().carrierPointCount(activeLayer_), 3);
    auto& ws = *workspace_.get(document_.rigRevision(), [&](auto& w) { w = rig().makeWorkspace(); });
    rig().layerCarrierDelta(activeLayer_, frame, ws, d);
    ++deltaRevision_;
  });
  view_.evaluate({activeLayer_, &delta, editPending_ || tool_.active(), deltaRevision_});
  selection_.resize(view_.carrierPointCount());
}

void Sculpt::deltaChanged() { ++deltaRevision_; }

void Sculpt::backToTheRig() { delta_.forget(); }

// ------------------------------------------------------ where the artist is

void Sculpt::setActiveLayer(int layer) {
  if (!document_.hasScene() || layer < 0 || layer >= static_cast<int>(document_.scene().layers.size()) ||
      layer == activeLayer_)
    return;
  if (tool_.active()) cancelTransform();
  if (editPending_)
    document_.pushUndo(document_.snapshot(),
                       "leave the unstored sculpt of layer " + document_.scene().layers[activeLayer_].name);
  editPending_ = false;
  activeLayer_ = layer;
  evaluate();
}

const deformer::Lattice* Sculpt::activeLattice() const {
  if (!document_.hasScene() || activeLayer_ >= rig().layerCount()) return nullptr;
  return rig().lattice(activeLayer_);
}

bool Sculpt::setFrame(int frame) {
  if (!document_.hasScene()) return false;
  Timeline& timeline = view_.timeline();
  const int f = std::clamp(frame, timeline.first(), timeline.last());
  if (f == timeline.frame()) return false;
  if (tool_.active()) cancelTransform();
  if (editPending_)
    document_.pushUndo(document_.snapshot(), "leave the unstored sculpt at frame " + std::to_string(timeline.frame()));
  editPending_ = false;
  timeline.setFrame(f);
  evaluate();
  return true;
}

bool Sculpt::tick(double seconds) {
  view_.followMotion();
  Timeline& timeline = view_.timeline();
  if (!document_.hasScene() || !timeline.playing()) return false;
  const int before = timeline.frame();
  if (!timeline.tick(seconds)) return false;
  const int now = timeline.frame();
  timeline.setFrame(before);  // let setFrame do its bookkeeping
  return setFrame(now);
}

std::vector<int> Sculpt::instanceFrames() const {
  std::vector<int> frames;
  const scene::Scene& scene = document_.scene();
  if (!document_.hasScene() || activeLayer_ >= static_cast<int>(scene.layers.size())) return frames;
  for (const scene::PoseInstance& p : scene.layers[activeLayer_].instances) frames.push_back(p.frame);
  return frames;
}

// --------------------------------------------------------- carrier points

std::vector<PickablePoint> Sculpt::pickablePoints(const OrbitCamera& camera, const Viewport& viewport, bool xray,
                                                  bool deformed) {
  const Points3d& points = deformed || !document_.hasScene() ? view_.carrierWorld() : view_.undeformed().carrierWorld;
  const int n = static_cast<int>(points.rows());
  std::vector<PickablePoint> out(n);
  Points3d normals;
  const bool cull = !xray && !activeIsLattice();
  if (cull) {
    // Area-weighted vertex normals of the cage as drawn: a vertex whose faces
    // all look away is behind the object.
    normals = Points3d::Zero(n, 3);
    const cage::Cage& c = document_.scene().cage;
    int offset = 0;
    for (int f = 0; f < c.faceCount(); ++f) {
      const int k = c.faceVertexCounts[f];
      Eigen::Vector3d area = Eigen::Vector3d::Zero();
      for (int j = 0; j < k; ++j) {
        const Eigen::Vector3d a = points.row(c.faceVertexIndices[offset + j]);
        const Eigen::Vector3d b = points.row(c.faceVertexIndices[offset + (j + 1) % k]);
        area += a.cross(b);
      }
      for (int j = 0; j < k; ++j) normals.row(c.faceVertexIndices[offset + j]) += area.transpose();
      offset += k;
    }
  }
  const Eigen::Vector3d eye = camera.eye();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = points.row(i);
    const ScreenPoint s = camera.project(p, viewport);
    out[i].pixel = s.pixel;
    out[i].depth = s.depth;
    out[i].pickable = s.inFront;
    if (cull && normals.row(i).squaredNorm() > 0)
      out[i].pickable = out[i].pickable && normals.row(i).dot((eye - p).transpose()) > 0;
  }
  return out;
}

void Sculpt::changeSelection(const std::function<void(Selection&)>& change) {
  Selection after = selection_;
  change(after);
  if (after == selection_) return;
  document_.pushUndo(document_.snapshot(), "select", /*keepsScene=*/true);
  selection_ = std::move(after);
}

// -------------------------------------------------------------- transform

PivotContext Sculpt::pivotContext() const {
  PivotContext context;
  context.mode = pivot_.mode;
  context.cursor = pivot_.cursor;
  context.activePoint = selection_.active();
  context.up = Eigen::Vector3d::UnitY();  // scene space is Y-up (docs/scene-format.md)
  if (pivot_.mode == PivotMode::IndividualOrigins && document_.hasScene()) {
    const deformer::Lattice* lattice = rig().lattice(activeLayer_);
    context.edges = lattice ? latticeEdges(lattice->spec.points) : cageEdges(document_.scene().cage);
  }
  return context;
}

void Sculpt::beginTransform(TransformMode mode, const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                            const Viewport& viewport) {
  if (!document_.hasScene() || tool_.active()) return;
  if (selection_.empty()) {
    status_.message = kSelectFirst;
    return;
  }
  startSculpt();
  evaluate();
  tool_.begin(mode, selection_, view_.carrierWorld(), mouse, camera, viewport, proportional_, pivotContext());
  if (!tool_.active()) {
    if (!editPending_) backToTheRig();  // the sculpt may have started from the original
    status_.message = kSelectFirst;
    return;
  }
  editBeforeTransform_ = delta_.value();
  editPendingBeforeTransform_ = editPending_;
  transformStart_ = view_.carrierWorld();
  transformLinearInverse_ = rig().objectTransform(view_.frame()).linear().inverse();
}

void Sculpt::updateTransform() {
  if (!tool_.active()) return;
  // The world displacement from the start of the move, back to the
  // object-local carrier delta (the carrier is an affine image of it).
  delta_.value() = editBeforeTransform_ + (tool_.current() - transformStart_) * transformLinearInverse_.transpose();
  deltaChanged();
  evaluate();
}

void Sculpt::confirmTransform() {
  if (!tool_.active()) return;
  updateTransform();
  const std::string label = tool_.mode() == TransformMode::Grab    ? "grab"
                            : tool_.mode() == TransformMode::Scale ? "scale"
                                                                   : "rotate";
  proportional_.radius = tool_.proportional().radius;
  proportional_.enabled = tool_.proportional().enabled;
  tool_.confirm();
  // The undo step is the state before the move.
  EditState before = document_.snapshot();
  before.sculpt.editDelta = editBeforeTransform_;
  before.sculpt.editPending = editPendingBeforeTransform_;
  document_.pushUndo(std::move(before), label);
  editPending_ = true;
  document_.markChanged();
  deltaChanged();
  evaluate();
}

void Sculpt::cancelTransform() {
  if (!tool_.active()) return;
  tool_.cancel();
  delta_.value() = editBeforeTransform_;
  editPending_ = editPendingBeforeTransform_;
  // Nothing was pending: the frame shows the rig's shape again (the sculpt may
  // have started from the original).
  if (!editPending_) backToTheRig();
  deltaChanged();
  evaluate();
}

// ------------------------------------------------------- Document::Editor

SculptState Sculpt::state() const {
  SculptState s;
  s.activeLayer = activeLayer_;
  s.frame = view_.frame();
  s.editDelta = delta_.value();
  s.editPending = editPending_;
  s.selection = selection_;
  return s;
}

void Sculpt::edited(int activeLayer, bool keepSculpt) {
  activeLayer_ = activeLayer;
  if (!keepSculpt) editPending_ = false;
  backToTheRig();
  evaluate();
}

void Sculpt::shotChanged() { view_.followShotRange(); }

void Sculpt::restore(SculptState state) {
  const int layers = static_cast<int>(document_.scene().layers.size());
  activeLayer_ = std::clamp(state.activeLayer, 0, std::max(0, layers - 1));
  view_.timeline().stop();
  view_.timeline().setFrame(state.frame);
  editPending_ = false;
  backToTheRig();
  evaluate();  // resets the sculpt to the rig's, then the snapshot's sculpt goes back on top
  selection_ = std::move(state.selection);
  selection_.resize(view_.carrierPointCount());
  if (state.editPending && state.editDelta.rows() == view_.carrierPointCount()) {
    delta_.value() = std::move(state.editDelta);
    editPending_ = true;
    deltaChanged();
    evaluate();
  }
}

}  // namespace squashpose::viewer
