// The GLB's node and scene: the one node holding the mesh, shown at the first
// baked frame.
#include "bake/export_glb_parts.h"

namespace squashpose::bake::detail {

using tinygltf::Value;

tinygltf::Value sceneExtras(const deformer::Rig& rig, const deformer::ShotSamples& samples, int instanceTargets,
                            int frameTargets) {
  const subdiv::RefinerOptions& refinerOptions = rig.refiner().options();
  Value::Object info;
  info["fps"] = Value(samples.fps);
  info["shotFirstFrame"] = Value(samples.shot.first);
  info["firstFrame"] = Value(samples.frames.first);
  info["lastFrame"] = Value(samples.frames.last);
  info["level"] = Value(refinerOptions.level);
  info["limit"] = Value(refinerOptions.limit);
  info["instanceTargets"] = Value(instanceTargets);
  info["frameTargets"] = Value(frameTargets);
  Value::Object root;
  root["squashpose"] = Value(std::move(info));
  return Value(std::move(root));
}

void addNodeAndScene(tinygltf::Model& model, tinygltf::Mesh mesh, tinygltf::Animation animation,
                     const FrameTracks& tracks, tinygltf::Value extras, const std::string& name) {
  tinygltf::Node node;
  node.name = name;
  node.mesh = 0;
  node.translation = {tracks.translations[0], tracks.translations[1], tracks.translations[2]};
  node.rotation = {tracks.rotations[0], tracks.rotations[1], tracks.rotations[2], tracks.rotations[3]};
  node.scale = {tracks.scales[0], tracks.scales[1], tracks.scales[2]};
  for (int i = 0; i < tracks.targetCount; ++i) mesh.weights.push_back(tracks.weights[i]);

  model.meshes.push_back(std::move(mesh));
  model.nodes.push_back(std::move(node));
  model.animations.push_back(std::move(animation));
  tinygltf::Scene scene;
  scene.name = name;
  scene.nodes = {0};
  scene.extras = std::move(extras);
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
}

}  // namespace squashpose::bake::detail
