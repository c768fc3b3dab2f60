#pragma once
// The Dear ImGui side of the window: menu bar, the layers / pose-space /
// instances sidebar, the pose-space plot with the timeline, and the viewport's
// text overlays. Every change goes through the Session, so it re-solves,
// re-evaluates and is undoable exactly as the keyboard's edits are.
#include <imgui.h>

#include <array>
#include <optional>
#include <string>

#include "viewer/app/channels_panel.h"
#include "viewer/app/item_panel.h"
#include "viewer/app/layers_panel.h"
#include "viewer/app/widget_hooks.h"
#include "viewer/core/camera.h"
#include "viewer/core/controller.h"
#include "viewer/core/session.h"
#include "viewer/core/stats_line.h"
#include "viewer/core/unsaved_changes.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

class Panels {
 public:
  /// Space the panels take; the 3D viewport is what is left.
  static constexpr float kSidebarWidth = 380.0f;
  static constexpr float kBottomHeight = 250.0f;
  /// The plot's and the timeline's frame axis runs from this far from the
  /// bottom panel's left edge to this far from its right edge: room for the
  /// lane names and play / frame on the left, the shot's range on the right.
  static constexpr float kFrameAxisLeft = 140.0f;
  static constexpr float kFrameAxisRight = 110.0f;
  float menuHeight() const { return menuHeight_; }

  /// Draws everything for this frame. `viewport` / `right` are the 3D areas
  /// (right.width == 0 unless side by side).
  void draw(Session& session, Controller& controller, ViewOptions& view, OrbitCamera& camera,
            const FrameStats& stats, const Viewport& viewport, const Viewport& right, bool showUi);

  /// Asks before closing when there are unsaved edits. True: close now.
  bool requestClose(const Session& session);
  /// Asks to open a scene (reload: the scene's own path); asks first when
  /// there are unsaved edits. The path then comes out of takeOpenRequest().
  void requestOpen(const Session& session, const std::string& path);
  /// Esc: cancels the unsaved-changes question if it is asked (true then).
  /// (The window's own key callback sees every press; ImGui 1.86 loses a
  /// press released within the same frame.)
  bool cancelQuestion(Session& session);
  bool closeConfirmed() const { return closeConfirmed_; }
  /// A path the user asked to open (menu, dialog, dropped file); consumed by the app.
  std::string takeOpenRequest();
  /// Opens the Save As dialog with the scene's path (for a scene from a bare
  /// cage, the suggestion beside the cage): what Save does for an untitled scene.
  void requestSaveAs(const Session& session);
  /// Where named widgets are reported (--test-hooks); nullptr: nowhere.
  void setHooks(WidgetHooks* hooks) { hooks_ = hooks; }
  /// View > Save screenshot was chosen; consumed by the app.
  bool takeCaptureRequest() {
    const bool r = captureRequest_;
    captureRequest_ = false;
    return r;
  }

 private:
  void menuBar(Session& s, Controller& c, ViewOptions& v, OrbitCamera& cam);
  void sidebar(Session& s, Controller& c, ViewOptions& v);
  void motionPolicyRow(Session& s);
  void displaySection(Session& s, ViewOptions& v);
  void sculptSection(Session& s);
  void poseSpaceSection(Session& s);
  void trackerRow(Session& s);
  void featureRows(Session& s);
  void normalisationRows(Session& s);
  void recurrenceRows(Session& s, const deformer::LayerDiagnostics& diag);
  void sigmaLambdaRows(Session& s);
  void carrierSection(Session& s);
  void instancesSection(Session& s, Controller& c);
  void bottomPanel(Session& s, const FrameStats& stats);
  void plot(Session& s, float height);
  void channelCurve(Session& s, ImDrawList* dl, float x0, float x1, float top, float bottom);
  void timeline(Session& s);
  void overlays(Session& s, Controller& c, ViewOptions& v, const FrameStats& stats, const Viewport& viewport,
                const Viewport& right);
  void statsLines(Session& s, const ViewOptions& v, const FrameStats& stats, const Viewport& vp, const Viewport& right);
  void dialogs(Session& s);
  void unsavedChangesDialog(Session& s);
  void carryOut(const std::optional<DiscardingAction>& action);

  LayersPanel layers_;
  ChannelsPanel channels_;
  ItemPanel item_;
  WidgetHooks* hooks_ = nullptr;
  const OrbitCamera* camera_ = nullptr;
  float menuHeight_ = 0.0f;
  UnsavedChangesGuard unsaved_;
  bool closeConfirmed_ = false;
  bool openDialog_ = false, saveAsDialog_ = false, newDialog_ = false, captureRequest_ = false;
  std::string openRequest_;
  char pathBuffer_[1024] = {};
  char renameBuffer_[256] = {};
  int renameFor_ = -1;
  std::array<float, 2> frameAxis_{0.0f, 1.0f};  ///< screen x of the first and last frame
};

}  // namespace squashpose::viewer
