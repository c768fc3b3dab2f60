#include <cstdio>

#include "viewer/core/instance_edits.h"
#include "viewer/core/sculpt.h"

// Point edits besides the transform tool, as Blender's sidebar "Item" tab and
// its reset give them: the selection's median typed as numbers, and the
// selection put back to the original shape. Like a move with G they are a
// sculpt in progress, stored with I (here too), and where the sculpt of a new
// instance starts from.
namespace squashpose::viewer {

namespace {

std::string pointCount(int n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }

}  // namespace

// The first edit of a frame without an instance on the active layer starts
// from the original when the artist chose so; until then the frame shows the
// rig's blend (playback is never changed by the choice).
void Sculpt::startSculpt() {
  if (!document_.hasScene() || editPending_ || start_ != Start::Original) return;
  if (instanceAtFrame(document_.scene().layers[activeLayer_], view_.frame()) >= 0) return;
  evaluate();
  delta_.value().setZero();
  deltaChanged();
  evaluate();
}

std::optional<Eigen::Vector3d> Sculpt::selectionMedian() const {
  if (!document_.hasScene() || selection_.empty()) return std::nullopt;
  return selectionCentre(selection_, view_.carrierWorld());
}

bool Sculpt::finishPointEdit(EditState before, const std::string& label) {
  document_.pushUndo(std::move(before), label);
  editPending_ = true;
  document_.markChanged();
  deltaChanged();
  status_.message = label;
  evaluate();
  return true;
}

// A point edit needs a scene and a selection; a move in progress ends first.
bool Sculpt::readyForPointEdit() {
  if (!document_.hasScene()) return false;
  if (selection_.empty()) {
    status_.message = kSelectFirst;
    return false;
  }
  if (tool_.active()) cancelTransform();
  return true;
}

bool Sculpt::setSelectionMedian(const Eigen::Vector3d& world) {
  if (!readyForPointEdit()) return false;
  const EditState before = document_.snapshot();
  startSculpt();
  evaluate();
  const Eigen::Vector3d shift = world - selectionCentre(selection_, view_.carrierWorld());
  // A world displacement back to the object-local carrier delta, as a move does.
  const Eigen::RowVector3d local = (rig().objectTransform(view_.frame()).linear().inverse() * shift).transpose();
  for (int i : selection_.indices()) delta_.value().row(i) += local;
  char label[160];
  std::snprintf(label, sizeof label, "median of %s to %.6g, %.6g, %.6g", pointCount(selection_.count()).c_str(),
                world.x(), world.y(), world.z());
  return finishPointEdit(before, label);
}

bool Sculpt::resetSelectionToOriginal() {
  if (!readyForPointEdit()) return false;
  const EditState before = document_.snapshot();
  evaluate();
  for (int i : selection_.indices()) delta_.value().row(i).setZero();
  return finishPointEdit(before, "reset " + pointCount(selection_.count()) + " to the original");
}

// ------------------------------------------------------------- instances

bool Sculpt::storeInstance() {
  if (!document_.hasScene()) return false;
  if (tool_.active()) confirmTransform();
  const EditState undoState = document_.snapshot();
  startSculpt();
  evaluate();
  const Points3d& delta = delta_.value();
  const int layer = activeLayer_;
  return showStored(document_.addInstance(undoState, layer, view_.frame(), "store", [&](scene::Layer& l, int frame) {
    return viewer::storeInstance(l, frame, delta, rig().carrierOriginal(layer, frame));
  }));
}

bool Sculpt::storeNullInstance() {
  if (!document_.hasScene()) return false;
  if (tool_.active()) cancelTransform();
  const EditState undoState = document_.snapshot();
  return showStored(
      document_.addInstance(undoState, activeLayer_, view_.frame(), "null",
                            [](scene::Layer& l, int frame) { return viewer::storeNullInstance(l, frame); }));
}

bool Sculpt::showStored(bool stored) {
  if (!stored) return false;
  // What is shown now is what the re-solved layer gives at this frame.
  editPending_ = false;
  backToTheRig();
  evaluate();
  return true;
}

}  // namespace squashpose::viewer
