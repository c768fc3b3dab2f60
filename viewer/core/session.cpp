#include "viewer/core/session.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "base/error.h"
#include "base/stale_files.h"
#include "cage/gltf.h"
#include "scene/scene_io.h"
#include "scene/starter_scene.h"

namespace squashpose::viewer {

Session::Session() : document_(status_), view_(document_, status_), sculpt_(document_, view_, status_) {}

namespace {

/// A cage opens as `squashpose init` would make its scene: OBJ, OFF, PLY, or a
/// glTF character (its first skinned mesh and first clip).
bool isCageFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".off" || ext == ".ply" || cage::isGltfPath(path);
}

}  // namespace

bool Session::open(const std::string& path) {
  if (isCageFile(path)) return openCage(path);
  try {
    // A save of this scene killed while moving its files into place is
    // completed first, and dead saves' temporaries removed, as `squashpose
    // clean` would: what is read is then the old scene or the new one, whole.
    const std::filesystem::path file(path);
    removeStaleLeftovers(file.parent_path().empty() ? "." : file.parent_path().string(), file.stem().string());
    scene::Scene scene = scene::loadScene(path);
    return setScene(std::move(scene));
  } catch (const InputError& e) {
    status_.error = e.what();
    return false;
  }
}

bool Session::openCage(const std::string& cagePath) {
  scene::Scene scene;
  try {
    // Where `squashpose init` would write it: beside the cage, with its name.
    const std::string suggested = std::filesystem::path(cagePath).replace_extension(".json").string();
    scene = scene::makeStarterScene(cagePath, suggested);
  } catch (const InputError& e) {
    status_.error = e.what();
    return false;
  }
  if (!setScene(std::move(scene))) return false;
  document_.markUntitled();  // nothing of it is on disk yet
  status_.message = "new scene from " + cagePath + ": File > Save As to keep it";
  return true;
}

bool Session::showClip(const std::string& clip) { return document_.showClip(clip); }

bool Session::setScene(scene::Scene scene) {
  // Build everything aside first, so a failure leaves the session as it was.
  std::unique_ptr<deformer::Rig> rig;
  FrameView::Surface surface;
  try {
    rig = Document::compile(scene);
    surface = view_.prepare(scene);
  } catch (const InputError& e) {
    status_.error = e.what();
    return false;
  }
  document_.adopt(std::move(scene), std::move(rig));
  view_.adopt(std::move(surface));
  status_.error.clear();
  const std::string& path = document_.scene().path;
  status_.message = path.empty() ? "scene loaded" : "opened " + path;
  sculpt_.reset();
  return true;
}

}  // namespace squashpose::viewer
