#include "viewer/core/unsaved_changes.h"

namespace squashpose::viewer {

bool UnsavedChangesGuard::request(const Session& session, DiscardingAction action) {
  if (!session.hasScene() || !session.modified()) return true;
  pending_ = std::move(action);
  return false;
}

std::optional<DiscardingAction> UnsavedChangesGuard::answer(Session& session, Answer answer) {
  if (!pending_) return std::nullopt;
  if (answer == Answer::Cancel) {
    pending_.reset();
    return std::nullopt;
  }
  if (answer == Answer::Save && !session.save()) return std::nullopt;
  std::optional<DiscardingAction> go = std::move(pending_);
  pending_.reset();
  return go;
}

}  // namespace squashpose::viewer
