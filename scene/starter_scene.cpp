#include "scene/starter_scene.h"

#include <cmath>
#include <filesystem>

#include "base/error.h"
#include "cage/cage_io.h"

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

}  // namespace

Layer makeStarterLayer(const std::string& name) {
  Layer layer;
  layer.name = name;
  layer.poseSpace.tracker.kind = TrackerKind::Origin;
  constexpr int kUp = 1;  // scenes are Y-up
  layer.poseSpace.features = {axisFeature(FeatureKind::Velocity, kUp),
                              axisFeature(FeatureKind::Speed, kUp),
                              axisFeature(FeatureKind::Acceleration, kUp)};
  layer.poseSpace.difference = VelocityDifference::Central;
  layer.poseSpace.normalisation = Normalisation::Instances;
  layer.weights = WeightMode::Normalised;
  return layer;
}

Scene makeStarterScene(const std::string& cagePath, const std::string& scenePath,
                       const StarterOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    throw InputError("fps must be a finite number > 0");
  if (options.frames.first > options.frames.last)
    throw InputError("the frame range " + std::to_string(options.frames.first) + ":" +
                     std::to_string(options.frames.last) + " starts after it ends");
  Scene scene;
  scene.path = scenePath;
  scene.cage = cage::loadCage(cagePath);
  scene.cagePath = cageReference(cagePath, scenePath);
  scene.animation.fps = options.fps;
  scene.animation.range = options.frames;

  scene.layers.push_back(makeStarterLayer(options.layerName));
  return scene;
}

}  // namespace squashpose::scene
