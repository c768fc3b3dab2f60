#include "viewer/core/unsaved_changes.h"

namespace squashpose::viewer {

bool UnsavedChangesGuard::request(const Document& document, DiscardingAction action) {
  if (!document.hasScene() || !document.modified()) return true;
  pending_ = std::move(action);
  return false;
}

std::optional<DiscardingAction> UnsavedChangesGuard::answer(Document& document, Answer answer) {
  if (!pending_) return std::nullopt;
  if (answer == Answer::Cancel) {
    pending_.reset();
    return std::nullopt;
  }
  if (answer == Answer::Save && !document.save()) return std::nullopt;
  std::optional<DiscardingAction> go = std::move(pending_);
  pending_.reset();
  return go;
}

}  // namespace squashpose::viewer
