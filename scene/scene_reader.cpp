// parseScene / loadScene: JSON → Scene, every problem reported with its path.
// This file reads the document's top level and the cage; each other section
// has its own file (scene_read_animation, _layers, _pose, _instances, _output).
#include <filesystem>

#include "base/error.h"
#include "base/file_io.h"
#include "cage/cage_io.h"
#include "cage/gltf.h"
#include "scene/scene_io.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {

namespace fs = std::filesystem;

void SceneReader::read(const Json& doc) {
  if (!r_.object(doc, "", sceneKeys(""), {"squashpose", "cage"})) {
    r_.throwIfProblems();
  }
  if (doc.contains("squashpose"))
    if (const auto v = r_.integer(doc["squashpose"], "squashpose"); v && *v != kSceneVersion)
      r_.problem("squashpose", "unsupported scene version " + std::to_string(*v) + " (this build reads version " +
                                   std::to_string(kSceneVersion) + ")");
  if (doc.contains("scheme")) scene_.schemeOverride = r_.choice(doc["scheme"], "scheme", cage::kSchemeNames);
  if (doc.contains("mesh"))
    if (const auto mesh = r_.string(doc["mesh"], "mesh")) scene_.animation.gltf.mesh = *mesh;
  if (doc.contains("cage")) readCage(doc["cage"]);
  if (doc.contains("animation")) readAnimation(doc["animation"], "animation");
  if (doc.contains("layers") && r_.array(doc["layers"], "layers")) {
    const Json& layers = doc["layers"];
    for (std::size_t i = 0; i < layers.size(); ++i) readLayer(layers[i], indexPath("layers", i));
  }
  if (doc.contains("output")) readOutput(doc["output"], "output");
  // What the document's own checks let through is checked as every scene is
  // (scene_validation.h), so a file is refused for exactly what a scene built
  // in code is refused for. The cage file was validated as it loaded.
  if (r_.ok()) {
    ValidationScope scope;
    scope.cage = false;
    for (const SceneProblem& p : findSceneProblems(scene_, scope)) r_.problem(p.path, p.message);
  }
  r_.throwIfProblems();
}

/// The path as written, resolved against the scene's folder; "" (after a
/// problem) if the file does not exist.
std::string SceneReader::existingFile(const std::string& written, const std::string& path) {
  fs::path p(written);
  if (p.is_relative()) p = (dir_ / p).lexically_normal();
  std::error_code ec;
  if (const std::string problem = notAnInputFile(p.string()); !problem.empty()) {
    r_.problem(path, p.string() + ": " + problem);
    return "";
  }
  if (!fs::exists(p, ec)) {
    r_.problem(path, "file not found: " + p.string() +
                         (fs::path(written).is_relative() ? " (relative to the scene file)" : ""));
    return "";
  }
  return p.string();
}

void SceneReader::readCage(const Json& v) {
  const auto written = r_.string(v, "cage");
  if (!written) return;
  scene_.cagePath = *written;
  if (written->empty()) {
    r_.problem("cage", "expected a file name, got \"\"");
    return;
  }
  const std::string file = existingFile(*written, "cage");
  if (file.empty()) return;
  try {
    cage::LoadReport report;  // non-fatal findings are the viewer's and inspect's to show
    const cage::Scheme scheme = scene_.schemeOverride.value_or(cage::Scheme::CatmullClark);
    if (cage::isGltfPath(file)) {
      auto character =
          std::make_shared<cage::GltfCharacter>(cage::loadGltf(file, {scene_.animation.gltf.mesh, scheme}, &report));
      scene_.cage = character->cage;
      scene_.animation.gltf.character = std::move(character);
    } else {
      scene_.cage = cage::loadCage(file, scheme, &report);
    }
    cageLoaded_ = true;
  } catch (const InputError& e) {
    r_.problem("cage", e.what());
  }
}

Scene parseScene(std::string_view text, const std::string& path) {
  const Json doc = parseJsonText(text, path);
  Scene scene;
  scene.path = path;
  SceneReader reader(path, scene);
  reader.read(doc);
  return scene;
}

Scene loadScene(const std::string& path) {
  std::error_code ec;
  if (const std::string problem = notAnInputFile(path); !problem.empty()) throw InputError(path + ": " + problem);
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": scene file not found");
  return parseScene(readWholeFile(path), path);
}

}  // namespace squashpose::scene
