// The "animation" section: fps, frame range, transform keys, channels and
// per-vertex frames.
#include "base/error.h"
#include "scene/per_vertex_files.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {

void SceneReader::readAnimation(const Json& v, const std::string& path) {
  if (!r_.object(v, path, sceneKeys("animation"))) return;
  Animation& a = scene_.animation;
  if (v.contains("fps"))
    if (const auto fps = r_.number(v["fps"], childPath(path, "fps"))) {
      if (*fps > 0)
        a.fps = *fps;
      else
        r_.problem(childPath(path, "fps"), "must be > 0, got " + describeJson(v["fps"]));
    }
  if (v.contains("frames")) readFrames(v["frames"], childPath(path, "frames"));
  if (v.contains("clip")) readClip(v["clip"], "clip", a.gltf.clip);
  if (v.contains("scalesClip")) readClip(v["scalesClip"], "scalesClip", a.gltf.scalesClip);
  if (v.contains("transform")) readTransform(v["transform"], childPath(path, "transform"));
  if (v.contains("channels")) readChannels(v["channels"], childPath(path, "channels"));
  if (v.contains("vertices")) readVertices(v["vertices"], childPath(path, "vertices"));
  loadVertices();  // after "frames", wherever the file puts it: the range decides which files
}

void SceneReader::readFrames(const Json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) {
    r_.problem(path, "expected [first, last], got " + describeJson(v));
    return;
  }
  const auto first = r_.integer(v[0], indexPath(path, 0));
  const auto last = r_.integer(v[1], indexPath(path, 1));
  if (!first || !last) return;
  if (const auto problem = frameRangeProblem(*first, *last)) {
    r_.problem(path, *problem);
    return;
  }
  scene_.animation.range = {*first, *last};
}

void SceneReader::readTransform(const Json& v, const std::string& path) {
  if (!r_.object(v, path, sceneKeys("animation.transform"), {"keys"})) return;
  TransformTrack& t = scene_.animation.transform;
  t.interpolation = kFileDefaultInterpolation;  // what a file without the key has always meant
  if (v.contains("interpolation"))
    if (auto i = r_.choice(v["interpolation"], childPath(path, "interpolation"), kInterpolationNames)) {
      if (*i == Interpolation::Bezier)
        r_.problem(childPath(path, "interpolation"), kTransformBezierRefusal);
      else
        t.interpolation = *i;
    }
  if (!v.contains("keys") || !r_.array(v["keys"], childPath(path, "keys"))) return;
  const Json& keys = v["keys"];
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string kp = indexPath(childPath(path, "keys"), i);
    if (!r_.object(keys[i], kp, sceneKeys("animation.transform.keys[]"), {"frame"})) continue;
    const Json& k = keys[i];
    TransformKey key;
    if (!k.contains("frame")) continue;
    const auto frame = r_.number(k["frame"], childPath(kp, "frame"));
    if (!frame) continue;
    key.frame = *frame;
    if (!t.keys.empty() && key.frame <= t.keys.back().frame)
      r_.problem(childPath(kp, "frame"), keyOrderMessage(describeJson(k["frame"])));
    if (k.contains("translate"))
      if (auto x = r_.vector3(k["translate"], childPath(kp, "translate"))) key.translation = *x;
    if (k.contains("rotate") && k.contains("quaternion")) r_.problem(kp, "give \"rotate\" or \"quaternion\", not both");
    if (k.contains("rotate")) key.rotation.eulerXyzDegrees = r_.vector3(k["rotate"], childPath(kp, "rotate"));
    if (k.contains("quaternion"))
      if (auto q = r_.numbers(k["quaternion"], childPath(kp, "quaternion"), 4)) {
        const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
        if (quat.norm() < 1e-12)
          r_.problem(childPath(kp, "quaternion"), kZeroQuaternionMessage);
        else
          key.rotation.quaternion = quat;
      }
    if (k.contains("scale"))
      if (auto s = r_.vector3(k["scale"], childPath(kp, "scale"))) {
        if ((s->array() == 0).any()) r_.problem(childPath(kp, "scale"), kZeroScaleMessage);
        key.scale = *s;
      }
    t.keys.push_back(key);
  }
}

