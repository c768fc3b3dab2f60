// `squashpose init CAGE`: a starter scene for a bare cage, so that a user with
// their own OBJ gets to a scene the viewer, inspect and bake accept without
// writing JSON by hand (scene/starter_scene.h says what it holds).
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "bake/bake.h"
#include "base/error.h"
#include "base/number_text.h"
#include "base/text_quote.h"
#include "subdiv/refiner.h"
#include "cli/args.h"
#include "cli/command.h"
#include "cli/flag_errors.h"
#include "scene/scene_io.h"
#include "scene/starter_scene.h"

namespace squashpose::cli {

namespace {

namespace fs = std::filesystem;

double fpsValue(const ArgParser& parser, const std::string& text) {
  const std::optional<double> fps = parseDouble(text);
  if (!fps || !(*fps > 0) || !(*fps <= 1000))
    parser.fail("--fps: " + expectedNumber("a number of frames per second in (0, 1000]", text));
  return *fps;
}

int runInit(Args args) {
  ArgParser parser("init", "CAGE [options]",
                   "Writes a starter scene for a cage (OBJ, OFF or PLY): the cage, an unanimated\n"
                   "shot, one layer whose pose space is a new layer's (vertical velocity, speed\n"
                   "and acceleration of the object's origin, each scaled by its spread over the\n"
                   "instance poses), sigma left to the suggestion, no pose instances yet. Animate and\n"
                   "sculpt it in squashpose-viewer; docs/scene-format.md documents every key.\n"
                   "A glTF character (.gltf, .glb) gives its mesh, welded into a cage, animated by\n"
                   "its clip (skinning, node and morph animation) over the frames the clip spans;\n"
                   "the layer then tracks the joint the clip translates (the hips).\n"
                   "An existing file is never overwritten unless --force is given.");
  parser.positional("CAGE", "the control cage (OBJ, OFF or PLY), or a glTF character (.gltf, .glb)")
      .option("--output", "SCENE", "the scene file to write (default CAGE's name with .json)", "-o")
      .option("--fps", "F", "frames per second (default 24)")
      .option("--frames", "A:B", "the shot's frames (default 1:48)")
      .option("--layer", "NAME", "the layer's name (default squash-stretch)")
      .option("--mesh", "NAME", "glTF: the mesh to use as the cage (default the first skinned mesh)")
      .option("--clip", "NAME", "glTF: the animation clip (default the file's first)")
      .flag("--force", "overwrite SCENE if it exists");
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  const std::string cagePath = parsed.positional[0];
  const std::string scenePath =
      parsed.value("--output").value_or(fs::path(cagePath).replace_extension(".json").string());
  if (fs::path(scenePath).extension() != ".json") parser.fail("--output " + scenePath + ": a scene file ends in .json");
  std::error_code ec;
  if (fs::exists(scenePath, ec) && !parsed.has("--force"))
    parser.fail(scenePath + " exists; pass --force to overwrite it");

  scene::StarterOptions options;
  if (const auto fps = parsed.value("--fps")) options.fps = fpsValue(parser, *fps);
  if (const auto frames = parsed.value("--frames"))
    options.frames = namingFlag("--frames", "frame range", [&] { return bake::parseFrameRange(*frames); });
  if (const auto layer = parsed.value("--layer")) {
    if (layer->empty()) parser.fail("--layer: the name is empty");
    options.layerName = *layer;
  }
  if (const auto mesh = parsed.value("--mesh")) options.mesh = *mesh;
  if (const auto clip = parsed.value("--clip")) options.clip = *clip;
  if (options.frames &&
      static_cast<long long>(options.frames->last) - options.frames->first + 1 > scene::kMaxShotFrames)
    parser.fail(
        "--frames: " + std::to_string(static_cast<long long>(options.frames->last) - options.frames->first + 1) +
        " frames, over the limit of " + std::to_string(scene::kMaxShotFrames) + " frames per shot");
  const scene::Scene scene = scene::makeStarterScene(cagePath, scenePath, options);
  // A scene file is JSON, which names files in UTF-8 only: a name in another
  // encoding would be written as one no file has.
  if (!isValidUtf8(scene.cagePath))
    throw InputError(cagePath + ": the cage's file name is not UTF-8, which a scene file cannot name; rename the file");
  // The checks bake makes of the cage: its topology refines to the scene's level.
  const subdiv::Refiner refiner(scene.cage, {.level = scene.output.level, .limit = scene.output.limit});
  scene::saveScene(scene, scenePath);
  std::cout << "init: wrote " << scenePath << " (" << scene.cage.vertexCount() << " cage vertices, frames "
            << scene.animation.range.first << ".." << scene.animation.range.last << "); next: squashpose-viewer "
            << scenePath << "\n";
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("init", "write a starter scene for a cage", runInit);

}  // namespace squashpose::cli
