#pragma once
// The editing session behind the viewer window: the owner of its three parts
// and of the status line they write. No GL and no window: the window feeds
// user actions to the part they concern and draws what the parts expose, so
// every rule is unit-tested without a GPU.
//
//   Document   the scene with its compiled rig, edits, undo, save, autosave,
//              the dirty state (document.h)
//   FrameView  the display surface, the timeline, the current frame
//              evaluated and the views over the shot (frame_view.h)
//   Sculpt     where the artist is (active layer, frame), selection,
//              transform tool, pivot, the sculpt in progress (sculpt.h)
//
// Opening a scene touches all three (each takes its share of the new scene,
// built aside first so that a failure changes nothing): that is the
// Session's own work, with the status line.
#include <string>

#include "scene/scene.h"
#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/sculpt.h"
#include "viewer/core/status.h"

namespace squashpose::viewer {

class Session {
 public:
  Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  Document& document() { return document_; }
  const Document& document() const { return document_; }
  FrameView& view() { return view_; }
  const FrameView& view() const { return view_; }
  Sculpt& sculpt() { return sculpt_; }
  const Sculpt& sculpt() const { return sculpt_; }

  // ---------------------------------------------------------------- scene
  /// Loads and compiles a scene file, or starts a new scene from a bare cage
  /// (.obj, .off, .ply: openCage). On failure returns false, error() says why
  /// (one line, naming the file or JSON path) and the session keeps what it had
  /// (possibly nothing).
  bool open(const std::string& path);
  /// File > New from cage: the starter scene of `squashpose init`
  /// (scene::makeStarterScene) for the cage, untitled until saved as a scene
  /// file. Same failure rules as open().
  bool openCage(const std::string& cagePath);
  /// A glTF scene shown on another clip (Document::showClip), the timeline following.
  bool showClip(const std::string& clip);
  /// Takes an already loaded scene (tests, tools). Same failure rules as open().
  bool setScene(scene::Scene scene);
  bool hasScene() const { return document_.hasScene(); }
  /// Brings what is shown up to date with the frame, the edits and the sculpt.
  void evaluate() { sculpt_.evaluate(); }

  // --------------------------------------------------------------- status
  Status& status() { return status_; }
  /// The last error (load, compile, save, refused edit); empty when none.
  const std::string& error() const { return status_.error; }
  void clearError() { status_.error.clear(); }
  /// The last informational message ("stored pose-10", "saved ball.json").
  const std::string& message() const { return status_.message; }
  void setMessage(const std::string& message) { status_.message = message; }

 private:
  Status status_;
  Document document_;
  FrameView view_;
  Sculpt sculpt_;
};

}  // namespace squashpose::viewer
