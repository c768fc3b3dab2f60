#pragma once
// The Dear ImGui side of the window: menu bar, the layers / pose-space /
// instances sidebar, the pose-space plot with the timeline, and the viewport's
// text overlays. Every change goes through the Session, so it re-solves,
// re-evaluates and is undoable exactly as the keyboard's edits are.
#include <string>

#include "viewer/core/camera.h"
#include "viewer/core/controller.h"
#include "viewer/core/session.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

struct FrameStats {
  double evaluateMs = 0;  ///< last compose + refine
  double uploadMs = 0;    ///< last vertex upload
  double fps = 0;         ///< frames drawn per second (smoothed)
};

class Panels {
 public:
  /// Space the panels take; the 3D viewport is what is left.
  static constexpr float kSidebarWidth = 380.0f;
  static constexpr float kBottomHeight = 250.0f;
  float menuHeight() const { return menuHeight_; }

  /// Draws everything for this frame. `viewport` / `right` are the 3D areas
  /// (right.width == 0 unless side by side).
  void draw(Session& session, Controller& controller, ViewOptions& view, OrbitCamera& camera,
            const FrameStats& stats, const Viewport& viewport, const Viewport& right, bool showUi);

  /// Asks before closing when there are unsaved edits. True: close now.
  bool requestClose(const Session& session);
  bool closeConfirmed() const { return closeConfirmed_; }
  /// A path the user asked to open (menu, dialog, dropped file); consumed by the app.
  std::string takeOpenRequest();
  void requestOpen(const std::string& path) { openRequest_ = path; }
  /// Opens the Save As dialog with the scene's path (for a scene from a bare
  /// cage, the suggestion beside the cage): what Save does for an untitled scene.
  void requestSaveAs(const Session& session);
  /// View > Save screenshot was chosen; consumed by the app.
  bool takeCaptureRequest() {
    const bool r = captureRequest_;
    captureRequest_ = false;
    return r;
  }

 private:
  void menuBar(Session& s, Controller& c, ViewOptions& v, OrbitCamera& cam);
  void sidebar(Session& s, Controller& c, ViewOptions& v);
  void displaySection(Session& s, ViewOptions& v);
  void layersSection(Session& s);
  void poseSpaceSection(Session& s);
  void carrierSection(Session& s);
  void instancesSection(Session& s, Controller& c);
  void bottomPanel(Session& s, const FrameStats& stats);
  void plot(Session& s, float height);
  void timeline(Session& s);
  void overlays(Session& s, Controller& c, ViewOptions& v, const FrameStats& stats, const Viewport& viewport,
                const Viewport& right);
  void dialogs(Session& s);

  const OrbitCamera* camera_ = nullptr;
  float menuHeight_ = 0.0f;
  bool closeAsked_ = false, closeConfirmed_ = false;
  bool openDialog_ = false, saveAsDialog_ = false, newDialog_ = false, captureRequest_ = false;
  std::string openRequest_;
  char pathBuffer_[1024] = {};
  char renameBuffer_[256] = {};
  int renameFor_ = -1;
  bool sigmaEditing_ = false;
};

}  // namespace squashpose::viewer
