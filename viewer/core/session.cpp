#include "viewer/core/session.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "base/error.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"
#include "scene/starter_scene.h"
#include "viewer/core/instance_edits.h"
#include "viewer/core/mesh_volume.h"

namespace squashpose::viewer {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

struct Session::Caches {
  // Carrier deltas of the active layer's enabled instances, in rig order.
  std::uint64_t deltasKey = ~0ull;
  int deltasLayer = -1;
  std::vector<Points3d> activeCarrierDeltas;

  std::uint64_t pathKey = ~0ull;
  int pathLayer = -1;
  std::vector<Eigen::Vector3d> trackerPath;

  std::uint64_t ghostKey = ~0ull, ghostTopology = ~0ull;
  int ghostLayer = -1;
  struct Mesh {
    Points3f positions, normals;
  };
  std::map<int, Mesh> ghostMeshes;  // by rig instance index

  std::uint64_t plotKey = ~0ull;
  int plotLayer = -1;
  PosePlotData plot;

  std::uint64_t restVolumeTopology = ~0ull;
  double restVolume = 0.0;

  std::uint64_t curveKey = ~0ull;
  std::unique_ptr<deformer::Rig::Workspace> curveWorkspace;
  Points3d curveCage;
  Points3f curvePositions, curveNormals;
};

Session::Session() : caches_(std::make_unique<Caches>()) {}
Session::~Session() = default;

// ------------------------------------------------------------------ scene

namespace {

bool isCageFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

}  // namespace

bool Session::open(const std::string& path) {
  if (isCageFile(path)) return openCage(path);
  try {
    scene::Scene scene = scene::loadScene(path);
    return setScene(std::move(scene));
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
}

bool Session::openCage(const std::string& cagePath) {
  scene::Scene scene;
  try {
    // Where `squashpose init` would write it: beside the cage, with its name.
    const std::string suggested = std::filesystem::path(cagePath).replace_extension(".json").string();
    scene = scene::makeStarterScene(cagePath, suggested);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  if (!setScene(std::move(scene))) return false;
  untitled_ = true;
  modified_ = true;  // nothing of it is on disk yet
  autosaved_ = false;
  message_ = "new scene from " + cagePath + ": File > Save As to keep it";
  return true;
}

bool Session::setScene(scene::Scene scene) {
  // Build everything aside first, so a failure leaves the session as it was.
  std::unique_ptr<deformer::Rig> rig;
  std::unique_ptr<cage::Refiner> refiner;
  DisplaySettings display;
  display.level = std::clamp(scene.output.level, 0, 5);
  display.limit = scene.output.limit;
  try {
    deformer::RigOptions options;
    options.buildRefiner = false;  // the display refiner is the viewer's own
    rig = std::make_unique<deformer::Rig>(deformer::Rig::compile(scene, options));
    cage::RefinerOptions ro;
    ro.level = display.level;
    ro.limit = display.limit;
    ro.triangulate = true;
    refiner = std::make_unique<cage::Refiner>(scene.cage, ro);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  scene_ = std::move(scene);
  rig_ = std::move(rig);
  workspace_ = rig_->makeWorkspace();
  refiner_ = std::move(refiner);
  display_ = display;
  triangles_.assign(refiner_->outputFaceIndices().begin(), refiner_->outputFaceIndices().end());
  ++topologyVersion_;
  timeline_.setRange(rig_->frames().first, rig_->frames().last, rig_->fps());
  timeline_.stop();
  timeline_.setFrame(rig_->frames().first);
  activeLayer_ = 0;
  editPending_ = false;
  editDelta_.resize(0, 3);
  tool_.cancel();
  undo_.clear();
  continuousBefore_.reset();
  modified_ = false;
  untitled_ = false;
  autosaved_ = true;
  error_.clear();
  message_ = scene_.path.empty() ? "scene loaded" : "opened " + scene_.path;
  *caches_ = Caches{};
  undeformedVolumes_.clear();
  invalidateRig();
  selection_ = Selection{};
  evaluate();
  return true;
}

std::vector<std::string> Session::warnings() const {
  std::vector<std::string> out;
  if (!rig_) return out;
  for (int l = 0; l < rig_->layerCount(); ++l)
    for (const std::string& w : rig_->diagnostics(l).warnings) out.push_back(w);
  return out;
}

bool Session::setDisplay(const DisplaySettings& display) {
  if (!rig_) return false;
  DisplaySettings d = display;
  d.level = std::clamp(d.level, 0, 5);
  try {
    cage::RefinerOptions ro;
    ro.level = d.level;
    ro.limit = d.limit;
    ro.triangulate = true;
    auto refiner = std::make_unique<cage::Refiner>(scene_.cage, ro);
    refiner_ = std::move(refiner);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  display_ = d;
  triangles_.assign(refiner_->outputFaceIndices().begin(), refiner_->outputFaceIndices().end());
  ++topologyVersion_;
  cageDirty_ = true;
  undeformedFrame_ = -1;
  std::fill(volumeCurve_.begin(), volumeCurve_.end(), kNaN);
  std::fill(undeformedVolumes_.begin(), undeformedVolumes_.end(), kNaN);
  evaluate();
  return true;
}

// ------------------------------------------------------------------- time

bool Session::setFrame(int frame) {
  if (!rig_) return false;
  const int f = std::clamp(frame, timeline_.first(), timeline_.last());
  if (f == timeline_.frame()) return false;
  if (tool_.active()) cancelTransform();
  if (editPending_) pushUndo("leave the unstored sculpt at frame " + std::to_string(timeline_.frame()));
  editPending_ = false;
  timeline_.setFrame(f);
  evaluate();
  return true;
}

bool Session::tick(double seconds) {
  if (!rig_ || !timeline_.playing()) return false;
  const int before = timeline_.frame();
  if (!timeline_.tick(seconds)) return false;
  const int now = timeline_.frame();
  timeline_.setFrame(before);  // let setFrame do its bookkeeping
  return setFrame(now);
}

std::vector<int> Session::instanceFrames() const {
  std::vector<int> frames;
  if (!rig_ || activeLayer_ >= static_cast<int>(scene_.layers.size())) return frames;
  for (const scene::PoseInstance& p : scene_.layers[activeLayer_].instances) frames.push_back(p.frame);
  return frames;
}

// ----------------------------------------------------------------- layers

void Session::setActiveLayer(int layer) {
  if (!rig_ || layer < 0 || layer >= static_cast<int>(scene_.layers.size()) || layer == activeLayer_)
    return;
  if (tool_.active()) cancelTransform();
  if (editPending_) pushUndo("leave the unstored sculpt of layer " + scene_.layers[activeLayer_].name);
  editPending_ = false;
  activeLayer_ = layer;
  evaluate();
}

bool Session::activeIsLattice() const { return activeLattice() != nullptr; }

const deformer::Lattice* Session::activeLattice() const {
  if (!rig_ || activeLayer_ >= rig_->layerCount()) return nullptr;
  return rig_->lattice(activeLayer_);
}

// --------------------------------------------------------- carrier points

std::vector<PickablePoint> Session::pickablePoints(const OrbitCamera& camera, const Viewport& viewport,
                                                   bool xray) const {
  const int n = carrierPointCount();
  std::vector<PickablePoint> out(n);
  Points3d normals;
  const bool cull = !xray && !activeIsLattice();
  if (cull) {
    // Area-weighted vertex normals of the deformed cage: a vertex whose faces
    // all look away is behind the object.
    normals = Points3d::Zero(n, 3);
    const cage::Cage& c = scene_.cage;
    int offset = 0;
    for (int f = 0; f < c.faceCount(); ++f) {
      const int k = c.faceVertexCounts[f];
      Eigen::Vector3d area = Eigen::Vector3d::Zero();
      for (int j = 0; j < k; ++j) {
        const Eigen::Vector3d a = carrierWorld_.row(c.faceVertexIndices[offset + j]);
        const Eigen::Vector3d b = carrierWorld_.row(c.faceVertexIndices[offset + (j + 1) % k]);
        area += a.cross(b);
      }
      for (int j = 0; j < k; ++j) normals.row(c.faceVertexIndices[offset + j]) += area.transpose();
      offset += k;
    }
  }
  const Eigen::Vector3d eye = camera.eye();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = carrierWorld_.row(i);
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

void Session::beginTransform(TransformMode mode, const Eigen::Vector2d& mouse, const OrbitCamera& camera,
                             const Viewport& viewport) {
  if (!rig_ || tool_.active()) return;
  evaluate();
  tool_.begin(mode, selection_, carrierWorld_, mouse, camera, viewport, proportional_);
  if (!tool_.active()) {
    message_ = "select points first (click, B, A)";
    return;
  }
  editBeforeTransform_ = editDelta_;
  editPendingBeforeTransform_ = editPending_;
  transformStart_ = carrierWorld_;
  transformLinearInverse_ = transform_.linear().inverse();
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
  const std::string label = tool_.mode() == TransformMode::Grab ? "grab" : "scale";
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
  evaluate();
  const int frame = timeline_.frame();
  const EditState undoState = snapshot();
  std::vector<scene::Layer> before = scene_.layers;
  scene::Layer& layer = scene_.layers[activeLayer_];
  const int index = viewer::storeInstance(layer, frame, editDelta_, carrierOriginal(activeLayer_, frame));
  const std::string label = "store " + layer.instances[index].name + " at frame " + std::to_string(frame);
  const std::vector<int> edited{index};
  if (!commitLayers(std::move(before), activeLayer_, &edited, label)) return false;
  undo_.push(undoState, label);
  // What is shown now is what the re-solved layer gives at this frame.
  editPending_ = false;
  cachedRigVersion_ = ~0ull;
  evaluate();
  return true;
}

bool Session::storeNullInstance() {
  if (!rig_) return false;
  if (tool_.active()) cancelTransform();
  const int frame = timeline_.frame();
  const EditState undoState = snapshot();
  std::vector<scene::Layer> before = scene_.layers;
  scene::Layer& layer = scene_.layers[activeLayer_];
  const int index = viewer::storeNullInstance(layer, frame);
  const std::string label = "null " + layer.instances[index].name + " at frame " + std::to_string(frame);
  const std::vector<int> edited{index};
  if (!commitLayers(std::move(before), activeLayer_, &edited, label)) return false;
  undo_.push(undoState, label);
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
  s.activeLayer = activeLayer_;
  s.frame = timeline_.frame();
  s.editDelta = editDelta_;
  s.editPending = editPending_;
  s.selection = selection_;
  return s;
}

void Session::pushUndo(const std::string& label) { undo_.push(snapshot(), label); }

void Session::restore(EditState state) {
  const bool layerCountChanged = state.layers.size() != scene_.layers.size();
  scene_.layers = std::move(state.layers);
  activeLayer_ = std::clamp(state.activeLayer, 0, std::max(0, static_cast<int>(scene_.layers.size()) - 1));
  timeline_.stop();
  timeline_.setFrame(state.frame);
  std::string err;
  bool ok = true;
  if (layerCountChanged) {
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

// ------------------------------------------------------------------- save

bool Session::save() {
  if (!rig_) return false;
  if (scene_.path.empty() || untitled_) {
    error_ = "the scene has no file yet: use save as";
    return false;
  }
  return saveAs(scene_.path);
}

bool Session::saveAs(const std::string& path) {
  if (!rig_) return false;
  try {
    // Relative paths are rewritten for the new folder first, so a Save As
    // elsewhere still names the cage and the sculpt files it had.
    scene::Scene copy = scene_;
    scene::relocateScene(copy, path);
    scene::saveScene(copy, path);
    scene_.path = path;
    scene_.cagePath = copy.cagePath;
    scene_.animation.perVertex.pattern = copy.animation.perVertex.pattern;
    for (std::size_t l = 0; l < scene_.layers.size(); ++l)
      for (std::size_t i = 0; i < scene_.layers[l].instances.size(); ++i)
        scene_.layers[l].instances[i].sculptFile = copy.layers[l].instances[i].sculptFile;
    untitled_ = false;
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  modified_ = false;
  message_ = "saved " + path + (editPending_ ? " (the unstored sculpt is not in it: press I)" : "");
  return true;
}

std::string Session::autosavePath() const {
  if (scene_.path.empty()) return {};
  const std::filesystem::path p(scene_.path);
  return (p.parent_path() / (p.stem().string() + ".autosave.json")).string();
}

bool Session::autosave() {
  if (!rig_ || autosaved_ || scene_.path.empty()) return false;
  try {
    scene::Scene copy = scene_;
    // Inline every sculpt as a delta: the autosave must not write sculpt files
    // beside the scene (they belong to the last real save).
    for (int l = 0; l < static_cast<int>(copy.layers.size()); ++l)
      for (scene::PoseInstance& p : copy.layers[l].instances)
        if (p.kind == scene::InstanceShape::Sculpt) {
          p.shape = carrierDeltaOf(l, p);
          p.kind = scene::InstanceShape::Delta;
          p.sculptFile.clear();
        }
    const std::string path = autosavePath();
    copy.path = path;
    scene::saveScene(copy, path);
  } catch (const InputError& e) {
    error_ = "autosave: " + std::string(e.what());
    return false;
  }
  autosaved_ = true;
  return true;
}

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

Points3d Session::carrierOriginal(int layer, int frame) const {
  if (const deformer::Lattice* lat = rig_->lattice(layer)) return lat->restPoints;
  return rig_->baseCage(frame);
}

Points3d Session::carrierDeltaOf(int layer, const scene::PoseInstance& inst) const {
  // As the rig defines it: a sculpt minus the carrier's original shape at the
  // instance's frame (rest lattice, or base(frame) for the cage).
  switch (inst.kind) {
    case scene::InstanceShape::Delta:
      return inst.shape;
    case scene::InstanceShape::Sculpt:
      return inst.shape - carrierOriginal(layer, inst.frame);
    case scene::InstanceShape::Null:
      break;
  }
  const deformer::Lattice* lat = rig_->lattice(layer);
  return Points3d::Zero(lat ? lat->pointCount() : rig_->cageVertexCount(), 3);
}

Points3d Session::mapToCage(int layer, const Points3d& carrierDelta) const {
  if (const deformer::Lattice* lat = rig_->lattice(layer)) return deformer::applyLattice(*lat, carrierDelta);
  return carrierDelta;
}

void Session::ensureCarrierDeltas() {
  Caches& c = *caches_;
  if (c.deltasKey != rigVersion_ || c.deltasLayer != activeLayer_) {
    c.activeCarrierDeltas.clear();
    const scene::Layer& layer = scene_.layers[activeLayer_];
    for (int i = 0; i < rig_->instanceCount(activeLayer_); ++i)
      c.activeCarrierDeltas.push_back(
          carrierDeltaOf(activeLayer_, layer.instances[rig_->instanceSceneIndex(activeLayer_, i)]));
    c.deltasKey = rigVersion_;
    c.deltasLayer = activeLayer_;
  }
}

void Session::refreshFrameCache() {
  const int frame = timeline_.frame();
  Caches& c = *caches_;
  ensureCarrierDeltas();
  transform_ = rig_->objectTransform(frame);
  const int v = rig_->cageVertexCount();
  otherLayersDelta_ = Points3d::Zero(v, 3);
  Eigen::VectorXd alpha;
  for (int l = 0; l < rig_->layerCount(); ++l) {
    if (l == activeLayer_ || !scene_.layers[l].enabled) continue;
    alpha.resize(rig_->instanceCount(l));
    rig_->alphas(l, frame, alpha);
    for (int i = 0; i < alpha.size(); ++i)
      if (alpha[i] != 0.0) otherLayersDelta_ += alpha[i] * rig_->instanceCageDelta(l, i);
  }
  if (!editPending_) {
    // The sculpt starts from what the layer gives at this frame.
    const deformer::Lattice* lat = rig_->lattice(activeLayer_);
    editDelta_ = Points3d::Zero(lat ? lat->pointCount() : v, 3);
    alpha.resize(rig_->instanceCount(activeLayer_));
    rig_->alphas(activeLayer_, frame, alpha);
    for (int i = 0; i < alpha.size(); ++i)
      if (alpha[i] != 0.0) editDelta_ += alpha[i] * c.activeCarrierDeltas[i];
  }
  cachedFrame_ = frame;
  cachedLayer_ = activeLayer_;
  cachedRigVersion_ = rigVersion_;
  cageDirty_ = true;
}

void Session::composeCage() {
  const int frame = timeline_.frame();
  Points3d local = rig_->baseCage(frame) + otherLayersDelta_;
  if (scene_.layers[activeLayer_].enabled) local += mapToCage(activeLayer_, editDelta_);
  output_.worldCage = (local * transform_.linear().transpose()).rowwise() + transform_.translation().transpose();
  if (const deformer::Lattice* lat = rig_->lattice(activeLayer_)) {
    const Points3d pts = lat->restPoints + editDelta_;
    carrierWorld_ = (pts * transform_.linear().transpose()).rowwise() + transform_.translation().transpose();
  } else {
    carrierWorld_ = output_.worldCage;
  }
  selection_.resize(carrierPointCount());
}

void Session::refineCurrent() {
  const int n = refiner_->outputVertexCount();
  if (output_.positions.rows() != n) {
    output_.positions.resize(n, 3);
    output_.normals.resize(n, 3);
  }
  refiner_->evaluate(output_.worldCage, output_.positions, output_.normals);
  ++output_.positionsVersion;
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
  if (scene_.animation.perVertex.empty()) {
    // The rest surface moved rigidly (or scaled) by M: its volume is det(M) times the rest's.
    if (c.restVolumeTopology != topologyVersion_) {
      Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(scene_.cage.restPositions, p, n);
      c.restVolume = meshVolume(p, triangles_);
      c.restVolumeTopology = topologyVersion_;
    }
    return c.restVolume * rig_->objectTransform(frame).linear().determinant();
  }
  if (std::isnan(undeformedVolumes_[idx])) {
    const Eigen::Affine3d m = rig_->objectTransform(frame);
    const Points3d cageW = (rig_->baseCage(frame) * m.linear().transpose()).rowwise() + m.translation().transpose();
    Points3f p(refiner_->outputVertexCount(), 3), n(refiner_->outputVertexCount(), 3);
    refiner_->evaluate(cageW, p, n);
    undeformedVolumes_[idx] = meshVolume(p, triangles_);
  }
  return undeformedVolumes_[idx];
}

const FrameOutput& Session::undeformed() {
  const std::uint64_t key = rigVersion_ * 1000003ull + topologyVersion_;
  if (rig_ && (undeformedFrame_ != timeline_.frame() || undeformedRig_ != key)) {
    const int frame = timeline_.frame();
    const Eigen::Affine3d m = rig_->objectTransform(frame);
    undeformed_.worldCage =
        (rig_->baseCage(frame) * m.linear().transpose()).rowwise() + m.translation().transpose();
    const int n = refiner_->outputVertexCount();
    undeformed_.positions.resize(n, 3);
    undeformed_.normals.resize(n, 3);
    refiner_->evaluate(undeformed_.worldCage, undeformed_.positions, undeformed_.normals);
    ++undeformed_.positionsVersion;
    undeformed_.volumeRatio = 1.0;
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

const std::vector<Eigen::Vector3d>& Session::trackerPath() {
  Caches& c = *caches_;
  if (rig_ && (c.pathKey != rigVersion_ || c.pathLayer != activeLayer_)) {
    c.trackerPath.clear();
    const scene::Tracker& tracker = scene_.layers[activeLayer_].poseSpace.tracker;
    for (int f = timeline_.first(); f <= timeline_.last(); ++f) {
      const Eigen::Affine3d m = rig_->objectTransform(f);
      Eigen::Vector3d local = Eigen::Vector3d::Zero();
      if (tracker.kind != scene::TrackerKind::Origin && !tracker.vertices.empty()) {
        const Points3d& base = rig_->baseCage(f);
        for (int v : tracker.vertices)
          if (v >= 0 && v < base.rows()) local += base.row(v).transpose();
        local /= static_cast<double>(tracker.vertices.size());
      }
      c.trackerPath.push_back(m * local);
    }
    c.pathKey = rigVersion_;
    c.pathLayer = activeLayer_;
  }
  return c.trackerPath;
}

std::vector<Ghost> Session::ghosts(int k) {
  std::vector<Ghost> out;
  if (!rig_) return out;
  Caches& c = *caches_;
  if (c.ghostKey != rigVersion_ || c.ghostLayer != activeLayer_ || c.ghostTopology != topologyVersion_) {
    c.ghostMeshes.clear();
    c.ghostKey = rigVersion_;
    c.ghostLayer = activeLayer_;
    c.ghostTopology = topologyVersion_;
  }
  ensureCarrierDeltas();
  const Eigen::VectorXd here = rig_->normalisedPose(activeLayer_, timeline_.frame());
  struct Candidate {
    int rigIndex;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < rig_->instanceCount(activeLayer_); ++i)
    candidates.push_back({i, (rig_->normalisedPose(activeLayer_, rig_->instanceFrame(activeLayer_, i)) - here).norm()});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  if (k > 0 && static_cast<int>(candidates.size()) > k) candidates.resize(k);
  const scene::Layer& layer = scene_.layers[activeLayer_];
  for (const Candidate& cand : candidates) {
    const int i = cand.rigIndex;
    const int frame = rig_->instanceFrame(activeLayer_, i);
    auto it = c.ghostMeshes.find(i);
    if (it == c.ghostMeshes.end()) {
      // The sculpt as stored: base(frame) + its own delta, placed by M(frame).
      const Eigen::Affine3d m = rig_->objectTransform(frame);
      const Points3d local = rig_->baseCage(frame) + mapToCage(activeLayer_, c.activeCarrierDeltas[i]);
      const Points3d world = (local * m.linear().transpose()).rowwise() + m.translation().transpose();
      Caches::Mesh mesh;
      mesh.positions.resize(refiner_->outputVertexCount(), 3);
      mesh.normals.resize(refiner_->outputVertexCount(), 3);
      refiner_->evaluate(world, mesh.positions, mesh.normals);
      it = c.ghostMeshes.emplace(i, std::move(mesh)).first;
    }
    Ghost g;
    g.sceneIndex = rig_->instanceSceneIndex(activeLayer_, i);
    g.name = rig_->instanceName(activeLayer_, i);
    g.frame = frame;
    g.null = layer.instances[g.sceneIndex].kind == scene::InstanceShape::Null;
    g.poseDistance = cand.distance;
    g.positions = &it->second.positions;
    g.normals = &it->second.normals;
    out.push_back(g);
  }
  return out;
}

const PosePlotData& Session::posePlot() {
  Caches& c = *caches_;
  if (rig_ && (c.plotKey != rigVersion_ || c.plotLayer != activeLayer_)) {
    PosePlotData& p = c.plot;
    p = PosePlotData{};
    p.dimensionNames = rig_->poseSpace(activeLayer_).dimensionNames;
    const int frames = rig_->frames().count(), n = rig_->instanceCount(activeLayer_);
    p.normalised.resize(frames, static_cast<Eigen::Index>(p.dimensionNames.size()));
    p.alphas.resize(frames, n);
    Eigen::VectorXd a(n);
    for (int i = 0; i < frames; ++i) {
      const int f = rig_->frames().first + i;
      p.normalised.row(i) = rig_->normalisedPose(activeLayer_, f).transpose();
      rig_->alphas(activeLayer_, f, a);
      p.alphas.row(i) = a.transpose();
    }
    for (int i = 0; i < n; ++i) {
      p.instanceNames.push_back(rig_->instanceName(activeLayer_, i));
      p.instanceFrames.push_back(rig_->instanceFrame(activeLayer_, i));
    }
    c.plotKey = rigVersion_;
    c.plotLayer = activeLayer_;
  }
  return c.plot;
}

Eigen::AlignedBox3d Session::currentBounds() const {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < output_.worldCage.rows(); ++i) box.extend(output_.worldCage.row(i).transpose());
  if (activeIsLattice())
    for (int i = 0; i < carrierWorld_.rows(); ++i) box.extend(carrierWorld_.row(i).transpose());
  return box;
}

Eigen::AlignedBox3d Session::shotBounds() const {
  Eigen::AlignedBox3d box;
  if (!rig_) return box;
  for (int f = timeline_.first(); f <= timeline_.last(); ++f) {
    const Eigen::Affine3d m = rig_->objectTransform(f);
    const Points3d& base = rig_->baseCage(f);
    for (int i = 0; i < base.rows(); ++i) box.extend(m * base.row(i).transpose());
  }
  return box;
}

}  // namespace squashpose::viewer
