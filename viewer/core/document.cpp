#include "viewer/core/document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.h"
#include "base/text_quote.h"
#include "scene/scene_edits.h"
#include "deformer/diagnostics.h"
#include "viewer/core/instance_edits.h"

// The scene with its rig: adopting one, the dirty state, edits of one layer
// and its instances, and the undo history over every edit.
namespace squashpose::viewer {

Document::Document(Status& status) : status_(status) {}
Document::~Document() = default;

// -------------------------------------------------------------- the scene

std::unique_ptr<deformer::Rig> Document::compile(const scene::Scene& scene) {
  deformer::RigOptions options;
  options.buildRefiner = false;  // the display refiner is the FrameView's own
  return std::make_unique<deformer::Rig>(deformer::Rig::compile(scene, options));
}

void Document::adopt(scene::Scene scene, std::unique_ptr<deformer::Rig> rig) {
  scene_ = std::move(scene);
  rig_ = std::move(rig);
  ++rigRevision_;
  undo_.clear();
  continuousBefore_.reset();
  untitled_ = false;
  markSaved();
  autosaved_ = true;
}

std::vector<std::string> Document::warnings() const {
  if (!rig_) return {};
  return deformer::shotWarnings(scene_, *rig_);
}

// ------------------------------------------------------------ dirty state

void Document::markChanged() {
  modified_ = true;
  autosaved_ = false;
}

void Document::markSaved() {
  modified_ = false;
  // A drag's undo step is pushed when it ends: a state saved in the middle of
  // one has no id of its own yet, so none is kept (undo cannot come back to it).
  savedId_.reset();
  if (!continuousBefore_) savedId_ = undo_.currentId();
}

void Document::markUntitled() {
  untitled_ = true;
  savedId_.reset();
  markChanged();
}

void Document::setViewportLevel(int level) {
  if (level == scene_.output.viewportLevel.value_or(scene_.output.level)) return;
  scene_.output.viewportLevel = level;
  savedId_.reset();  // no undo step takes it back
  markChanged();
}

bool Document::showClip(const std::string& clip) {
  if (!rig_ || scene_.animation.gltf.empty()) return false;
  if (clip == scene_.animation.gltf.clip) return true;
  editor_->cancelTransform();
  endContinuousEdit();
  const EditState before = snapshot();
  scene::Scene shown = scene_;
  std::unique_ptr<deformer::Rig> rig;
  try {
    scene::showGltfClip(shown, clip);
    rig = compile(shown);
  } catch (const InputError& e) {
    status_.error = "show clip " + quotedToken(clip) + " refused: " + e.what();
    return false;
  }
  scene_ = std::move(shown);
  rig_ = std::move(rig);
  ++rigRevision_;
  undo_.push(before, "show clip " + quotedToken(clip));
  markChanged();
  editor_->shotChanged();
  status_.error.clear();
  status_.message = "showing clip " + quotedToken(clip) + ", frames " + std::to_string(scene_.animation.range.first) +
                    ".." + std::to_string(scene_.animation.range.last);
  editor_->edited(editor_->activeLayer(), /*keepSculpt=*/false);
  return true;
}

// -------------------------------------------------------------- compiling

bool Document::compileAll(std::string* error) {
  try {
    rig_ = compile(scene_);
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  ++rigRevision_;
  return true;
}

bool Document::resolveLayer(int layer, const std::vector<deformer::SceneInstanceIndex>* edited, std::string* error) {
  try {
    if (edited)
      rig_->recompileLayer(scene_, layer, *edited);
    else
      rig_->recompileLayer(scene_, layer);
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  ++rigRevision_;
  return true;
}

// ------------------------------------------------------------ layer edits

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

bool Document::validLayer(int layer) const {
  return rig_ && layer >= 0 && layer < static_cast<int>(scene_.layers.size());
}

bool Document::validInstance(int layer, deformer::SceneInstanceIndex instance) const {
  return validLayer(layer) && instance.value() >= 0 &&
         instance.value() < static_cast<int>(scene_.layers[layer].instances.size());
}

bool Document::commitLayers(std::vector<scene::Layer> before, int layer,
                            const std::vector<deformer::SceneInstanceIndex>* edited, const std::string& label) {
  std::string err;
  if (!resolveLayer(layer, edited, &err)) {
    scene_.layers = std::move(before);
    std::string ignored;
    resolveLayer(layer, nullptr, &ignored);
    status_.error = label + " refused: " + err;
    editor_->edited(editor_->activeLayer(), /*keepSculpt=*/true);
    return false;
  }
  markChanged();
  status_.error.clear();
  status_.message = label;
  return true;
}

bool Document::addInstance(const EditState& undoState, int layerIndex, int frame, const std::string& verb,
                           const std::function<int(scene::Layer&, int frame)>& add) {
  std::vector<scene::Layer> before = scene_.layers;
  scene::Layer& layer = scene_.layers[layerIndex];
  const bool following = !layer.sigma;
  const double sigmaBefore = rig_->diagnostics(layerIndex).sigma;
  const int index = add(layer, frame);
  const std::string label = verb + " " + layer.instances[index].name + " at frame " + std::to_string(frame);
  const std::vector<deformer::SceneInstanceIndex> edited{deformer::SceneInstanceIndex(index)};
  if (!commitLayers(std::move(before), layerIndex, &edited, label)) return false;
  undo_.push(undoState, label);
  status_.message = label + sigmaChangeNote(following, sigmaBefore, rig_->diagnostics(layerIndex).sigma);
  return true;
}

bool Document::editLayer(int layerIndex, const std::function<void(scene::Layer&)>& change, const std::string& label) {
  if (!validLayer(layerIndex)) return false;
  const EditState undoState = snapshot();
  std::vector<scene::Layer> before = scene_.layers;
  change(scene_.layers[layerIndex]);
  if (!commitLayers(std::move(before), layerIndex, nullptr, label)) return false;
  if (!continuousBefore_) undo_.push(undoState, label);
  editor_->edited(editor_->activeLayer(), /*keepSculpt=*/true);
  return true;
}

bool Document::removeInstance(int layer, deformer::SceneInstanceIndex instance) {
  if (!validInstance(layer, instance)) return false;
  const int i = instance.value();
  const std::string name = scene_.layers[layer].instances[i].name;
  return editLayer(
      layer, [&](scene::Layer& l) { viewer::removeInstance(l, i); }, "remove " + name);
}

bool Document::renameInstance(int layer, deformer::SceneInstanceIndex instance, const std::string& name) {
  if (!validLayer(layer)) return false;
  scene::Layer copy = scene_.layers[layer];
  if (auto err = viewer::renameInstance(copy, instance.value(), name)) {
    status_.error = *err;
    return false;
  }
  return editLayer(
      layer, [&](scene::Layer& l) { l = copy; }, "rename to " + name);
}

bool Document::retimeInstance(int layer, deformer::SceneInstanceIndex instance, int frame) {
  const int i = instance.value();
  if (!validLayer(layer)) return false;
  scene::Layer copy = scene_.layers[layer];
  const scene::FrameRange shot = rig_->frames();
  if (auto err = viewer::retimeInstance(copy, i, frame, shot.first, shot.last)) {
    status_.error = *err;
    return false;
  }
  return editLayer(
      layer, [&](scene::Layer& l) { l = copy; },
      "move " + copy.instances[i].name + " to frame " + std::to_string(frame));
}

bool Document::setInstanceEnabled(int layer, deformer::SceneInstanceIndex instance, bool enabled) {
  if (!validInstance(layer, instance)) return false;
  const int i = instance.value();
  const std::string name = scene_.layers[layer].instances[i].name;
  return editLayer(
      layer, [&](scene::Layer& l) { l.instances[i].enabled = enabled; }, (enabled ? "enable " : "disable ") + name);
}

void Document::beginContinuousEdit(const std::string& label) {
  if (!rig_ || continuousBefore_) return;
  continuousBefore_ = snapshot();
  continuousLabel_ = label;
}

void Document::endContinuousEdit() {
  if (!continuousBefore_) return;
  // Only a drag that changed something is an undo step.
  if (modified_) undo_.push(std::move(*continuousBefore_), continuousLabel_);
  continuousBefore_.reset();
}

// ------------------------------------------------------------------- undo

EditState Document::snapshot() const {
  EditState s;
  s.layers = scene_.layers;
  s.channels = scene_.animation.channels;
  s.structureId = structureId_;
  s.clip = snapshotClip();
  if (editor_) s.sculpt = editor_->state();
  return s;
}

ClipState Document::snapshotClip() const {
  return {scene_.animation.gltf.clip, scene_.animation.gltf.scalesClip, scene_.animation.range};
}

void Document::pushUndo(EditState before, const std::string& label, bool keepsScene) {
  undo_.push(std::move(before), label, keepsScene);
}

void Document::restore(EditState state) {
  // Another order of layers, other channels or another clip: the rig is compiled again.
  const bool structureChanged = state.structureId != structureId_;
  const bool clipChanged = state.clip != snapshotClip();
  scene_.layers = std::move(state.layers);
  scene_.animation.channels = std::move(state.channels);
  structureId_ = state.structureId;
  if (clipChanged) {
    scene_.animation.gltf.clip = std::move(state.clip.clip);
    scene_.animation.gltf.scalesClip = std::move(state.clip.scalesClip);
    scene_.animation.range = state.clip.range;
  }
  std::string err;
  bool ok = true;
  if (structureChanged || clipChanged) {
    ok = compileAll(&err);
  } else {
    for (int l = 0; l < static_cast<int>(scene_.layers.size()) && ok; ++l) ok = resolveLayer(l, nullptr, &err);
  }
  if (!ok) status_.error = "undo: " + err;  // cannot happen for states that solved before
  if (clipChanged) editor_->shotChanged();
  editor_->restore(std::move(state.sculpt));
  markChanged();
  if (undo_.currentId() == savedId_) modified_ = false;  // back to the state on disk
}

bool Document::undo() { return stepHistory(/*forward=*/false); }
bool Document::redo() { return stepHistory(/*forward=*/true); }

// Undo and redo differ only in the direction they walk the history: both put
// the current state on the other stack and restore the one they take off.
bool Document::stepHistory(bool forward) {
  if (!rig_ || !(forward ? undo_.canRedo() : undo_.canUndo())) return false;
  editor_->cancelTransform();
  EditState current = snapshot();
  const std::string label = forward ? undo_.redo(current) : undo_.undo(current);
  restore(std::move(current));
  status_.message = (forward ? "redo " : "undo ") + label;
  return true;
}

}  // namespace squashpose::viewer
