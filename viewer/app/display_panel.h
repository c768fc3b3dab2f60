#pragma once
// The sidebar's Display section: the surface's level and limit setting, what
// playing does when a frame is slow, what the viewport draws (surface, wire,
// cage, grid, path, ghosts), the with / without comparison and x-ray.
#include "viewer/core/frame_view.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

class DisplayPanel {
 public:
  void draw(FrameView& view, ViewOptions& v);

 private:
  void motionPolicyRow(FrameView& view);
};

}  // namespace squashpose::viewer
