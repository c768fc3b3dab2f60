#include "scene/starter_scene.h"

#include <cmath>
#include <filesystem>

#include "base/error.h"
#include "cage/cage_io.h"
#include "cage/gltf.h"
#include "scene/frame_range.h"

namespace squashpose::scene {

namespace {

namespace fs = std::filesystem;

// The cage as the scene file will name it: relative to the scene's folder, so
// the pair can move together.
std::string cageReference(const std::string& cagePath, const std::string& scenePath) {
  std::error_code ec;
  const fs::path cage = fs::weakly_canonical(fs::absolute(cagePath, ec), ec);
  fs::path sceneDir = fs::absolute(scenePath, ec).parent_path();
  sceneDir = fs::weakly_canonical(sceneDir, ec);
  const fs::path relative = cage.lexically_relative(sceneDir);
  return relative.empty() ? cage.generic_string() : relative.generic_string();
}

Feature axisFeature(FeatureKind kind, int axis) {
  Feature f;
  f.kind = kind;
  f.mask = {axis == 0, axis == 1, axis == 2};
  return f;
}

/// The joint a character's starter layer tracks: the first of the skin that
/// the clip translates (the hips carry the body's motion), else the first.
std::string starterJoint(const cage::GltfCharacter& c, int clip) {
  if (clip >= 0)
    for (int node : c.jointNodes)
      for (const cage::GltfChannel& ch : c.clips[static_cast<std::size_t>(clip)].channels)
        if (ch.node == node && ch.path == cage::GltfChannelPath::Translation)
          return c.nodes[static_cast<std::size_t>(node)].name;
  return c.nodes[static_cast<std::size_t>(c.jointNodes.front())].name;
}

/// A glTF cage: the mesh, its clip and the range the clip spans.
void useGltf(Scene& scene, const std::string& cagePath, const StarterOptions& options) {
  auto character = std::make_shared<cage::GltfCharacter>(cage::loadGltf(cagePath, {options.mesh}));
  scene.cage = character->cage;
  GltfSource& gltf = scene.animation.gltf;
  gltf.mesh = options.mesh.empty()
                  ? (character->meshName.empty() ? std::to_string(character->meshIndex) : character->meshName)
                  : options.mesh;
  int clip = -1;
  if (!options.clip.empty())
    clip = cage::findGltfClip(*character, options.clip);
  else if (!character->clips.empty())
    clip = 0;
  if (clip >= 0) gltf.clip = cage::gltfClipLabel(*character, clip);
  if (!options.frames && clip >= 0) scene.animation.range = gltfClipFrames(*character, clip, 1, options.fps);
  if (character->skinned && !scene.layers.empty()) {
    scene.layers[0].poseSpace.tracker.kind = TrackerKind::Joint;
    scene.layers[0].poseSpace.tracker.joint = starterJoint(*character, clip);
  }
  gltf.character = std::move(character);
}

}  // namespace

Layer makeStarterLayer(const std::string& name) {
  Layer layer;
  layer.name = name;
  layer.poseSpace.tracker.kind = TrackerKind::Origin;
  constexpr int kUp = 1;  // scenes are Y-up
  layer.poseSpace.features = {axisFeature(FeatureKind::Velocity, kUp), axisFeature(FeatureKind::Speed, kUp),
                              axisFeature(FeatureKind::Acceleration, kUp)};
  layer.poseSpace.difference = VelocityDifference::Central;
  layer.poseSpace.normalisation = Normalisation::Instances;
  layer.weights = WeightMode::Normalised;
  return layer;
}

Scene makeStarterScene(const std::string& cagePath, const std::string& scenePath, const StarterOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps)) throw InputError("fps must be a finite number > 0");
  if (options.frames && options.frames->first > options.frames->last)
    throw InputError("the frame range " + std::to_string(options.frames->first) + ":" +
                     std::to_string(options.frames->last) + " starts after it ends");
  Scene scene;
  scene.path = scenePath;
  scene.cagePath = cageReference(cagePath, scenePath);
  scene.animation.fps = options.fps;
  scene.animation.range = options.frames.value_or(FrameRange{1, 48});
  scene.layers.push_back(makeStarterLayer(options.layerName));
  if (cage::isGltfPath(cagePath)) {
    useGltf(scene, cagePath, options);
  } else {
    if (!options.mesh.empty() || !options.clip.empty())
      throw InputError(cagePath + ": a mesh and a clip are chosen only in a glTF file");
    scene.cage = cage::loadCage(cagePath);
  }
  return scene;
}

}  // namespace squashpose::scene
