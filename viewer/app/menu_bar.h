#pragma once
// The main menu: File (through the file dialogs), Edit (undo, instances,
// selection), View (framing, comparison, x-ray, the sidebar, a screenshot),
// Clip (a glTF scene's clips), and the scene's path with its unsaved mark at
// the right.
#include "viewer/app/file_dialogs.h"
#include "viewer/app/widget_hooks.h"
#include "viewer/core/controller.h"
#include "viewer/core/document.h"
#include "viewer/core/sculpt.h"
#include "viewer/core/session.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

class MenuBar {
 public:
  void draw(Session& session, Controller& c, ViewOptions& v, FileDialogs& files, WidgetHooks* hooks = nullptr);
  float height() const { return height_; }
  /// View > Save screenshot was chosen; consumed by the app.
  bool takeCaptureRequest() {
    const bool r = captureRequest_;
    captureRequest_ = false;
    return r;
  }

 private:
  float height_ = 0.0f;
  bool captureRequest_ = false;
};

}  // namespace squashpose::viewer
