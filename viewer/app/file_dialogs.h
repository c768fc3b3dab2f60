#pragma once
// The window's questions about files: "save the changes first?" before an
// action that would throw edits away (quit, open, reload), and the three path
// dialogs (a scene or cage to open, a cage to start from, where to save).
// What the user chose comes out as requests the app carries out.
#include <optional>
#include <string>

#include "viewer/core/document.h"
#include "viewer/core/unsaved_changes.h"

namespace squashpose::viewer {

class FileDialogs {
 public:
  /// Draws the dialog being asked, if any.
  void draw(Document& doc);

  /// Asks before closing when there are unsaved edits. True: close now.
  bool requestClose(const Document& doc);
  /// Asks to open a scene (reload: the scene's own path); asks first when
  /// there are unsaved edits. The path then comes out of takeOpenRequest().
  void requestOpen(const Document& doc, const std::string& path);
  /// Opens the Save As dialog with the scene's path (for a scene from a bare
  /// cage, the suggestion beside the cage).
  void requestSaveAs(const Document& doc);
  /// File > Open... (starting at `path`) and File > New from cage...
  void askOpen(const std::string& path);
  void askNew();
  /// Esc: cancels the unsaved-changes question if it is asked (true then).
  bool cancelQuestion(Document& doc);
  bool closeConfirmed() const { return closeConfirmed_; }
  /// A path the user asked to open; consumed by the app.
  std::string takeOpenRequest();

 private:
  void unsavedChangesDialog(Document& doc);
  void carryOut(const std::optional<DiscardingAction>& action);

  UnsavedChangesGuard unsaved_;
  bool closeConfirmed_ = false;
  bool openDialog_ = false, saveAsDialog_ = false, newDialog_ = false;
  std::string openRequest_;
  char pathBuffer_[1024] = {};
};

}  // namespace squashpose::viewer
