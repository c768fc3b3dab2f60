#pragma once
// Per-vertex animation (skinning, simulation, motion capture): one cage file per
// frame, same topology as the cage. The degrees of freedom are identified by
// vertex order, so a frame that differs in count or faces is refused, never
// silently re-matched.
#include <string>

#include "cage/cage.h"
#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

/// Checks a loaded per-vertex animation against a shot: every frame of `range`
/// present, every frame #V by 3 and finite. Throws InputError ("animation.perVertex: ...").
void validatePerVertex(const scene::PerVertexAnimation& perVertex, const scene::FrameRange& range, int vertexCount);

/// base(t) of docs/design.md §3: the per-vertex frame if there is per-vertex animation,
/// else the rest cage. `frame` must be covered (validatePerVertex).
const Points3d& baseCageAt(const scene::PerVertexAnimation& perVertex, const Points3d& rest, int frame);

}  // namespace squashpose::deformer
