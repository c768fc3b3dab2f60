// A layer's "pose": its tracker, features (with masks and channel names) and
// normalisation.
#include <set>

#include "base/did_you_mean.h"
#include "scene/pose_dimensions.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"

namespace squashpose::scene {

void SceneReader::readPose(const Json& v, const std::string& path, PoseSpaceSpec& pose) {
  if (!r_.object(v, path, sceneKeys("layers[].pose"), {"features"})) return;
  if (v.contains("tracker")) readTracker(v["tracker"], childPath(path, "tracker"), pose.tracker);
  int dimensions = 0;
  bool dimensionsKnown = true;
  if (v.contains("features") && r_.array(v["features"], childPath(path, "features"))) {
    const Json& features = v["features"];
    if (features.empty()) r_.problem(childPath(path, "features"), std::string(kNoFeaturesMessage));
    for (std::size_t i = 0; i < features.size(); ++i) {
      Feature f;
      if (readFeature(features[i], indexPath(childPath(path, "features"), i), f)) {
        dimensions += featureDimensions(f);
        pose.features.push_back(f);
      } else {
        dimensionsKnown = false;
      }
    }
  } else {
    dimensionsKnown = false;
  }
  if (dimensionsKnown)
    if (const auto repeated = firstRepeatedDimension(pose.features))
      r_.problem(indexPath(childPath(path, "features"), static_cast<std::size_t>(repeated->feature)),
                 repeatedDimensionMessage(*repeated));
  if (v.contains("difference"))
    if (auto d = r_.choice(v["difference"], childPath(path, "difference"), kDifferenceNames)) pose.difference = *d;
  if (v.contains("normalise"))
    readNormalise(v["normalise"], childPath(path, "normalise"), pose,
                  dimensionsKnown ? std::optional<int>(dimensions) : std::nullopt);
}

void SceneReader::readTracker(const Json& v, const std::string& path, Tracker& t) {
  if (v.is_string()) {
    if (valueNamed(kTrackerNames, v.get<std::string>()) == TrackerKind::Origin) return;
    r_.problem(path, "expected \"origin\", {\"vertex\": N}, {\"centroid\": [N, ...]} or {\"joint\": \"NAME\"}, got " +
                         describeJson(v) +
                         (didYouMean(v.get<std::string>(), {"origin"}) ? " (did you mean \"origin\"?)" : ""));
    return;
  }
  if (!v.is_object()) {
    r_.problem(path, "expected \"origin\", {\"vertex\": N}, {\"centroid\": [N, ...]} or {\"joint\": \"NAME\"}, got " +
                         describeJson(v));
    return;
  }
  if (!r_.object(v, path, sceneKeys("layers[].pose.tracker"))) return;
  if (v.size() != 1) {
    r_.problem(path, "give exactly one of \"vertex\", \"centroid\" or \"joint\"");
    return;
  }
  if (v.contains("joint")) {
    readJointTracker(v["joint"], childPath(path, "joint"), t);
  } else if (v.contains("vertex")) {
    const auto i = r_.integer(v["vertex"], childPath(path, "vertex"));
    if (!i || !checkVertex(*i, childPath(path, "vertex"))) return;
    t.kind = TrackerKind::Vertex;
    t.vertices = {*i};
  } else if (v.contains("centroid")) {
    const std::string cp = childPath(path, "centroid");
    if (!r_.array(v["centroid"], cp)) return;
    const Json& list = v["centroid"];
    if (list.empty()) r_.problem(cp, "needs at least one vertex");
    std::set<int> seen;
    std::vector<int> vertices;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto i = r_.integer(list[k], indexPath(cp, k));
      if (!i || !checkVertex(*i, indexPath(cp, k))) continue;
      if (!seen.insert(*i).second) r_.problem(indexPath(cp, k), "vertex " + std::to_string(*i) + " is listed twice");
      vertices.push_back(*i);
    }
    t.kind = TrackerKind::Centroid;
    t.vertices = vertices;
  }
}

