#pragma once
// What one undo step restores: the authoring data the viewer edits (the layers,
// with their pose spaces and instances, the custom channels and the glTF clip
// shown), and the
// Sculpt's part: where the artist was (active layer, frame) and the unstored
// sculpt in progress with its selection. The cage and the rest of the
// animation are never edited in the viewer, so they are not part of it.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "viewer/core/selection.h"

namespace squashpose::viewer {

/// The Sculpt's part of an undo step (Sculpt::state(), Sculpt::restore()).
struct SculptState {
  int activeLayer = 0;
  int frame = 1;
  /// The active layer's carrier delta being sculpted (dofs by 3, object-local).
  cage::Points3d editDelta;
  /// True when editDelta holds changes not yet stored as an instance (I).
  bool editPending = false;
  Selection selection;
};

/// The glTF clip a scene is shown on, with what showing it sets
/// (scene::showGltfClip): the clip the scales are measured on and the shot's
/// frames. Empty names for a scene without a glTF cage.
struct ClipState {
  std::string clip;
  std::string scalesClip;
  scene::FrameRange range;
  bool operator==(const ClipState&) const = default;
};

struct EditState {
  std::vector<scene::Layer> layers;
  /// The custom channels (animation.channels): the one part of the animation
  /// the viewer edits.
  std::map<std::string, scene::ScalarCurve> channels;
  /// Document::structureId_ of this state: equal ids, same layer order and channels.
  std::uint64_t structureId = 0;
  /// Showing another clip is an undo step too: the steps before it were made
  /// on its frames, and go back to them.
  ClipState clip;
  SculptState sculpt;
};

}  // namespace squashpose::viewer
