#include <cstdio>

#include "viewer/core/instance_edits.h"
#include "viewer/core/session.h"

// Point edits besides the transform tool, as Blender's sidebar "Item" tab and
// its reset give them: the selection's median typed as numbers, and the
// selection put back to the original shape. Like a move with G they are a
// sculpt in progress, stored with I. And where the sculpt of a new instance
// starts from.
namespace squashpose::viewer {

namespace {

std::string pointCount(int n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }

}  // namespace

// The first edit of a frame without an instance on the active layer starts
// from the original when the artist chose so; until then the frame shows the
// rig's blend (playback is never changed by the choice).
void Session::startSculpt() {
  if (!rig_ || editPending_ || sculptStart_ != SculptStart::Original) return;
  if (instanceAtFrame(scene_.layers[activeLayer_], timeline_.frame()) >= 0) return;
  evaluate();
  editDelta_.setZero();
  cageDirty_ = true;
  evaluate();
}

std::optional<Eigen::Vector3d> Session::selectionMedian() const {
  if (!rig_ || selection_.empty()) return std::nullopt;
  return selectionCentre(selection_, output_.carrierWorld);
}

bool Session::finishPointEdit(EditState before, const std::string& label) {
  undo_.push(std::move(before), label);
  editPending_ = true;
  modified_ = true;
  autosaved_ = false;
  cageDirty_ = true;
  message_ = label;
  evaluate();
  return true;
}

bool Session::setSelectionMedian(const Eigen::Vector3d& world) {
  if (!rig_) return false;
  if (selection_.empty()) {
    message_ = "select points first (click, B, A)";
    return false;
  }
  if (tool_.active()) cancelTransform();
  const EditState before = snapshot();
  startSculpt();
  evaluate();
  const Eigen::Vector3d shift = world - selectionCentre(selection_, output_.carrierWorld);
  // A world displacement back to the object-local carrier delta, as a move does.
  const Eigen::RowVector3d local =
      (rig_->objectTransform(timeline_.frame()).linear().inverse() * shift).transpose();
  for (int i : selection_.indices()) editDelta_.row(i) += local;
  char label[160];
  std::snprintf(label, sizeof label, "median of %s to %.6g, %.6g, %.6g", pointCount(selection_.count()).c_str(),
                world.x(), world.y(), world.z());
  return finishPointEdit(before, label);
}

bool Session::resetSelectionToOriginal() {
  if (!rig_) return false;
  if (selection_.empty()) {
    message_ = "select points first (click, B, A)";
    return false;
  }
  if (tool_.active()) cancelTransform();
  const EditState before = snapshot();
  evaluate();
  for (int i : selection_.indices()) editDelta_.row(i).setZero();
  return finishPointEdit(before, "reset " + pointCount(selection_.count()) + " to the original");
}

}  // namespace squashpose::viewer
