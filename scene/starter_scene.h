#pragma once
// A starter scene for a bare cage: what `squashpose init` writes and what the
// viewer's File ▸ New from cage opens. Valid as it stands (inspect and bake
// accept it), with the pose space the paper's bouncing ball uses, so the
// artist's next step is animating and sculpting, not writing JSON.
#include <string>

#include "scene/scene.h"

namespace squashpose::scene {

struct StarterOptions {
  double fps = 24.0;             ///< frames per second; default 24
  FrameRange frames = {1, 48};   ///< the shot; default 1..48 (two seconds at 24 fps)
  std::string layerName = "squash-stretch";  ///< the one layer's name
};

/// A new layer: the one source of what a layer starts with, in `init`, the
/// viewer's Add layer, the Python module's `new_layer` and the Blender add-on.
/// The pose space is the motion's, not the place's (docs/design.md §3.9): the
/// object's origin tracked for vertical velocity (central difference), vertical
/// speed and vertical acceleration (the contact's impulse), each scaled by its
/// spread over the instance poses; normalised weights (no shape beyond the
/// sculpts); σ left to the suggestion; no instances.
Layer makeStarterLayer(const std::string& name);

/// A scene for the cage file `cagePath` (loaded here, OBJ/OFF/PLY), to be saved
/// as `scenePath`: the cage referenced relative to the scene's folder, an
/// unanimated shot of `options.frames`, and one enabled cage layer as
/// makeStarterLayer makes it, no instances yet. Throws
/// InputError for a bad cage, fps or frame range.
Scene makeStarterScene(const std::string& cagePath, const std::string& scenePath,
                       const StarterOptions& options = {});

}  // namespace squashpose::scene
