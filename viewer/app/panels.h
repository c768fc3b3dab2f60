#pragma once
// The Dear ImGui side of the window, laid out: the menu bar, the sidebar
// (Display, Sculpt, Layers, Channels, Instances, Pose space, Carrier), the
// shot panel at the bottom, the Item tab and the viewport's overlays, and the
// file dialogs. Each panel is its own class in its own file and talks to the
// part of the session it edits; every change goes through the Document or
// the Sculpt, so it re-solves, re-evaluates and is undoable exactly as the
// keyboard's edits are.
#include <string>

#include "viewer/app/carrier_panel.h"
#include "viewer/app/channels_panel.h"
#include "viewer/app/display_panel.h"
#include "viewer/app/file_dialogs.h"
#include "viewer/app/instances_panel.h"
#include "viewer/app/item_panel.h"
#include "viewer/app/layers_panel.h"
#include "viewer/app/menu_bar.h"
#include "viewer/app/pose_space_panel.h"
#include "viewer/app/sculpt_panel.h"
#include "viewer/app/shot_panel.h"
#include "viewer/app/viewport_overlays.h"
#include "viewer/app/widget_hooks.h"
#include "viewer/core/camera.h"
#include "viewer/core/controller.h"
#include "viewer/core/session.h"
#include "viewer/core/stats_line.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

class Panels {
 public:
  /// Space the panels take; the 3D viewport is what is left.
  static constexpr float kSidebarWidth = 380.0f;
  static constexpr float kBottomHeight = ShotPanel::kHeight;
  float menuHeight() const { return menu_.height(); }

  /// Draws everything for this frame. `viewport` / `right` are the 3D areas
  /// (right.width == 0 unless side by side).
  void draw(Session& session, Controller& controller, ViewOptions& view, OrbitCamera& camera, const FrameStats& stats,
            const Viewport& viewport, const Viewport& right, bool showUi);

  /// The file dialogs: the app asks them before closing, opening a dropped
  /// file, saving an untitled scene; the paths chosen come out of them.
  FileDialogs& files() { return files_; }
  /// Where named widgets are reported (--test-hooks); nullptr: nowhere.
  void setHooks(WidgetHooks* hooks) { hooks_ = hooks; }
  /// View > Save screenshot was chosen; consumed by the app.
  bool takeCaptureRequest() { return menu_.takeCaptureRequest(); }

 private:
  void sidebar(Session& s, Controller& c, ViewOptions& v);

  MenuBar menu_;
  FileDialogs files_;
  DisplayPanel display_;
  SculptPanel sculpt_;
  LayersPanel layers_;
  ChannelsPanel channels_;
  InstancesPanel instances_;
  PoseSpacePanel poseSpace_;
  CarrierPanel carrier_;
  ItemPanel item_;
  ShotPanel shot_;
  ViewportOverlays overlays_;
  WidgetHooks* hooks_ = nullptr;
};

}  // namespace squashpose::viewer
