#pragma once
// The sidebar's Channels panel: the scene's custom channels (animation.channels),
// which channel pose features read. Create one (keyed at the current frame),
// rename, delete; key a value at the current frame or delete the key there;
// pick the interpolation from scene/names.h's table. The chosen channel's curve
// is drawn in the pose plot (selected()). Every edit goes through the Session.
#include <string>

#include "viewer/app/widget_hooks.h"
#include "viewer/core/session.h"

namespace squashpose::viewer {

class ChannelsPanel {
 public:
  void draw(Session& session, WidgetHooks* hooks);
  /// The channel chosen in the list ("" when the scene has none).
  const std::string& selected() const { return selected_; }

 private:
  void channelRows(Session& s, WidgetHooks* hooks);
  void selectedChannel(Session& s, WidgetHooks* hooks);
  void newChannelPopup(Session& s, WidgetHooks* hooks);

  std::string selected_;
  char newName_[128] = {};
  double newValue_ = 0.0;
  scene::Interpolation newInterpolation_ = scene::kNewSceneInterpolation;
  char rename_[128] = {};
  std::string renameFor_;
};

}  // namespace squashpose::viewer
