#pragma once
// The bottom panel, the shot over time: the active layer's pose, α and volume
// lanes with the instances marked and the chosen channel's curve, and the
// timeline under it (play, frame, the scrub bar). Both share one frame axis;
// clicking or dragging either goes to a frame.
#include <imgui.h>

#include <array>
#include <string>

#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/sculpt.h"

namespace squashpose::viewer {

class ShotPanel {
 public:
  static constexpr float kHeight = 250.0f;
  /// The plot's and the timeline's frame axis runs from this far from the
  /// panel's left edge to this far from its right edge: room for the lane
  /// names and play / frame on the left, the shot's range on the right.
  static constexpr float kFrameAxisLeft = 140.0f;
  static constexpr float kFrameAxisRight = 110.0f;

  /// `channel`: the Channels panel's choice, drawn over the pose lane ("" none).
  void draw(const Document& doc, Sculpt& sculpt, FrameView& view, const std::string& channel);

 private:
  void plot(const Document& doc, Sculpt& sculpt, FrameView& view, const std::string& channel, float height);
  void channelCurve(const Document& doc, const FrameView& view, const std::string& name, ImDrawList* dl, float x0,
                    float x1, float top, float bottom);
  void timeline(const Document& doc, Sculpt& sculpt, FrameView& view);

  std::array<float, 2> frameAxis_{0.0f, 1.0f};  ///< screen x of the first and last frame
};

}  // namespace squashpose::viewer
