#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/core/instance_edits.h"
#include "viewer/core/overlay_geometry.h"
#include "viewer/core/session.h"

// The session's edits: picking and selection, the transform tool, the
// instance list and layer edits, and the undo history over all of them.
namespace squashpose::viewer {

// --------------------------------------------------------- carrier points

std::vector<PickablePoint> Session::pickablePoints(const OrbitCamera& camera, const Viewport& viewport,
                                                   bool xray, bool deformed) {
  const Points3d& points = deformed || !rig_ ? output_.carrierWorld : undeformed().carrierWorld;
  const int n = static_cast<int>(points.rows());
  std::vector<PickablePoint> out(n);
  Points3d normals;
  const bool cull = !xray && !activeIsLattice();
  if (cull) {
    // Area-weighted vertex normals of the cage as drawn: a vertex whose faces
    // all look away is behind the object.
    normals = Points3d::Zero(n, 3);
    const cage::Cage& c = scene_.cage;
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

void Session::changeSelection(const std::function<void(Selection&)>& change) {
  Selection after = selection_;
  change(after);
  if (after == selection_) return;
  pushUndo("select");
  selection_ = std::move(after);
}

// -------------------------------------------------------------- transform

namespace {

/// What the artist is told when storing an instance moved a σ that follows
/// the suggestion: the falloff of every instance of the layer changed with it.
std::string sigmaChangeNote(bool following, double before, double after) {
  if (!following || std::abs(after - before) <= 1e-9 * std::max(1.0, std::abs(before))) return {};
  char note[200];
  std::snprintf(note, sizeof note,
                "; sigma follows the suggestion and moved %.3g -> %.3g, changing every instance's falloff "
                "(Pose space: lock sigma)",
                before, after);
  return note;
}

}  // namespace

PivotContext Session::pivotContext() const {
  PivotContext context;
  context.mode = pivot_.mode;
  context.cursor = pivot_.cursor;
  context.activePoint = selection_.active();
  context.up = Eigen::Vector3d::UnitY();  // scene space is Y-up (docs/scene-format.md)
  if (pivot_.mode == PivotMode::IndividualOrigins && rig_) {
    const deformer::Lattice* lattice = rig_->lattice(activeLayer_);
    context.edges = lattice ? latticeEdges(lattice->spec.points) : cageEdges(scene_.cage);
  }
  return context;
}

void Session::beginTransform(TransformMode mode, const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                             const Viewport& viewport) {
  if (!rig_ || tool_.active()) return;
  if (selection_.empty()) {
    message_ = "select points first (click, B, A)";
    return;
  }
  startSculpt();
  evaluate();
  tool_.begin(mode, selection_, output_.carrierWorld, mouse, camera, viewport, proportional_, pivotContext());
  if (!tool_.active()) {
    if (!editPending_) cachedRigVersion_ = ~0ull;  // back to the rig's shape
    message_ = "select points first (click, B, A)";
    return;
  }
  editBeforeTransform_ = editDelta_;
  editPendingBeforeTransform_ = editPending_;
  transformStart_ = output_.carrierWorld;
  transformLinearInverse_ = rig_->objectTransform(timeline_.frame()).linear().inverse();
}

void Session::updateTransform() {
  if (!tool_.active()) return;
  // The world displacement from the start of the move, back to the
  // object-local carrier delta (the carrier is an affine image of it).
  editDelta_ = editBeforeTransform_ +
               (tool_.current() - transformStart_) * transformLinearInverse_.transpose();
  cageDirty_ = true;
  evaluate();
}

void Session::confirmTransform() {
  if (!tool_.active()) return;
  updateTransform();
  const std::string label = tool_.mode() == TransformMode::Grab    ? "grab"
                            : tool_.mode() == TransformMode::Scale ? "scale"
                                                                   : "rotate";
  proportional_.radius = tool_.proportional().radius;
  proportional_.enabled = tool_.proportional().enabled;
  tool_.confirm();
  // The undo step is the state before the move.
  EditState before = snapshot();
  before.editDelta = editBeforeTransform_;
  before.editPending = editPendingBeforeTransform_;
  undo_.push(std::move(before), label);
  editPending_ = true;
  modified_ = true;
  autosaved_ = false;
  cageDirty_ = true;
  evaluate();
}

void Session::cancelTransform() {
  if (!tool_.active()) return;
  tool_.cancel();
  editDelta_ = editBeforeTransform_;
  editPending_ = editPendingBeforeTransform_;
  // Nothing was pending: the frame shows the rig's shape again (the sculpt may
  // have started from the original).
  if (!editPending_) cachedRigVersion_ = ~0ull;
  cageDirty_ = true;
  evaluate();
}

// --------------------------------------------------------- instance edits

bool Session::commitLayers(std::vector<scene::Layer> before, int layer,
                           const std::vector<int>* edited, const std::string& label) {
  std::string err;
  if (!resolveLayer(layer, edited, &err)) {
    scene_.layers = std::move(before);
    std::string ignored;
    resolveLayer(layer, nullptr, &ignored);
    error_ = label + " refused: " + err;
    evaluate();
    return false;
  }
  modified_ = true;
  autosaved_ = false;
  error_.clear();
  message_ = label;
  return true;
}

bool Session::storeInstance() {
  if (!rig_) return false;
  if (tool_.active()) confirmTransform();
  const EditState undoState = snapshot();
  startSculpt();
  evaluate();
  return addInstance(undoState, "store", [this](scene::Layer& layer, int frame) {
    return viewer::storeInstance(layer, frame, editDelta_, rig_->carrierOriginal(activeLayer_, frame));
  });
}

bool Session::storeNullInstance() {
  if (!rig_) return false;
  if (tool_.active()) cancelTransform();
  const EditState undoState = snapshot();
  return addInstance(undoState, "null",
                     [](scene::Layer& layer, int frame) { return viewer::storeNullInstance(layer, frame); });
}

bool Session::addInstance(const EditState& undoState, const std::string& verb,
                          const std::function<int(scene::Layer&, int frame)>& add) {
  const int frame = timeline_.frame();
  std::vector<scene::Layer> before = scene_.layers;
  scene::Layer& layer = scene_.layers[activeLayer_];
  const bool following = !layer.sigma;
  const double sigmaBefore = rig_->diagnostics(activeLayer_).sigma;
  const int index = add(layer, frame);
  const std::string label = verb + " " + layer.instances[index].name + " at frame " + std::to_string(frame);
  const std::vector<int> edited{index};
  if (!commitLayers(std::move(before), activeLayer_, &edited, label)) return false;
  undo_.push(undoState, label);
  message_ = label + sigmaChangeNote(following, sigmaBefore, rig_->diagnostics(activeLayer_).sigma);
  // What is shown now is what the re-solved layer gives at this frame.
  editPending_ = false;
  cachedRigVersion_ = ~0ull;
  evaluate();
  return true;
}

bool Session::editLayer(int layerIndex, const std::function<void(scene::Layer&)>& change,
                        const std::string& label) {
  if (!rig_ || layerIndex < 0 || layerIndex >= static_cast<int>(scene_.layers.size())) return false;
  const EditState undoState = snapshot();
  std::vector<scene::Layer> before = scene_.layers;
  change(scene_.layers[layerIndex]);
  if (!commitLayers(std::move(before), layerIndex, nullptr, label)) return false;
  if (!continuousBefore_) undo_.push(undoState, label);
  evaluate();
  return true;
}

bool Session::removeInstance(int sceneIndex) {
  if (!rig_ || sceneIndex < 0 ||
      sceneIndex >= static_cast<int>(scene_.layers[activeLayer_].instances.size()))
    return false;
  const std::string name = scene_.layers[activeLayer_].instances[sceneIndex].name;
  return editLayer(activeLayer_, [&](scene::Layer& l) { viewer::removeInstance(l, sceneIndex); },
                   "remove " + name);
}

bool Session::renameInstance(int sceneIndex, const std::string& name) {
  if (!rig_) return false;
  scene::Layer copy = scene_.layers[activeLayer_];
  if (auto err = viewer::renameInstance(copy, sceneIndex, name)) {
    error_ = *err;
    return false;
  }
  return editLayer(activeLayer_, [&](scene::Layer& l) { l = copy; }, "rename to " + name);
}

bool Session::retimeInstance(int sceneIndex, int frame) {
  if (!rig_) return false;
  scene::Layer copy = scene_.layers[activeLayer_];
  if (auto err = viewer::retimeInstance(copy, sceneIndex, frame, timeline_.first(), timeline_.last())) {
    error_ = *err;
    return false;
  }
  return editLayer(activeLayer_, [&](scene::Layer& l) { l = copy; },
                   "move " + copy.instances[sceneIndex].name + " to frame " + std::to_string(frame));
}

bool Session::setInstanceEnabled(int sceneIndex, bool enabled) {
  if (!rig_ || sceneIndex < 0 ||
      sceneIndex >= static_cast<int>(scene_.layers[activeLayer_].instances.size()))
    return false;
  const std::string name = scene_.layers[activeLayer_].instances[sceneIndex].name;
  return editLayer(activeLayer_,
                   [&](scene::Layer& l) { l.instances[sceneIndex].enabled = enabled; },
                   (enabled ? "enable " : "disable ") + name);
}

void Session::beginContinuousEdit(const std::string& label) {
  if (!rig_ || continuousBefore_) return;
  continuousBefore_ = snapshot();
  continuousLabel_ = label;
}

void Session::endContinuousEdit() {
  if (!continuousBefore_) return;
  // Only a drag that changed something is an undo step.
  if (modified_) undo_.push(std::move(*continuousBefore_), continuousLabel_);
  continuousBefore_.reset();
}

// ------------------------------------------------------------------- undo

EditState Session::snapshot() const {
  EditState s;
  s.layers = scene_.layers;
  s.channels = scene_.animation.channels;
  s.structureId = structureId_;
  s.activeLayer = activeLayer_;
  s.frame = timeline_.frame();
  s.editDelta = editDelta_;
  s.editPending = editPending_;
  s.selection = selection_;
  return s;
}

void Session::pushUndo(const std::string& label) { undo_.push(snapshot(), label); }

void Session::restore(EditState state) {
  // Another order of layers or other channels: the rig is compiled again.
  const bool structureChanged = state.structureId != structureId_;
  scene_.layers = std::move(state.layers);
  scene_.animation.channels = std::move(state.channels);
  structureId_ = state.structureId;
  activeLayer_ = std::clamp(state.activeLayer, 0, std::max(0, static_cast<int>(scene_.layers.size()) - 1));
  timeline_.stop();
  timeline_.setFrame(state.frame);
  std::string err;
  bool ok = true;
  if (structureChanged) {
    ok = compileAll(&err);
  } else {
    for (int l = 0; l < static_cast<int>(scene_.layers.size()) && ok; ++l) ok = resolveLayer(l, nullptr, &err);
  }
  if (!ok) error_ = "undo: " + err;  // cannot happen for states that solved before
  editPending_ = false;
  cachedRigVersion_ = ~0ull;
  evaluate();  // resets the sculpt to the rig's, then the snapshot's sculpt goes back on top
  selection_ = std::move(state.selection);
  selection_.resize(carrierPointCount());
  if (state.editPending && state.editDelta.rows() == carrierPointCount()) {
    editDelta_ = std::move(state.editDelta);
    editPending_ = true;
    cageDirty_ = true;
    evaluate();
  }
  modified_ = true;
  autosaved_ = false;
}

bool Session::undo() { return stepHistory(/*forward=*/false); }
bool Session::redo() { return stepHistory(/*forward=*/true); }

// Undo and redo differ only in the direction they walk the history: both put
// the current state on the other stack and restore the one they take off.
bool Session::stepHistory(bool forward) {
  if (!rig_ || !(forward ? undo_.canRedo() : undo_.canUndo())) return false;
  if (tool_.active()) cancelTransform();
  EditState current = snapshot();
  const std::string label = forward ? undo_.redo(current) : undo_.undo(current);
  restore(std::move(current));
  message_ = (forward ? "redo " : "undo ") + label;
  return true;
}
}  // namespace squashpose::viewer
