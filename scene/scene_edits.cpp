#include "scene/scene_edits.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/error.h"
#include "scene/frame_range.h"

namespace squashpose::scene {

namespace {

// Appended piece by piece: GCC 12 misreports `"literal" + std::string` chains (-Wrestrict).
std::string quoted(const std::string& name) {
  std::string out = "\"";
  out += name;
  out += '"';
  return out;
}

std::string layerLabel(int index, const std::string& name) {
  std::string out = "layers[";
  out += std::to_string(index);
  out += "] ";
  out += quoted(name);
  return out;
}

template <typename Taken>
std::string firstFree(const std::string& base, Taken taken) {
  if (!taken(base)) return base;
  for (int n = 2;; ++n) {
    std::string candidate = base;
    candidate += '-';
    candidate += std::to_string(n);
    if (!taken(candidate)) return candidate;
  }
}

bool layerNameTaken(const Scene& scene, const std::string& name, int except) {
  for (int l = 0; l < static_cast<int>(scene.layers.size()); ++l)
    if (l != except && scene.layers[l].name == name) return true;
  return false;
}

void checkLayerName(const Scene& scene, const std::string& name, int except) {
  if (name.empty()) throw InputError("a layer needs a non-empty name");
  for (int l = 0; l < static_cast<int>(scene.layers.size()); ++l)
    if (l != except && scene.layers[l].name == name)
      throw InputError(quoted(name) + " is already the name of " + layerLabel(l, name));
}

void checkChannelName(const Scene& scene, const std::string& name) {
  if (name.empty()) throw InputError("a channel needs a non-empty name");
  if (scene.animation.channels.count(name)) throw InputError("there is already a channel " + quoted(name));
}

void checkLayerIndex(const Scene& scene, int index) {
  if (index < 0 || index >= static_cast<int>(scene.layers.size()))
    throw InputError("no layer " + std::to_string(index));
}

std::string relativeFrom(const std::filesystem::path& oldDir, const std::filesystem::path& newDir,
                         const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(oldDir / path, ec), ec);
  const fs::path rel = target.lexically_relative(fs::weakly_canonical(fs::absolute(newDir, ec), ec));
  return rel.empty() ? target.generic_string() : rel.generic_string();
}

std::filesystem::path folderOfScene(const std::string& scenePath) {
  const std::filesystem::path parent = std::filesystem::path(scenePath).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

void relocateScene(Scene& scene, const std::string& newPath) {
  const std::filesystem::path oldDir = folderOfScene(scene.path), newDir = folderOfScene(newPath);
  std::error_code ec;
  if (std::filesystem::equivalent(oldDir, newDir, ec) || std::filesystem::absolute(oldDir, ec).lexically_normal() ==
                                                             std::filesystem::absolute(newDir, ec).lexically_normal()) {
    scene.path = newPath;  // the same folder: every path reads as written
    return;
  }
  scene.cagePath = relativeFrom(oldDir, newDir, scene.cagePath);
  scene.animation.perVertex.pattern = relativeFrom(oldDir, newDir, scene.animation.perVertex.pattern);
  for (Layer& layer : scene.layers)
    for (PoseInstance& instance : layer.instances)
      instance.sculptFile = relativeFrom(oldDir, newDir, instance.sculptFile);
  scene.path = newPath;
}

std::string unusedLayerName(const Scene& scene, const std::string& base) {
  return firstFree(base, [&](const std::string& n) { return layerNameTaken(scene, n, -1); });
}

std::string unusedChannelName(const Scene& scene, const std::string& base) {
  return firstFree(base, [&](const std::string& n) { return scene.animation.channels.count(n) > 0; });
}

void insertLayer(Scene& scene, int index, Layer layer) {
  checkLayerName(scene, layer.name, -1);
  index = std::clamp(index, 0, static_cast<int>(scene.layers.size()));
  scene.layers.insert(scene.layers.begin() + index, std::move(layer));
}

void removeLayer(Scene& scene, int index) {
  checkLayerIndex(scene, index);
  scene.layers.erase(scene.layers.begin() + index);
}

void renameLayer(Scene& scene, int index, const std::string& name) {
  checkLayerIndex(scene, index);
  checkLayerName(scene, name, index);
  scene.layers[static_cast<std::size_t>(index)].name = name;
}

void moveLayer(Scene& scene, int from, int to) {
  checkLayerIndex(scene, from);
  checkLayerIndex(scene, to);
  Layer moved = std::move(scene.layers[static_cast<std::size_t>(from)]);
  scene.layers.erase(scene.layers.begin() + from);
  scene.layers.insert(scene.layers.begin() + to, std::move(moved));
}

void addChannel(Scene& scene, const std::string& name, double frame, double value, Interpolation interpolation) {
  checkChannelName(scene, name);
  ScalarCurve curve;
  curve.interpolation = interpolation;
  curve.keys.push_back({frame, value, std::nullopt, std::nullopt});
  scene.animation.channels.emplace(name, std::move(curve));
}

void renameChannel(Scene& scene, const std::string& from, const std::string& to) {
  auto found = scene.animation.channels.find(from);
  if (found == scene.animation.channels.end()) throw InputError("no channel " + quoted(from));
  if (from == to) return;
  checkChannelName(scene, to);
  ScalarCurve curve = std::move(found->second);
  scene.animation.channels.erase(found);
  scene.animation.channels.emplace(to, std::move(curve));
  for (Layer& layer : scene.layers)
    for (Feature& f : layer.poseSpace.features)
      if (f.kind == FeatureKind::Channel && f.channel == from) f.channel = to;
}

std::vector<std::string> channelReaders(const Scene& scene, const std::string& name) {
  std::vector<std::string> readers;
  for (int l = 0; l < static_cast<int>(scene.layers.size()); ++l) {
    const Layer& layer = scene.layers[static_cast<std::size_t>(l)];
    for (std::size_t f = 0; f < layer.poseSpace.features.size(); ++f)
      if (layer.poseSpace.features[f].kind == FeatureKind::Channel && layer.poseSpace.features[f].channel == name)
        readers.push_back(layerLabel(l, layer.name) + " features[" + std::to_string(f) + "]");
  }
  return readers;
}

void removeChannel(Scene& scene, const std::string& name) {
  if (!scene.animation.channels.count(name)) throw InputError("no channel " + quoted(name));
  const std::vector<std::string> readers = channelReaders(scene, name);
  if (!readers.empty()) {
    std::string list;
    for (const std::string& r : readers) list += (list.empty() ? "" : ", ") + r;
    throw InputError("channel " + quoted(name) + " is read by " + list + ": change those features first");
  }
  scene.animation.channels.erase(name);
}

void keyChannel(ScalarCurve& curve, double frame, double value) {
  auto at = std::lower_bound(curve.keys.begin(), curve.keys.end(), frame,
                             [](const ScalarKey& k, double f) { return k.frame < f; });
  if (at != curve.keys.end() && at->frame == frame) {
    at->value = value;
    return;
  }
  curve.keys.insert(at, ScalarKey{frame, value, std::nullopt, std::nullopt});
}

void removeChannelKey(ScalarCurve& curve, double frame) {
  auto at = std::find_if(curve.keys.begin(), curve.keys.end(), [&](const ScalarKey& k) { return k.frame == frame; });
  if (at == curve.keys.end()) throw InputError("no key at frame " + std::to_string(frame));
  if (curve.keys.size() == 1) throw InputError("a channel needs at least one key: remove the channel instead");
  curve.keys.erase(at);
}

void showGltfClip(Scene& scene, const std::string& clip) {
  GltfSource& gltf = scene.animation.gltf;
  if (gltf.empty()) throw InputError("a clip can be chosen only for a glTF cage (the cage is " + scene.cagePath + ")");
  const int index = cage::findGltfClip(*gltf.character, clip);
  if (gltf.scalesClip.empty()) gltf.scalesClip = gltf.clip;
  gltf.clip = cage::gltfClipLabel(*gltf.character, index);
  scene.animation.range = gltfClipFrames(*gltf.character, index, scene.animation.range.first, scene.animation.fps);
}

}  // namespace squashpose::scene
