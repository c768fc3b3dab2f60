#pragma once
// Per-vertex animation files (skinning, simulation, motion capture): one cage
// file per frame, same topology as the cage. The degrees of freedom are
// identified by vertex order, so a frame that differs in count or faces is
// refused, never silently re-matched.
#include <string>

#include "cage/cage.h"
#include "scene/scene.h"

namespace squashpose::scene {

/// `pattern` with its one printf-style frame field (%d or %0Nd; %% is a literal
/// percent) replaced by `frame`: ("walk_%04d.obj", 7) -> "walk_0007.obj".
/// Throws InputError if the pattern has no frame field, or more than one.
std::string formatFramePath(const std::string& pattern, int frame);

/// Loads frames firstFrame..lastFrame (inclusive) of `pattern`, relative to
/// `sceneDir` unless absolute, through cage::loadCage (so OBJ/OFF/PLY by
/// extension). Each frame must have the cage's vertex count and faces; any
/// difference is an InputError naming the file. Result: pattern as given,
/// firstFrame, one #V by 3 position set per frame (object-local).
PerVertexAnimation loadPerVertexSequence(const std::string& pattern, int firstFrame, int lastFrame,
                                         const cage::Cage& cage, const std::string& sceneDir);

}  // namespace squashpose::scene
