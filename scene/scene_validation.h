#pragma once
// The one validation of a Scene, however it was made: read from a file, built
// from arrays in Python, edited in the viewer or the add-on. The JSON reader,
// the writer (saveScene), the Python module and Rig::compile all call it, so a
// scene one of them takes is a scene every other one takes. Each problem is
// named by the JSON path it has in a scene file, in the loader's own words
// (docs/scene-format.md), so a scene built in code gets the message its file
// would get.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace squashpose::scene {

/// One problem: where in the scene file it is ("layers[0].instances[2].name",
/// "" for the whole scene) and what is wrong.
struct SceneProblem {
  std::string path;
  std::string message;
};

/// Which parts findSceneProblems looks at. The reader has validated the cage
/// file already and leaves it out; Rig::recompileLayer checks one layer.
struct ValidationScope {
  bool cage = true;                  ///< cage::validateCage on the scene's cage
  bool animation = true;             ///< fps, frames, transform, channels, per-vertex frames
  std::optional<std::size_t> layer;  ///< only this layer (and its names among the others); all if absent
  bool output = true;                ///< level, formats, base name
};

/// Every problem of `scene` that the scene loader refuses, in the order of the
/// file (at most `limit` of them: a huge broken scene stops early).
std::vector<SceneProblem> findSceneProblems(const Scene& scene, const ValidationScope& scope = {},
                                            std::size_t limit = 1000);

/// Throws InputError "NAME: PATH: message", one line per problem (at most 20
/// and a count, as the loader), if findSceneProblems finds any. NAME is `name`
/// when given, else scene.path, or "scene" for a scene that was never saved.
void validateScene(const Scene& scene, const ValidationScope& scope = {}, const std::string& name = "");

/// Problem lines as one InputError text: the first 20, then "NAME: ... and N
/// more problems" ("at least N" when `more` were not looked for).
std::string problemsText(const std::vector<std::string>& lines, const std::string& name, bool more = false);

// ---- the rules' words, shared with the JSON reader (which names the same paths)

/// "[first, last] spans N frames, over the limit of 1000000 frames per shot",
/// "reversed range [...]", or nothing for a range a shot may have.
std::optional<std::string> frameRangeProblem(long long first, long long last);
/// Refusal of "bezier" on a transform track.
extern const char* const kTransformBezierRefusal;
/// "<frame> is not after the previous key's frame (keys go in increasing frame order)".
std::string keyOrderMessage(const std::string& frameText);
extern const char* const kZeroQuaternionMessage;
extern const char* const kZeroScaleMessage;
extern const char* const kEmptyChannelNameMessage;
extern const char* const kNoChannelKeysMessage;
extern const char* const kEmptyNameMessage;
/// "\"NAME\" is already the name of LIST[INDEX]".
std::string duplicateNameMessage(const std::string& name, const std::string& list, std::size_t index);
/// "8 cage vertices" or "64 lattice points (4x4x4)": what a layer's instances have one row per.
std::string carrierDofsText(const Layer& layer, int dofs);
/// "N deltas, the carrier has D points (one [dx, dy, dz] per point)".
std::string deltaCountMessage(std::size_t deltas, int dofs);
/// "8" for a cage layer of an 8-vertex cage, 4·4·4 for a 4x4x4 lattice.
int carrierDofs(const Layer& layer, const cage::Cage& cage);

}  // namespace squashpose::scene
