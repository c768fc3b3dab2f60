#pragma once
// The bake: a Scene in, files out — GLB, OBJ sequence, pose CSV, pose plot.
// One call for the CLI, tests and scripts. Everything that can be wrong with
// the scene or the options is checked before the first file is written, so a
// failed bake leaves the output folder as it was; every file is written
// atomically, so an interrupted bake leaves no truncated file under a final
// name. The same scene and options give the same bytes, and a bake of a
// sub-range writes exactly the per-frame files and rows the whole bake writes
// for those frames (pose features always span the whole shot).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace squashpose::bake {

/// Progress of a running bake, reported after each unit of work.
struct BakeProgress {
  std::string_view stage;  ///< "obj" (frames), "glb" (morph targets), "csv", "png"
  int done = 0;            ///< units of `stage` finished
  int total = 0;           ///< units of `stage` in all
  int framesDone = 0;      ///< OBJ frames finished over the whole bake
  int framesTotal = 0;     ///< frames baked
  double seconds = 0.0;    ///< since the bake started
};

struct BakeOptions {
  std::string outDir = ".";                         ///< created if missing; default "."
  std::optional<scene::FrameRange> frames;          ///< inside the shot; default the whole shot
  std::optional<int> level;                         ///< 0..6; default scene.output.level
  std::optional<bool> limit;                        ///< default scene.output.limit
  std::optional<std::vector<std::string>> formats;  ///< of glb, obj, csv, png; default scene.output.formats
  std::string name;  ///< file base name; default scene.output.name, else the scene file's stem
  int threads = 2;   ///< threads over frames; output bytes do not depend on it. Default 2
  /// Called from the baking threads, one call at a time. Default none.
  std::function<void(const BakeProgress&)> progress;
};

struct BakeResult {
  std::vector<std::string> files;     ///< paths written, in the order written
  std::vector<std::string> warnings;  ///< deformer::shotWarnings (instances too close, σ far off, …)
  int frames = 0;                     ///< frames baked
  std::uint64_t bytes = 0;            ///< total size of the files
  double seconds = 0.0;               ///< wall time of the whole bake
  double compileSeconds = 0.0;        ///< of which Rig::compile (refiner tables, solves)
};

/// Bakes `scene`: every file is staged in NAME.staging.<pid> inside the output
/// folder and moved to its name only when all are written, so a failed bake
/// leaves the output folder as it was (stale leftovers of earlier bakes of the
/// same name whose process is gone are removed). Throws InputError (nothing
/// written) for a bad scene (any
/// Rig::compile error), an unknown format, a frame range outside the shot, a
/// level outside 0..6, a bad name, an output path that is not a folder, or a
/// GLB over 4 GiB; throws InputError naming the file if one cannot be written.
BakeResult bake(const scene::Scene& scene, const BakeOptions& options);

/// Peak memory bake(scene, options) is estimated to take, in closed form from
/// the cage, the level, the frames, the formats and the threads (see
/// docs/limits.md). bake() refuses (MemoryLimitError, nothing written) an
/// estimate over memoryLimit() before it compiles anything.
std::uint64_t estimateBakeMemory(const scene::Scene& scene, const BakeOptions& options);

/// "A:B" (inclusive, A <= B) or a single frame "A". Throws InputError.
scene::FrameRange parseFrameRange(std::string_view text);

/// "glb,obj,csv,png" → {"glb", "obj", ...}: checked, duplicates dropped,
/// order kept. Throws InputError naming an unknown format.
std::vector<std::string> parseFormats(std::string_view text);

/// The base name a bake uses when BakeOptions::name is empty.
std::string defaultBakeName(const scene::Scene& scene);

}  // namespace squashpose::bake
