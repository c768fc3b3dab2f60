#include "scene/scene_keys.h"

#include <cassert>

namespace squashpose::scene {

const std::vector<SceneKeyPlace>& sceneKeyPlaces() {
  static const std::vector<SceneKeyPlace> places = {
      {"", {"squashpose", "cage", "mesh", "scheme", "animation", "layers", "output"}},
      {"animation", {"fps", "frames", "clip", "scalesClip", "transform", "vertices", "channels"}},
      {"animation.transform", {"interpolation", "keys"}},
      {"animation.transform.keys[]", {"frame", "translate", "rotate", "quaternion", "scale"}},
      {"animation.vertices", {"pattern", "first"}},
      {"animation.channels.*", {"interpolation", "keys"}},
      {"animation.channels.*.keys[]", {"frame", "value", "in", "out"}},
      {"layers[]", {"name", "enabled", "pose", "sigma", "lambda", "weights", "carrier", "instances"}},
      {"layers[].pose", {"tracker", "features", "difference", "normalise"}},
      {"layers[].pose.tracker", {"vertex", "centroid", "joint"}},
      {"layers[].pose.features[]", {"type", "mask", "name"}},
      {"layers[].carrier", {"lattice"}},
      {"layers[].carrier.lattice", {"points", "padding", "basis"}},
      {"layers[].instances[]", {"name", "frame", "enabled", "null", "sculpt", "deltas"}},
      {"output", {"level", "viewportLevel", "limit", "formats", "name"}},
  };
  return places;
}

const std::vector<std::string>& sceneKeys(const std::string& place) {
  for (const SceneKeyPlace& p : sceneKeyPlaces())
    if (p.place == place) return p.keys;
  assert(false && "unknown scene key place");
  static const std::vector<std::string> none;
  return none;
}

}  // namespace squashpose::scene
