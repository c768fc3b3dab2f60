#pragma once
// The sidebar's Instances section: the active layer's pose instances with
// their frame, shape and α at this frame; enable, choose (Delete removes the
// chosen one), double-click to go to; the chosen one's name and frame, go to,
// make null, delete.
#include "viewer/core/controller.h"
#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/sculpt.h"

namespace squashpose::viewer {

class InstancesPanel {
 public:
  void draw(Document& doc, Sculpt& sculpt, const FrameView& view, Controller& c);

 private:
  char renameBuffer_[256] = {};
  int renameFor_ = -1;
};

}  // namespace squashpose::viewer
