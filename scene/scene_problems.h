#pragma once
// The list findSceneProblems fills, section by section (scene_validation.cpp
// for the animation and output, scene_validation_layers.cpp for the layers).
// Internal to the scene library.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/scene_validation.h"

namespace squashpose::scene {

class SceneProblems {
 public:
  explicit SceneProblems(std::size_t limit) : limit_(limit) {}
  void add(const std::string& path, const std::string& message) {
    if (!full()) problems_.push_back({path, message});
  }
  bool full() const { return problems_.size() >= limit_; }
  std::vector<SceneProblem> take() { return std::move(problems_); }

 private:
  std::size_t limit_;
  std::vector<SceneProblem> problems_;
};

/// A layer's problems: name (unique among `scene.layers`), σ, λ, carrier, pose
/// space, instances. `firstWithName`, when given, maps each layer name seen so
/// far to its first layer (the layers are checked in order); else the earlier
/// layers are searched.
void findLayerProblems(const Scene& scene, std::size_t layer, SceneProblems& out,
                       std::unordered_map<std::string, std::size_t>* firstWithName = nullptr);

/// The glTF source's names (scene_validation_gltf.cpp): "mesh", and
/// animation.clip and scalesClip, each a clip of the glTF cage; a scene whose
/// cage is not glTF names none of them.
void findGltfSourceProblems(const Scene& scene, SceneProblems& out);
/// A joint tracker's joint: one of the glTF cage's skin.
void findJointTrackerProblems(const Scene& scene, const Tracker& tracker, const std::string& path, SceneProblems& out);

/// "[1, inf, 0]": a vector as a message shows it.
std::string vectorText(const Eigen::Vector3d& v);

}  // namespace squashpose::scene
