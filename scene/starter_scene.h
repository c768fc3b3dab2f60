#pragma once
// A starter scene for a bare cage: what `squashpose init` writes and what the
// viewer's File ▸ New from cage opens. Valid as it stands (inspect and bake
// accept it), with the pose space the paper's bouncing ball uses, so the
// artist's next step is animating and sculpting, not writing JSON.
#include <optional>
#include <string>

#include "scene/scene.h"

namespace squashpose::scene {

struct StarterOptions {
  double fps = 24.0;  ///< frames per second; default 24
  /// The shot; default 1..48 (two seconds at 24 fps), or for a glTF cage with
  /// a clip every frame the clip spans: 1 .. 1 + round(duration × fps).
  std::optional<FrameRange> frames;
  std::string layerName = "squash-stretch";  ///< the one layer's name
  std::string mesh;                          ///< glTF only: the mesh ("" = the first skinned mesh)
  std::string clip;                          ///< glTF only: the clip ("" = the file's first clip, if it has any)
};

/// A new layer: the one source of what a layer starts with, in `init`, the
/// viewer's Add layer, the Python module's `new_layer` and the Blender add-on.
/// The pose space is the motion's, not the place's (docs/design.md §3.9): the
/// object's origin tracked for vertical velocity (central difference), vertical
/// speed and vertical acceleration (the contact's impulse), each scaled by its
/// spread over the instance poses; normalised weights (no shape beyond the
/// sculpts); σ left to the suggestion; no instances.
Layer makeStarterLayer(const std::string& name);

/// A scene for the cage file `cagePath` (loaded here, OBJ/OFF/PLY or glTF), to be saved
/// as `scenePath`: the cage referenced relative to the scene's folder, an
/// unanimated shot of `options.frames`, and one enabled cage layer as
/// makeStarterLayer makes it, no instances yet. A glTF cage (.gltf, .glb) is
/// its mesh welded, animated by its clip; the tracker is then the first joint
/// of the skin the clip moves by translation (a character's hips), or the
/// skin's first joint. Throws InputError for a bad cage, mesh, clip, fps or
/// frame range.
Scene makeStarterScene(const std::string& cagePath, const std::string& scenePath, const StarterOptions& options = {});

}  // namespace squashpose::scene
