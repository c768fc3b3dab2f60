#pragma once
// The sidebar's Channels panel: the scene's custom channels (animation.channels),
// which channel pose features read. Create one (keyed at the current frame),
// rename, delete; key a value at the current frame or delete the key there;
// pick the interpolation from scene/names.h's table. The chosen channel's curve
// is drawn in the pose plot (selected()). Every edit goes through the Document.
#include <string>

#include "viewer/app/widget_hooks.h"
#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"

namespace squashpose::viewer {

class ChannelsPanel {
 public:
  void draw(Document& doc, const FrameView& view, WidgetHooks* hooks);
  /// The channel chosen in the list ("" when the scene has none).
  const std::string& selected() const { return selected_; }

 private:
  void channelRows(const Document& doc, WidgetHooks* hooks);
  void selectedChannel(Document& doc, const FrameView& view, WidgetHooks* hooks);
  void newChannelPopup(Document& doc, const FrameView& view, WidgetHooks* hooks);

  std::string selected_;
  char newName_[128] = {};
  double newValue_ = 0.0;
  scene::Interpolation newInterpolation_ = scene::kNewSceneInterpolation;
  char rename_[128] = {};
  std::string renameFor_;
};

}  // namespace squashpose::viewer