void SceneReader::readChannels(const Json& v, const std::string& path) {
  if (!v.is_object()) {  // its keys are channel names, so there is no fixed key list
    r_.problem(path, "expected an object of named channels, got " + describeJson(v));
    return;
  }
  for (const auto& [name, curve] : v.items()) {
    const std::string cp = childPath(path, name);
    if (name.empty()) {
      r_.problem(path, kEmptyChannelNameMessage);
      continue;
    }
    channelNames_.push_back(name);
    ScalarCurve c;
    readCurve(curve, cp, c);
    scene_.animation.channels[name] = c;
  }
}

void SceneReader::readCurve(const Json& v, const std::string& path, ScalarCurve& c) {
  if (!r_.object(v, path, sceneKeys("animation.channels.*"), {"keys"})) return;
  c.interpolation = kFileDefaultInterpolation;  // what a file without the key has always meant
  if (v.contains("interpolation"))
    if (auto i = r_.choice(v["interpolation"], childPath(path, "interpolation"), kInterpolationNames))
      c.interpolation = *i;
  if (!v.contains("keys") || !r_.array(v["keys"], childPath(path, "keys"))) return;
  const Json& keys = v["keys"];
  if (keys.empty()) r_.problem(childPath(path, "keys"), kNoChannelKeysMessage);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string kp = indexPath(childPath(path, "keys"), i);
    ScalarKey key;
    if (keys[i].is_array()) {
      const auto pair = r_.numbers(keys[i], kp, 2);
      if (!pair) continue;
      key.frame = (*pair)[0];
      key.value = (*pair)[1];
    } else if (keys[i].is_object()) {
      const Json& k = keys[i];
      if (!r_.object(k, kp, sceneKeys("animation.channels.*.keys[]"), {"frame", "value"})) continue;
      if (!k.contains("frame") || !k.contains("value")) continue;
      const auto frame = r_.number(k["frame"], childPath(kp, "frame"));
      const auto value = r_.number(k["value"], childPath(kp, "value"));
      if (!frame || !value) continue;
      key.frame = *frame;
      key.value = *value;
      if (k.contains("in")) key.inSlope = r_.number(k["in"], childPath(kp, "in"));
      if (k.contains("out")) key.outSlope = r_.number(k["out"], childPath(kp, "out"));
    } else {
      r_.problem(kp, "expected [frame, value] or {\"frame\": ..., \"value\": ...}, got " + describeJson(keys[i]));
      continue;
    }
    if (!c.keys.empty() && key.frame <= c.keys.back().frame)
      r_.problem(kp, keyOrderMessage("frame " + Json(key.frame).dump()));
    c.keys.push_back(key);
  }
}

void SceneReader::readVertices(const Json& v, const std::string& path) {
  if (!r_.object(v, path, sceneKeys("animation.vertices"), {"pattern"})) return;
  PerVertexAnimation& pv = scene_.animation.perVertex;
  if (v.contains("first"))
    if (auto f = r_.integer(v["first"], childPath(path, "first"))) pv.firstFrame = *f;
  if (!v.contains("pattern")) return;
  const auto pattern = r_.string(v["pattern"], childPath(path, "pattern"));
  if (!pattern) return;
  pv.pattern = *pattern;
  try {
    (void)formatFramePath(*pattern, pv.firstFrame);  // checks the frame field
  } catch (const InputError& e) {
    r_.problem(childPath(path, "pattern"), e.what());
    return;
  }
  vertices_ = path;
}

/// animation.clip / scalesClip: a clip of the glTF cage, by name (or index);
/// whether the cage has it is the scene validation's rule (gltfSourceProblems).
void SceneReader::readClip(const Json& v, const std::string& key, std::string& clip) {
  if (const auto name = r_.string(v, childPath("animation", key))) clip = *name;
}

// Runs after the whole animation is read: the frame range decides which files.
void SceneReader::loadVertices() {
  if (vertices_.empty() || !cageLoaded_) return;
  PerVertexAnimation& pv = scene_.animation.perVertex;
  const FrameRange range = scene_.animation.range;
  if (pv.firstFrame > range.first) {
    r_.problem(childPath(vertices_, "first"), std::to_string(pv.firstFrame) + " is after the shot's first frame " +
                                                  std::to_string(range.first) +
                                                  " (the sequence must cover every frame)");
    return;
  }
  try {
    PerVertexAnimation loaded =
        loadPerVertexSequence(pv.pattern, pv.firstFrame, range.last, scene_.cage, dir_.string());
    pv.positions = std::move(loaded.positions);
  } catch (const InputError& e) {
    r_.problem(vertices_, e.what());
  }
}

}  // namespace squashpose::scene