/// {"joint": "NAME"}; whether the skin has it is the scene validation's rule.
void SceneReader::readJointTracker(const Json& v, const std::string& path, Tracker& t) {
  const auto name = r_.string(v, path);
  if (!name) return;
  t.kind = TrackerKind::Joint;
  t.joint = *name;
}

bool SceneReader::checkVertex(int i, const std::string& path) {
  if (i < 0) {
    r_.problem(path, "vertex " + std::to_string(i) + " is negative (vertices are 0-based)");
    return false;
  }
  if (cageLoaded_ && i >= scene_.cage.vertexCount()) {
    r_.problem(path, "vertex " + std::to_string(i) + " out of range (the cage has vertices 0.." +
                         std::to_string(scene_.cage.vertexCount() - 1) + ")");
    return false;
  }
  return true;
}

bool SceneReader::readFeature(const Json& v, const std::string& path, Feature& f) {
  if (!r_.object(v, path, sceneKeys("layers[].pose.features[]"), {"type"})) return false;
  if (!v.contains("type")) return false;
  const auto kind = r_.choice(v["type"], childPath(path, "type"), kFeatureKindNames);
  if (!kind) return false;
  f.kind = *kind;
  bool good = true;
  if (v.contains("mask")) {
    const std::string mp = childPath(path, "mask");
    if (!featureTakesMask(f.kind)) {
      // Appended, not `"\"" + name + ...`: gcc 12 warns falsely (-Wrestrict) on that form.
      std::string message = v["type"].get<std::string>();
      message.insert(0, 1, '"');
      message += "\" takes no mask (a mask applies to " + maskedFeatureList() + ")";
      r_.problem(mp, message);
      good = false;
    } else if (const auto mask = r_.string(v["mask"], mp)) {
      f.mask = {false, false, false};
      bool valid = !mask->empty();
      for (char c : *mask) {
        const int axis = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
        if (axis < 0 || f.mask[axis])
          valid = false;
        else
          f.mask[axis] = true;
      }
      if (!valid) {
        r_.problem(mp,
                   "expected a non-empty subset of \"xyz\" such as \"y\" or \"xz\", got " + describeJson(v["mask"]));
        good = false;
      }
    } else {
      good = false;
    }
  }
  if (f.kind == FeatureKind::Channel) {
    if (!v.contains("name")) {
      r_.problem(path, "a channel feature needs \"name\" (a channel of animation.channels)");
      return false;
    }
    const auto name = r_.string(v["name"], childPath(path, "name"));
    if (!name) return false;
    f.channel = *name;
    if (!scene_.animation.channels.count(*name)) {
      std::string message = "no channel \"" + *name + "\" in animation.channels";
      if (auto hint = didYouMean(*name, channelNames_)) message += " (did you mean \"" + *hint + "\"?)";
      r_.problem(childPath(path, "name"), message);
    }
  } else if (v.contains("name")) {
    r_.problem(childPath(path, "name"), "only a \"channel\" feature has a name");
    good = false;
  }
  return good;
}

void SceneReader::readNormalise(const Json& v, const std::string& path, PoseSpaceSpec& pose,
                                std::optional<int> dimensions) {
  if (v.is_string()) {
    if (auto n = r_.choice(v, path, kNormalisationNames)) pose.normalisation = *n;
    return;
  }
  if (!v.is_array()) {
    r_.problem(path, "expected \"stddev\", \"instances\", \"none\" or an array of scales, got " + describeJson(v));
    return;
  }
  pose.normalisation = Normalisation::Explicit;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto s = r_.number(v[i], indexPath(path, i));
    if (!s) continue;
    if (*s <= 0) r_.problem(indexPath(path, i), "a scale must be > 0, got " + describeJson(v[i]));
    pose.scales.push_back(*s);
  }
  if (dimensions && static_cast<int>(v.size()) != *dimensions)
    r_.problem(path, std::to_string(v.size()) + " scales for a pose space of " + std::to_string(*dimensions) +
                         " dimensions (one scale per dimension)");
}

}  // namespace squashpose::scene
