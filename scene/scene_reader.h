#pragma once
// The scene loader's state while it reads one document: the Scene being filled,
// the problems found so far, and what later sections need from earlier ones
// (whether the cage loaded, the channel names, where animation.vertices is).
// One method per JSON object of docs/scene-format.md; the methods of each
// document section live in their own file (scene_read_<section>.cpp).
// Internal to the scene library.
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "scene/json_reader.h"
#include "scene/names.h"
#include "scene/scene.h"

namespace squashpose::scene {

constexpr int kSceneVersion = 1;
constexpr int kMaxLatticePoints = 64;  // per axis; 64³ dofs is already far beyond "few"

class SceneReader {
 public:
  SceneReader(const std::string& path, Scene& scene)
      : r_(path), scene_(scene), dir_(std::filesystem::path(path).parent_path()) {}

  /// Reads the whole document into the scene; throws InputError with every problem.
  void read(const Json& doc);

 private:
  // files (scene_reader.cpp)
  std::string existingFile(const std::string& written, const std::string& path);
  void readCage(const Json& v);

  // animation (scene_read_animation.cpp)
  void readAnimation(const Json& v, const std::string& path);
  void readFrames(const Json& v, const std::string& path);
  void readTransform(const Json& v, const std::string& path);
  void readChannels(const Json& v, const std::string& path);
  void readCurve(const Json& v, const std::string& path, ScalarCurve& c);
  void readVertices(const Json& v, const std::string& path);
  void loadVertices();
  void readClip(const Json& v, const std::string& key, std::string& clip);

  // layers and carriers (scene_read_layers.cpp)
  void readLayer(const Json& v, const std::string& path);
  bool readCarrier(const Json& v, const std::string& path, Layer& layer);

  // pose space (scene_read_pose.cpp)
  void readPose(const Json& v, const std::string& path, PoseSpaceSpec& pose);
  void readTracker(const Json& v, const std::string& path, Tracker& t);
  void readJointTracker(const Json& v, const std::string& path, Tracker& t);
  bool checkVertex(int i, const std::string& path);
  bool readFeature(const Json& v, const std::string& path, Feature& f);
  void readNormalise(const Json& v, const std::string& path, PoseSpaceSpec& pose, std::optional<int> dimensions);

  // pose instances (scene_read_instances.cpp)
  void readInstance(const Json& v, const std::string& path, Layer& layer, std::optional<int> dofs);
  void readSculpt(const Json& v, const std::string& path, const Layer& layer, std::optional<int> dofs,
                  PoseInstance& inst);
  void readDeltas(const Json& v, const std::string& path, std::optional<int> dofs, PoseInstance& inst);

  // output (scene_read_output.cpp)
  void readOutput(const Json& v, const std::string& path);

  JsonReader r_;
  Scene& scene_;
  std::filesystem::path dir_;
  bool cageLoaded_ = false;
  std::vector<std::string> channelNames_;
  std::string vertices_;  // path of a valid animation.vertices, whose frames load after "frames"
  // The first layer with each name, and the first instance of the layer being read.
  std::unordered_map<std::string, std::size_t> layerNames_;
  std::unordered_map<std::string, std::size_t> instanceNames_;
};

}  // namespace squashpose::scene
