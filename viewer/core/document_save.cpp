#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "base/error.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"
#include "viewer/core/document.h"

// Saving: the scene (atomically, by saveScene), the sculpt files this document
// created and renames with their instances, and the self-contained autosave.
namespace squashpose::viewer {

// ------------------------------------------------------------------- save

bool Document::save() {
  if (!rig_) return false;
  if (scene_.path.empty() || untitled_) {
    status_.error = "the scene has no file yet: use save as";
    return false;
  }
  return saveAs(scene_.path);
}

namespace {

namespace fs = std::filesystem;

std::string absolutePath(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

/// Where each sculpt instance of `scene` (as it will be saved at scene.path)
/// keeps its shape: its own file, or the one saveScene names for it.
/// `relativeTo` is the folder the instances' own sculptFile paths are relative to.
std::vector<std::vector<std::string>> sculptFilesOf(const scene::Scene& scene, const fs::path& relativeTo) {
  std::vector<std::vector<std::string>> files(scene.layers.size());
  const fs::path dir = fs::path(scene::sceneDirectory(scene));
  for (std::size_t l = 0; l < scene.layers.size(); ++l)
    for (std::size_t i = 0; i < scene.layers[l].instances.size(); ++i) {
      const scene::PoseInstance& inst = scene.layers[l].instances[i];
      std::string file;
      if (inst.kind == scene::InstanceShape::Sculpt)
        file = inst.sculptFile.empty()
                   ? absolutePath(dir / scene::defaultSculptFile(scene, static_cast<int>(l), static_cast<int>(i)))
                   : absolutePath(relativeTo / inst.sculptFile);
      files[l].push_back(file);
    }
  return files;
}

/// A sculpt file name for a new instance that does not overwrite a file this
/// document did not write: `name` itself, or name-2, name-3, ... before ".obj".
std::string freeSculptName(const fs::path& folder, const std::string& name, const std::set<std::string>& taken,
                           const std::map<std::string, std::string>& own, const std::string& sceneFile) {
  const std::string stem = fs::path(name).stem().string(), ext = fs::path(name).extension().string();
  for (int n = 1;; ++n) {
    const std::string candidate = n == 1 ? name : stem + "-" + std::to_string(n) + ext;
    const std::string file = absolutePath(folder / candidate);
    const auto mine = own.find(file);
    std::error_code ec;
    if (!taken.count(file) && (!fs::exists(file, ec) || (mine != own.end() && mine->second == sceneFile)))
      return candidate;
  }
}

}  // namespace

// New sculpts are written under saveScene's names, except where a file the
// document did not write already has that name: then under a free one.
void Document::avoidForeignFiles(scene::Scene& copy) const {
  if (scene_.path.empty()) return;  // nothing on disk is the scene's yet
  const fs::path oldFolder = fs::path(scene::sceneDirectory(scene_));
  const fs::path newFolder = fs::path(scene::sceneDirectory(copy));
  const std::string sceneFile = absolutePath(copy.path);
  std::set<std::string> taken;
  for (const scene::Layer& layer : copy.layers)
    for (const scene::PoseInstance& inst : layer.instances)
      if (inst.kind == scene::InstanceShape::Sculpt && !inst.sculptFile.empty())
        taken.insert(absolutePath(oldFolder / inst.sculptFile));
  for (std::size_t l = 0; l < copy.layers.size(); ++l)
    for (std::size_t i = 0; i < copy.layers[l].instances.size(); ++i) {
      scene::PoseInstance& inst = copy.layers[l].instances[i];
      if (inst.kind != scene::InstanceShape::Sculpt || !inst.sculptFile.empty()) continue;
      const std::string name =
          freeSculptName(newFolder, scene::defaultSculptFile(copy, static_cast<int>(l), static_cast<int>(i)), taken,
                         ownSculptFiles_, sceneFile);
      const std::string file = absolutePath(newFolder / name);
      taken.insert(file);
      // saveScene reads an instance's own path relative to the scene's old folder.
      inst.sculptFile = fs::path(file).lexically_relative(fs::absolute(oldFolder).lexically_normal()).generic_string();
    }
}

bool Document::saveAs(const std::string& path) {
  if (!rig_) return false;
  scene::Scene copy = scene_;
  copy.path = path;
  avoidForeignFiles(copy);
  const fs::path oldFolder = fs::path(scene::sceneDirectory(scene_));
  const auto files = sculptFilesOf(copy, oldFolder);
  // The files this save creates are the document's own (it may rename them later).
  std::vector<std::string> created;
  for (std::size_t l = 0; l < files.size(); ++l)
    for (std::size_t i = 0; i < files[l].size(); ++i) {
      std::error_code ec;
      const auto mine = ownSculptFiles_.find(files[l][i]);
      if (!files[l][i].empty() && scene_.layers[l].instances[i].sculptFile.empty() &&
          (!fs::exists(files[l][i], ec) || mine != ownSculptFiles_.end()))
        created.push_back(files[l][i]);
    }
  // Relative paths are rewritten for the new folder first, so a Save As
  // elsewhere still names the cage and the sculpt files it had.
  scene::Scene written = std::move(copy);
  written.path = scene_.path;
  scene::relocateScene(written, path);
  try {
    scene::saveScene(written, path);
  } catch (const InputError& e) {
    status_.error = e.what();
    return false;
  }
  scene_.path = path;
  scene_.cagePath = written.cagePath;
  scene_.animation.perVertex.pattern = written.animation.perVertex.pattern;
  for (std::size_t l = 0; l < scene_.layers.size(); ++l)
    for (std::size_t i = 0; i < scene_.layers[l].instances.size(); ++i) {
      std::string& file = scene_.layers[l].instances[i].sculptFile;
      if (!file.empty()) file = written.layers[l].instances[i].sculptFile;  // new ones stay named on save
    }
  untitled_ = false;
  const std::string sceneFile = absolutePath(path);
  for (const std::string& f : created) ownSculptFiles_[f] = sceneFile;
  // Only now that the scene on disk names the new files: drop the document's own
  // files it no longer names (an instance renamed or removed since they were written).
  std::set<std::string> named;
  for (const auto& layer : files) named.insert(layer.begin(), layer.end());
  for (auto it = ownSculptFiles_.begin(); it != ownSculptFiles_.end();) {
    std::error_code ec;
    if (it->second == sceneFile && !named.count(it->first)) {
      fs::remove(it->first, ec);
      it = ownSculptFiles_.erase(it);
    } else {
      ++it;
    }
  }
  markSaved();
  status_.message = "saved " + path + (editor_->sculptPending() ? " (the unstored sculpt is not in it: press I)" : "");
  return true;
}

std::string Document::autosavePath() const {
  if (scene_.path.empty()) return {};
  const std::filesystem::path p(scene_.path);
  return (p.parent_path() / (p.stem().string() + ".autosave.json")).string();
}

bool Document::autosave() {
  if (!rig_ || autosaved_ || scene_.path.empty()) return false;
  try {
    scene::Scene copy = scene_;
    // Inline every sculpt as a delta: the autosave must not write sculpt files
    // beside the scene (they belong to the last real save).
    for (int l = 0; l < static_cast<int>(copy.layers.size()); ++l)
      for (scene::PoseInstance& p : copy.layers[l].instances)
        // (A sculpt that does not fit its carrier cannot be compiled anyway: left as it is.)
        if (p.kind == scene::InstanceShape::Sculpt && p.shape.rows() == rig_->carrierPointCount(l)) {
          p.shape = rig_->carrierDeltaOf(l, p);
          p.kind = scene::InstanceShape::Delta;
          p.sculptFile.clear();
        }
    const std::string path = autosavePath();
    copy.path = path;
    scene::saveScene(copy, path);
  } catch (const InputError& e) {
    status_.error = "autosave: " + std::string(e.what());
    return false;
  }
  autosaved_ = true;
  return true;
}

}  // namespace squashpose::viewer
