#pragma once
// What is drawn over the 3D viewport: the header (frame, layer, the tool's
// state), the with / without labels, the stats line with the last message,
// the error box (it stays until dismissed), the warnings hint, proportional
// editing's radius and the box being dragged.
#include "viewer/core/camera.h"
#include "viewer/core/controller.h"
#include "viewer/core/session.h"
#include "viewer/core/stats_line.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

class ViewportOverlays {
 public:
  void draw(Session& s, const Controller& c, const ViewOptions& v, const OrbitCamera& camera, const FrameStats& stats,
            const Viewport& viewport, const Viewport& right);

 private:
  void statsLines(Session& s, const ViewOptions& v, const FrameStats& stats, const Viewport& vp, const Viewport& right);
};

}  // namespace squashpose::viewer
