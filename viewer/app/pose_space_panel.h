#pragma once
// The sidebar's Pose space section for the active layer: the tracker, the
// features with their masks or channels, the normalisation and scales, σ with
// the suggestion marked, the weight mode, λ and the condition estimate, and
// where each sculpt comes back with a button for a null there. Every
// edit is a Document::editLayer (σ, λ and scale drags one undo step each).
#include "viewer/app/widget_hooks.h"
#include "viewer/core/document.h"
#include "viewer/core/frame_view.h"
#include "viewer/core/sculpt.h"
#include "viewer/core/status.h"

namespace squashpose::viewer {

class PoseSpacePanel {
 public:
  void draw(Document& doc, Sculpt& sculpt, const FrameView& view, Status& status, WidgetHooks* hooks);

 private:
  void trackerRow(Document& doc, const Sculpt& sculpt, WidgetHooks* hooks);
  void featureRows(Document& doc, int layer, int frame, Status& status);
  void normalisationRows(Document& doc, int layer);
  void sigmaLambdaRows(Document& doc, int layer, WidgetHooks* hooks);
  void recurrenceRows(const Document& doc, Sculpt& sculpt);
};

}  // namespace squashpose::viewer
