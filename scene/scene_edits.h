#pragma once
// Edits of a scene's layers and channels that keep it valid as the scene
// format defines it (docs/scene-format.md): unique non-empty layer names,
// channels with at least one key at distinct frames, and channel features that
// name an existing channel. The viewer's layer and channel panels call these;
// each either makes the whole edit or throws InputError saying why and changes
// nothing.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace squashpose::scene {

/// Gives the scene the file `newPath` (Save As): every relative path in it
/// (cage, per-vertex pattern, sculpt files) is rewritten to name the same file
/// from the new folder; absolute paths stay. A scene without a path yet is
/// taken to be in the working folder.
void relocateScene(Scene& scene, const std::string& newPath);

/// `base` if no layer has that name, else `base-2`, `base-3`, … (the first free).
std::string unusedLayerName(const Scene& scene, const std::string& base);
/// The same among the channels.
std::string unusedChannelName(const Scene& scene, const std::string& base);

/// Inserts `layer` at `index` (clamped to 0..size). Throws if its name is empty or taken.
void insertLayer(Scene& scene, int index, Layer layer);
void removeLayer(Scene& scene, int index);
/// Throws if `name` is empty or another layer's.
void renameLayer(Scene& scene, int index, const std::string& name);
/// Moves layers[from] to position `to` (the others keep their order).
void moveLayer(Scene& scene, int from, int to);

/// A new channel holding one key, (frame, value). Throws if the name is empty or taken.
void addChannel(Scene& scene, const std::string& name, double frame, double value,
                Interpolation interpolation = Interpolation::CatmullRom);
/// Renames a channel and every channel feature that reads it.
void renameChannel(Scene& scene, const std::string& from, const std::string& to);
/// Removes a channel. Throws, naming them, if features still read it.
void removeChannel(Scene& scene, const std::string& name);
/// The features reading channel `name`, as `layers[0] "squash" features[3]`.
std::vector<std::string> channelReaders(const Scene& scene, const std::string& name);

/// Sets the key at `frame` to `value` (a new key in frame order, or the
/// existing key's value; its slopes are kept).
void keyChannel(ScalarCurve& curve, double frame, double value);
/// Removes the key at `frame`. Throws if there is none, or if it is the last
/// key (a channel needs one; remove the channel instead).
void removeChannelKey(ScalarCurve& curve, double frame);

/// A glTF scene shown on another clip of the same skeleton, its instances
/// kept: `scalesClip` keeps the clip they were sculpted on (the scene's clip,
/// unless already set), `clip` becomes `clip`, and the shot the frames the new
/// clip spans from the shot's first frame. Throws InputError for a scene
/// without a glTF cage or a clip the file does not have.
void showGltfClip(Scene& scene, const std::string& clip);

}  // namespace squashpose::scene
