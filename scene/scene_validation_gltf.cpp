// The scene validation's rules for a glTF cage's names: the mesh, the clips
// and a joint tracker's joint. The JSON reader only reads the names; a scene
// built in code (the module, the viewer) is checked by the same rules.
#include <string>
#include <vector>

#include "base/did_you_mean.h"
#include "base/error.h"
#include "cage/gltf.h"
#include "scene/frame_range.h"
#include "scene/json_reader.h"
#include "scene/scene_problems.h"

namespace squashpose::scene {

namespace {

constexpr const char* kNotGltf = " (the cage is not a .gltf or .glb file)";

/// A clip the cage has; the clip the instances were sculpted on (`spans`) is
/// sampled over every frame it spans, within a shot's limit.
void findClipProblem(const Scene& scene, const std::string& clip, const std::string& path, bool spans,
                     SceneProblems& out) {
  const GltfSource& gltf = scene.animation.gltf;
  if (clip.empty()) return;
  if (!gltf.character) {
    out.add(path, std::string("a clip needs a glTF cage") + kNotGltf);
    return;
  }
  try {
    const int index = cage::findGltfClip(*gltf.character, clip);
    if (spans && scene.animation.fps > 0)
      (void)gltfClipFrames(*gltf.character, index, scene.animation.range.first, scene.animation.fps);
  } catch (const InputError& e) {
    out.add(path, e.what());
  }
}

}  // namespace

void findGltfSourceProblems(const Scene& scene, SceneProblems& out) {
  const GltfSource& gltf = scene.animation.gltf;
  if (!gltf.mesh.empty() && !gltf.character)
    out.add("mesh", std::string("a mesh is chosen only in a glTF cage") + kNotGltf);
  findClipProblem(scene, gltf.clip, "animation.clip", false, out);
  findClipProblem(scene, gltf.scalesClip, "animation.scalesClip", true, out);
}

void findJointTrackerProblems(const Scene& scene, const Tracker& tracker, const std::string& path, SceneProblems& out) {
  const auto& character = scene.animation.gltf.character;
  if (!character) {
    out.add(path, std::string("a joint tracker needs a glTF cage") + kNotGltf);
    return;
  }
  if (character->jointNamed(tracker.joint) >= 0) return;
  std::vector<std::string> joints;
  for (int node : character->jointNodes) joints.push_back(character->nodes[static_cast<std::size_t>(node)].name);
  const auto hint = didYouMean(tracker.joint, joints);
  out.add(path, "no joint named " + describeJson(Json(tracker.joint)) + " in the skin" +
                    (hint ? " (did you mean " + describeJson(Json(*hint)) + "?)" : ""));
}

}  // namespace squashpose::scene
