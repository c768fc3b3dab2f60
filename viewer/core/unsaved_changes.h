#pragma once
// "Save the changes first?": every action that would throw unsaved edits away
// (quit, open another scene, reload the scene from disk) asks first, with the
// same three answers. The question's logic lives here, GPU-free; the window
// only draws it.
#include <optional>
#include <string>

#include "viewer/core/document.h"

namespace squashpose::viewer {

/// An action that replaces or ends the document.
struct DiscardingAction {
  enum class Kind { Quit, Open } kind = Kind::Quit;
  std::string path;  ///< Open: the scene to open (reload: the scene's own file)
};

class UnsavedChangesGuard {
 public:
  enum class Answer { Save, Discard, Cancel };

  /// The user asks for `action`. True: carry it out now (nothing unsaved).
  /// False: it waits for answer(); asking() is then true.
  bool request(const Document& document, DiscardingAction action);
  bool asking() const { return pending_.has_value(); }
  /// The action waiting for the answer (asking() must be true).
  const DiscardingAction& pending() const { return *pending_; }
  /// Save: saves, then the action goes ahead (a failed save keeps asking, with
  /// the status error saying why). Discard: it goes ahead. Cancel: nothing
  /// happens and the edits stay. Returns the action to carry out now, if any.
  std::optional<DiscardingAction> answer(Document& document, Answer answer);

 private:
  std::optional<DiscardingAction> pending_;
};

}  // namespace squashpose::viewer
