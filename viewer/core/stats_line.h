#pragma once
// The stats line at the foot of the viewport: evaluation and upload time,
// refined vertex count, volume, frame rate — of what the viewport shows (the
// "without" view reports the undeformed state) — and how it wraps so that it
// is never cut at a narrow window.
#include <functional>
#include <string>
#include <vector>

#include "viewer/core/frame_view.h"
#include "viewer/core/view_options.h"

namespace squashpose::viewer {

struct FrameStats {
  double evaluateMs = 0;  ///< last compose + refine
  double uploadMs = 0;    ///< last vertex upload
  double fps = 0;         ///< frames drawn per second (smoothed)
};

/// The line's parts, in reading order ("evaluate 0.19 ms + upload 0.020 ms",
/// "1538 vertices (level 2, limit)", "volume 100.0%", "60 fps").
std::vector<std::string> statsParts(FrameView& frame, const ViewOptions& view, const FrameStats& stats);

/// Joins `parts` with `separator` into as few lines as fit in `width` (as
/// `textWidth` measures text); a part wider than `width` alone is a line of its
/// own. Never drops a part.
std::vector<std::string> wrapParts(const std::vector<std::string>& parts, const std::string& separator, double width,
                                   const std::function<double(const std::string&)>& textWidth);

}  // namespace squashpose::viewer
