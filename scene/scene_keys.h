#pragma once
// Every key the scene loader accepts, per place in the document, in the order
// the writer emits them and docs/scene-format.md documents them. One table
// serves the loader (unknown-key checks and hints), the writer (key order) and
// a test that keeps the documentation and the JSON Schema complete.
#include <string>
#include <vector>

namespace squashpose::scene {

struct SceneKeyPlace {
  std::string place;              ///< e.g. "layers[].pose", "" for the top level
  std::vector<std::string> keys;  ///< in writing order
};

/// All places and their keys.
const std::vector<SceneKeyPlace>& sceneKeyPlaces();

/// The keys valid at `place` (asserts that the place exists).
const std::vector<std::string>& sceneKeys(const std::string& place);

}  // namespace squashpose::scene
