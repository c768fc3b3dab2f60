#pragma once
// Edits of a layer's pose-instance list, as the viewer's I / Shift+I / Delete
// keys and the instance panel make them. Plain functions on the authoring
// data (scene/scene.h), so the rules are tested without a window. An edit
// that would make the layer unsolvable in an obvious way (two instances at the
// same frame have the same pose, so Φ is singular) is refused with a message.
#include <optional>
#include <string>

#include "scene/scene.h"

namespace squashpose::viewer {

using cage::Points3d;
using scene::Layer;
using scene::PoseInstance;

/// Index of the instance of `layer` at `frame`, or -1.
int instanceAtFrame(const Layer& layer, int frame);

/// `base` if no instance of the layer has that name, else base-2, base-3, ...
std::string uniqueInstanceName(const Layer& layer, const std::string& base);

/// What I does: the instance at `frame` gets the shape original + delta, or a
/// new instance "pose-<frame>" is appended. `original` is the carrier's
/// undeformed points at that frame, `delta` the sculpted change (both carrier
/// dofs by 3). An instance stored inline as a Delta stays one; anything else
/// becomes a Sculpt (a new one has no file yet: saveScene names and writes it).
/// Returns the instance's index.
int storeInstance(Layer& layer, int frame, const Points3d& delta, const Points3d& original);

/// What Shift+I does: the instance at `frame` becomes (or a new one is) null.
int storeNullInstance(Layer& layer, int frame);

/// Delete: removes instance `index` (no-op out of range).
void removeInstance(Layer& layer, int index);

/// Renames; empty names and names taken by another instance are refused.
/// Returns an error message, or nullopt on success.
std::optional<std::string> renameInstance(Layer& layer, int index, const std::string& name);

/// Moves an instance to another frame (its delta is kept; its pose is then the
/// pose of the new frame). Refused outside first..last or onto a frame that
/// already has an instance. Returns an error message, or nullopt on success.
std::optional<std::string> retimeInstance(Layer& layer, int index, int frame, int first, int last);

}  // namespace squashpose::viewer
