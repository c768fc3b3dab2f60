#pragma once
// The viewport's sidebar "Item" tab, as Blender's N panel: the selection's
// median (or the one selected point) as X, Y, Z in world space; typing a
// value moves the selection so its median lands there (one undo step), and
// "reset to original" puts the selection back to the undeformed shape at this
// frame. N shows and hides it.
#include "viewer/app/widget_hooks.h"
#include "viewer/core/camera.h"
#include "viewer/core/sculpt.h"

namespace squashpose::viewer {

class ItemPanel {
 public:
  static constexpr float kWidth = 250.0f;
  /// Drawn at the top right of `viewport`.
  void draw(Sculpt& sculpt, const Viewport& viewport, WidgetHooks* hooks);
};

}  // namespace squashpose::viewer
