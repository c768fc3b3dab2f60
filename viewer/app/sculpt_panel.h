#pragma once
// The sidebar's Sculpt section: the pivot S and R turn about with the 3D
// cursor (Blender's pivot point menu), and where the sculpt of a new instance
// starts from.
#include "viewer/app/widget_hooks.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/sculpt.h"

namespace squashpose::viewer {

class SculptPanel {
 public:
  void draw(Sculpt& sculpt, const FrameView& view, WidgetHooks* hooks);
};

}  // namespace squashpose::viewer
