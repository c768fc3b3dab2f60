#pragma once
// Scenes for the session tests: a small in-test scene around the asset ball
// cage (so the tests do not depend on the example shots' numbers), and copies
// of the example scenes in a temporary folder (so saving never touches assets/).
#include <filesystem>
#include <string>
#include <unistd.h>

#include "scene/scene_io.h"

namespace fixtures {

inline std::string sourceDir() { return SQUASHPOSE_SOURCE_DIR; }

/// A bounce: down from y=2 to y=0.5 at frame 9, back up by frame 17; one
/// layer on height, vertical direction and speed with a null at the top.
inline const char* kBounceScene = R"({
  "squashpose": 1,
  "cage": "ball.obj",
  "animation": {
    "fps": 24, "frames": [1, 17],
    "transform": {"interpolation": "linear", "keys": [
      {"frame": 1, "translate": [0, 2, 0]}, {"frame": 9, "translate": [0, 0.5, 0]},
      {"frame": 17, "translate": [0, 2, 0]}]}
  },
  "layers": [
    {"name": "squash", "pose": {"tracker": "origin",
      "features": [{"type": "position", "mask": "y"}, {"type": "velocity", "mask": "y"}]},
     "instances": [{"name": "top", "frame": 1, "null": true}]}
  ],
  "output": {"level": 1, "limit": false}
})";

inline squashpose::scene::Scene bounceScene() {
  return squashpose::scene::parseScene(kBounceScene, sourceDir() + "/assets/cages/bounce.json");
}

/// A fresh temporary folder holding a copy of assets/<name>/.
inline std::filesystem::path copyAsset(const std::string& name, const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("squashpose-viewer-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(sourceDir() + "/assets/" + name, dir / name, fs::copy_options::recursive);
  return dir / name;
}

}  // namespace fixtures
