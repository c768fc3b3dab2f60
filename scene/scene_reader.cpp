// parseScene / loadScene: JSON → Scene, every problem reported with its path.
#include <algorithm>
#include <filesystem>
#include <set>

#include "base/file_io.h"
#include "cage/cage_io.h"
#include "base/error.h"
#include "base/did_you_mean.h"
#include "scene/json_reader.h"
#include "scene/per_vertex_files.h"
#include "scene/point_file.h"
#include "scene/scene_io.h"
#include "scene/scene_keys.h"

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;

constexpr int kSceneVersion = 1;
constexpr int kMaxLatticePoints = 64;  // per axis; 64³ dofs is already far beyond "few"

const std::vector<std::pair<std::string, Interpolation>> kInterpolations = {
    {"step", Interpolation::Step},
    {"linear", Interpolation::Linear},
    {"catmull-rom", Interpolation::CatmullRom},
    {"bezier", Interpolation::Bezier}};
const std::vector<std::pair<std::string, cage::Scheme>> kSchemes = {
    {"catmark", cage::Scheme::CatmullClark},
    {"loop", cage::Scheme::Loop},
    {"bilinear", cage::Scheme::Bilinear}};
const std::vector<std::pair<std::string, FeatureKind>> kFeatures = {
    {"position", FeatureKind::Position}, {"velocity", FeatureKind::Velocity},
    {"acceleration", FeatureKind::Acceleration}, {"speed", FeatureKind::Speed},
    {"direction", FeatureKind::Direction}, {"channel", FeatureKind::Channel}};
const std::vector<std::pair<std::string, LatticeBasis>> kBases = {
    {"bernstein", LatticeBasis::Bernstein}, {"bspline", LatticeBasis::BSpline}};
const std::vector<std::string> kFormats = {"glb", "obj", "csv", "png"};

bool isVectorFeature(FeatureKind k) {
  return k == FeatureKind::Position || k == FeatureKind::Velocity ||
         k == FeatureKind::Acceleration || k == FeatureKind::Direction;
}

class SceneReader {
 public:
  SceneReader(const std::string& path, Scene& scene)
      : r_(path), scene_(scene), dir_(fs::path(path).parent_path()) {}

  void read(const Json& doc) {
    if (!r_.object(doc, "", sceneKeys(""), {"squashpose", "cage"})) {
      r_.throwIfProblems();
    }
    if (doc.contains("squashpose"))
      if (const auto v = r_.integer(doc["squashpose"], "squashpose"); v && *v != kSceneVersion)
        r_.problem("squashpose", "unsupported scene version " + std::to_string(*v) +
                                     " (this build reads version " +
                                     std::to_string(kSceneVersion) + ")");
    if (doc.contains("scheme")) scene_.schemeOverride = r_.choice(doc["scheme"], "scheme", kSchemes);
    if (doc.contains("cage")) readCage(doc["cage"]);
    if (doc.contains("animation")) readAnimation(doc["animation"], "animation");
    if (doc.contains("layers") && r_.array(doc["layers"], "layers")) {
      const Json& layers = doc["layers"];
      for (std::size_t i = 0; i < layers.size(); ++i) readLayer(layers[i], indexPath("layers", i));
    }
    if (doc.contains("output")) readOutput(doc["output"], "output");
    r_.throwIfProblems();
  }

 private:
  // ------------------------------------------------------------------ files

  /// The path as written, resolved against the scene's folder; "" (after a
  /// problem) if the file does not exist.
  std::string existingFile(const std::string& written, const std::string& path) {
    fs::path p(written);
    if (p.is_relative()) p = (dir_ / p).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      r_.problem(path, "file not found: " + p.string() +
                           (fs::path(written).is_relative() ? " (relative to the scene file)" : ""));
      return "";
    }
    return p.string();
  }

  void readCage(const Json& v) {
    const auto written = r_.string(v, "cage");
    if (!written) return;
    scene_.cagePath = *written;
    if (written->empty()) {
      r_.problem("cage", "expected a file name, got \"\"");
      return;
    }
    const std::string file = existingFile(*written, "cage");
    if (file.empty()) return;
    try {
      cage::LoadReport report;  // non-fatal findings are the viewer's and inspect's to show
      scene_.cage = cage::loadCage(file, scene_.schemeOverride.value_or(cage::Scheme::CatmullClark),
                                   &report);
      cageLoaded_ = true;
    } catch (const InputError& e) {
      r_.problem("cage", e.what());
    }
  }

  // -------------------------------------------------------------- animation

  void readAnimation(const Json& v, const std::string& path) {
    if (!r_.object(v, path, sceneKeys("animation"))) return;
    Animation& a = scene_.animation;
    if (v.contains("fps"))
      if (const auto fps = r_.number(v["fps"], childPath(path, "fps"))) {
        if (*fps > 0) a.fps = *fps;
        else r_.problem(childPath(path, "fps"), "must be > 0, got " + describeJson(v["fps"]));
      }
    if (v.contains("frames")) readFrames(v["frames"], childPath(path, "frames"));
    if (v.contains("transform")) readTransform(v["transform"], childPath(path, "transform"));
    if (v.contains("channels")) readChannels(v["channels"], childPath(path, "channels"));
    if (v.contains("vertices")) readVertices(v["vertices"], childPath(path, "vertices"));
    loadVertices();  // after "frames", wherever the file puts it: the range decides which files
  }

  void readFrames(const Json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 2) {
      r_.problem(path, "expected [first, last], got " + describeJson(v));
      return;
    }
    const auto first = r_.integer(v[0], indexPath(path, 0));
    const auto last = r_.integer(v[1], indexPath(path, 1));
    if (!first || !last) return;
    if (*first > *last) {
      r_.problem(path, "reversed range [" + std::to_string(*first) + ", " + std::to_string(*last) +
                           "] (the first frame must not be after the last)");
      return;
    }
    scene_.animation.range = {*first, *last};
  }

  void readTransform(const Json& v, const std::string& path) {
    if (!r_.object(v, path, sceneKeys("animation.transform"), {"keys"})) return;
    TransformTrack& t = scene_.animation.transform;
    if (v.contains("interpolation"))
      if (auto i = r_.choice(v["interpolation"], childPath(path, "interpolation"), kInterpolations))
        t.interpolation = *i;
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
        r_.problem(childPath(kp, "frame"), describeJson(k["frame"]) +
                                               " is not after the previous key's frame (keys go "
                                               "in increasing frame order)");
      if (k.contains("translate"))
        if (auto x = r_.vector3(k["translate"], childPath(kp, "translate"))) key.translation = *x;
      if (k.contains("rotate") && k.contains("quaternion"))
        r_.problem(kp, "give \"rotate\" or \"quaternion\", not both");
      if (k.contains("rotate"))
        key.rotation.eulerXyzDegrees = r_.vector3(k["rotate"], childPath(kp, "rotate"));
      if (k.contains("quaternion"))
        if (auto q = r_.numbers(k["quaternion"], childPath(kp, "quaternion"), 4)) {
          const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
          if (quat.norm() < 1e-12)
            r_.problem(childPath(kp, "quaternion"), "must not be zero ([w, x, y, z])");
          else key.rotation.quaternion = quat;
        }
      if (k.contains("scale"))
        if (auto s = r_.vector3(k["scale"], childPath(kp, "scale"))) {
          if ((s->array() == 0).any())
            r_.problem(childPath(kp, "scale"), "a zero scale flattens the object; use a small "
                                               "non-zero value");
          key.scale = *s;
        }
      t.keys.push_back(key);
    }
  }

  void readChannels(const Json& v, const std::string& path) {
    if (!v.is_object()) {  // its keys are channel names, so there is no fixed key list
      r_.problem(path, "expected an object of named channels, got " + describeJson(v));
      return;
    }
    for (const auto& [name, curve] : v.items()) {
      const std::string cp = childPath(path, name);
      if (name.empty()) {
        r_.problem(path, "a channel needs a non-empty name");
        continue;
      }
      channelNames_.push_back(name);
      ScalarCurve c;
      readCurve(curve, cp, c);
      scene_.animation.channels[name] = c;
    }
  }

  void readCurve(const Json& v, const std::string& path, ScalarCurve& c) {
    if (!r_.object(v, path, sceneKeys("animation.channels.*"), {"keys"})) return;
    if (v.contains("interpolation"))
      if (auto i = r_.choice(v["interpolation"], childPath(path, "interpolation"), kInterpolations))
        c.interpolation = *i;
    if (!v.contains("keys") || !r_.array(v["keys"], childPath(path, "keys"))) return;
    const Json& keys = v["keys"];
    if (keys.empty()) r_.problem(childPath(path, "keys"), "a channel needs at least one key");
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
        r_.problem(kp, "expected [frame, value] or {\"frame\": ..., \"value\": ...}, got " +
                           describeJson(keys[i]));
        continue;
      }
      if (!c.keys.empty() && key.frame <= c.keys.back().frame)
        r_.problem(kp, "frame " + Json(key.frame).dump() +
                           " is not after the previous key's frame (keys go in increasing frame "
                           "order)");
      c.keys.push_back(key);
    }
  }

  void readVertices(const Json& v, const std::string& path) {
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

  // Runs after the whole animation is read: the frame range decides which files.
  void loadVertices() {
    if (vertices_.empty() || !cageLoaded_) return;
    PerVertexAnimation& pv = scene_.animation.perVertex;
    const FrameRange range = scene_.animation.range;
    if (pv.firstFrame > range.first) {
      r_.problem(childPath(vertices_, "first"),
                 std::to_string(pv.firstFrame) + " is after the shot's first frame " +
                     std::to_string(range.first) + " (the sequence must cover every frame)");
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

  // ----------------------------------------------------------------- layers

  void readLayer(const Json& v, const std::string& path) {
    Layer layer;
    if (!r_.object(v, path, sceneKeys("layers[]"), {"name", "pose"})) {
      scene_.layers.push_back(layer);
      return;
    }
    if (v.contains("name"))
      if (auto name = r_.string(v["name"], childPath(path, "name"))) {
        layer.name = *name;
        if (name->empty()) r_.problem(childPath(path, "name"), "must not be empty");
        for (std::size_t i = 0; i < scene_.layers.size(); ++i)
          if (!name->empty() && scene_.layers[i].name == *name)
            r_.problem(childPath(path, "name"), "\"" + *name + "\" is already the name of layers[" +
                                                    std::to_string(i) + "]");
      }
    if (v.contains("enabled"))
      if (auto e = r_.boolean(v["enabled"], childPath(path, "enabled"))) layer.enabled = *e;
    if (v.contains("pose")) readPose(v["pose"], childPath(path, "pose"), layer.poseSpace);
    if (v.contains("sigma"))
      if (auto s = r_.number(v["sigma"], childPath(path, "sigma"))) {
        if (*s > 0) layer.sigma = *s;
        else r_.problem(childPath(path, "sigma"), "must be > 0, got " + describeJson(v["sigma"]) +
                                                      " (omit it to use the suggested σ)");
      }
    if (v.contains("lambda"))
      if (auto l = r_.number(v["lambda"], childPath(path, "lambda"))) {
        if (*l >= 0) layer.lambda = *l;
        else r_.problem(childPath(path, "lambda"), "must be >= 0, got " + describeJson(v["lambda"]));
      }
    bool carrierKnown = true;
    if (v.contains("carrier"))
      carrierKnown = readCarrier(v["carrier"], childPath(path, "carrier"), layer);
    std::optional<int> dofs;
    if (carrierKnown) {
      if (layer.carrier == CarrierKind::Lattice)
        dofs = layer.lattice.points[0] * layer.lattice.points[1] * layer.lattice.points[2];
      else if (cageLoaded_)
        dofs = scene_.cage.vertexCount();
    }
    if (v.contains("instances") && r_.array(v["instances"], childPath(path, "instances"))) {
      const Json& instances = v["instances"];
      for (std::size_t i = 0; i < instances.size(); ++i)
        readInstance(instances[i], indexPath(childPath(path, "instances"), i), layer, dofs);
    }
    scene_.layers.push_back(std::move(layer));
  }

  void readPose(const Json& v, const std::string& path, PoseSpaceSpec& pose) {
    if (!r_.object(v, path, sceneKeys("layers[].pose"), {"features"})) return;
    if (v.contains("tracker")) readTracker(v["tracker"], childPath(path, "tracker"), pose.tracker);
    int dimensions = 0;
    bool dimensionsKnown = true;
    if (v.contains("features") && r_.array(v["features"], childPath(path, "features"))) {
      const Json& features = v["features"];
      if (features.empty()) r_.problem(childPath(path, "features"), "a pose space needs at least one feature");
      for (std::size_t i = 0; i < features.size(); ++i) {
        Feature f;
        if (readFeature(features[i], indexPath(childPath(path, "features"), i), f)) {
          dimensions += isVectorFeature(f.kind) ? static_cast<int>(f.mask[0] + f.mask[1] + f.mask[2]) : 1;
          pose.features.push_back(f);
        } else {
          dimensionsKnown = false;
        }
      }
    } else {
      dimensionsKnown = false;
    }
    if (v.contains("normalise"))
      readNormalise(v["normalise"], childPath(path, "normalise"), pose,
                    dimensionsKnown ? std::optional<int>(dimensions) : std::nullopt);
  }

  void readTracker(const Json& v, const std::string& path, Tracker& t) {
    if (v.is_string()) {
      if (v.get<std::string>() == "origin") return;
      r_.problem(path, "expected \"origin\", {\"vertex\": N} or {\"centroid\": [N, ...]}, got " +
                           describeJson(v) +
                           (didYouMean(v.get<std::string>(), {"origin"}) ? " (did you mean \"origin\"?)" : ""));
      return;
    }
    if (!v.is_object()) {
      r_.problem(path, "expected \"origin\", {\"vertex\": N} or {\"centroid\": [N, ...]}, got " +
                           describeJson(v));
      return;
    }
    if (!r_.object(v, path, sceneKeys("layers[].pose.tracker"))) return;
    if (v.size() != 1) {
      r_.problem(path, "give exactly one of \"vertex\" or \"centroid\"");
      return;
    }
    if (v.contains("vertex")) {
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
        if (!seen.insert(*i).second)
          r_.problem(indexPath(cp, k), "vertex " + std::to_string(*i) + " is listed twice");
        vertices.push_back(*i);
      }
      t.kind = TrackerKind::Centroid;
      t.vertices = vertices;
    }
  }

  bool checkVertex(int i, const std::string& path) {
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

  bool readFeature(const Json& v, const std::string& path, Feature& f) {
    if (!r_.object(v, path, sceneKeys("layers[].pose.features[]"), {"type"})) return false;
    if (!v.contains("type")) return false;
    const auto kind = r_.choice(v["type"], childPath(path, "type"), kFeatures);
    if (!kind) return false;
    f.kind = *kind;
    bool good = true;
    if (v.contains("mask")) {
      const std::string mp = childPath(path, "mask");
      if (!isVectorFeature(f.kind)) {
        r_.problem(mp, "\"" + v["type"].get<std::string>() +
                           "\" is a scalar feature; a mask applies to position, velocity, "
                           "acceleration and direction");
        good = false;
      } else if (const auto mask = r_.string(v["mask"], mp)) {
        f.mask = {false, false, false};
        bool valid = !mask->empty();
        for (char c : *mask) {
          const int axis = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
          if (axis < 0 || f.mask[axis]) valid = false;
          else f.mask[axis] = true;
        }
        if (!valid) {
          r_.problem(mp, "expected a non-empty subset of \"xyz\" such as \"y\" or \"xz\", got " +
                             describeJson(v["mask"]));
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

  void readNormalise(const Json& v, const std::string& path, PoseSpaceSpec& pose,
                     std::optional<int> dimensions) {
    if (v.is_string()) {
      if (auto n = r_.choice<Normalisation>(v, path, {{"stddev", Normalisation::StdDev},
                                                      {"none", Normalisation::None}}))
        pose.normalisation = *n;
      return;
    }
    if (!v.is_array()) {
      r_.problem(path, "expected \"stddev\", \"none\" or an array of scales, got " + describeJson(v));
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
      r_.problem(path, std::to_string(v.size()) + " scales for a pose space of " +
                           std::to_string(*dimensions) + " dimensions (one scale per dimension)");
  }

  bool readCarrier(const Json& v, const std::string& path, Layer& layer) {
    if (v.is_string()) {
      if (v.get<std::string>() == "cage") return true;
      std::string message = "expected \"cage\" or {\"lattice\": {...}}, got " + describeJson(v);
      if (auto hint = didYouMean(v.get<std::string>(), {"cage", "lattice"}))
        message += " (did you mean " + (*hint == "cage" ? std::string("\"cage\"") : "{\"lattice\": {}}") + "?)";
      r_.problem(path, message);
      return false;
    }
    if (!v.is_object()) {
      r_.problem(path, "expected \"cage\" or {\"lattice\": {...}}, got " + describeJson(v));
      return false;
    }
    if (!r_.object(v, path, sceneKeys("layers[].carrier"), {"lattice"}) || !v.contains("lattice"))
      return false;
    const std::string lp = childPath(path, "lattice");
    const Json& l = v["lattice"];
    if (!r_.object(l, lp, sceneKeys("layers[].carrier.lattice"))) return false;
    layer.carrier = CarrierKind::Lattice;
    bool good = true;
    if (l.contains("points")) {
      const std::string pp = childPath(lp, "points");
      if (!l["points"].is_array() || l["points"].size() != 3) {
        r_.problem(pp, "expected [l, m, n] points per axis, got " + describeJson(l["points"]));
        good = false;
      } else {
        for (std::size_t k = 0; k < 3; ++k) {
          const auto n = r_.integer(l["points"][k], indexPath(pp, k));
          if (!n) good = false;
          else if (*n < 2 || *n > kMaxLatticePoints) {
            r_.problem(indexPath(pp, k), "expected 2.." + std::to_string(kMaxLatticePoints) +
                                             " points per axis, got " + std::to_string(*n));
            good = false;
          } else {
            layer.lattice.points[k] = *n;
          }
        }
      }
    }
    if (l.contains("padding"))
      if (auto p = r_.number(l["padding"], childPath(lp, "padding"))) {
        if (*p >= 0) layer.lattice.padding = *p;
        else r_.problem(childPath(lp, "padding"), "must be >= 0, got " + describeJson(l["padding"]));
      }
    if (l.contains("basis"))
      if (auto b = r_.choice(l["basis"], childPath(lp, "basis"), kBases)) layer.lattice.basis = *b;
    if (good && layer.lattice.basis == LatticeBasis::BSpline)
      for (int n : layer.lattice.points)
        if (n < 4) {
          r_.problem(childPath(lp, "points"), "a \"bspline\" lattice needs at least 4 points per axis");
          break;
        }
    return good;
  }

  void readInstance(const Json& v, const std::string& path, Layer& layer, std::optional<int> dofs) {
    if (!r_.object(v, path, sceneKeys("layers[].instances[]"), {"name", "frame"})) return;
    PoseInstance inst;
    if (v.contains("name"))
      if (auto name = r_.string(v["name"], childPath(path, "name"))) {
        inst.name = *name;
        if (name->empty()) r_.problem(childPath(path, "name"), "must not be empty");
        for (std::size_t i = 0; i < layer.instances.size(); ++i)
          if (!name->empty() && layer.instances[i].name == *name)
            r_.problem(childPath(path, "name"), "\"" + *name + "\" is already the name of instances[" +
                                                    std::to_string(i) + "]");
      }
    if (v.contains("frame"))
      if (auto f = r_.integer(v["frame"], childPath(path, "frame"))) inst.frame = *f;
    if (v.contains("enabled"))
      if (auto e = r_.boolean(v["enabled"], childPath(path, "enabled"))) inst.enabled = *e;
    const int shapes = static_cast<int>(v.contains("null") + v.contains("sculpt") + v.contains("deltas"));
    if (shapes != 1) {
      r_.problem(path, std::string(shapes == 0 ? "give one of" : "give only one of") +
                           " \"null\": true, \"sculpt\": FILE or \"deltas\": [[dx, dy, dz], ...]");
    } else if (v.contains("null")) {
      if (auto n = r_.boolean(v["null"], childPath(path, "null")); n && !*n)
        r_.problem(childPath(path, "null"), "must be true (for a shape, give \"sculpt\" or \"deltas\" instead)");
      inst.kind = InstanceShape::Null;
    } else if (v.contains("sculpt")) {
      inst.kind = InstanceShape::Sculpt;
      readSculpt(v["sculpt"], childPath(path, "sculpt"), layer, dofs, inst);
    } else {
      inst.kind = InstanceShape::Delta;
      readDeltas(v["deltas"], childPath(path, "deltas"), dofs, inst);
    }
    layer.instances.push_back(std::move(inst));
  }

  std::string dofsText(const Layer& layer, int dofs) const {
    if (layer.carrier == CarrierKind::Lattice)
      return std::to_string(dofs) + " lattice points (" + std::to_string(layer.lattice.points[0]) +
             "x" + std::to_string(layer.lattice.points[1]) + "x" +
             std::to_string(layer.lattice.points[2]) + ")";
    return std::to_string(dofs) + " cage vertices";
  }

  void readSculpt(const Json& v, const std::string& path, const Layer& layer,
                  std::optional<int> dofs, PoseInstance& inst) {
    const auto written = r_.string(v, path);
    if (!written) return;
    inst.sculptFile = *written;
    const std::string file = existingFile(*written, path);
    if (file.empty()) return;
    try {
      const std::string text = readWholeFile(file);
      PointFile points = parsePointFile(text, file);
      if (dofs && points.points.rows() != *dofs) {
        r_.problem(path, file + " has " + std::to_string(points.points.rows()) +
                             " points, the carrier has " + dofsText(layer, *dofs));
        return;
      }
      if (layer.carrier == CarrierKind::Cage && points.hasFaces && cageLoaded_) {
        const cage::Cage sculpt = cage::parseObj(text, file);
        if (sculpt.faceVertexCounts != scene_.cage.faceVertexCounts ||
            sculpt.faceVertexIndices != scene_.cage.faceVertexIndices) {
          r_.problem(path, file + ": faces differ from the cage's (a sculpt must keep the cage's "
                                  "vertex order and faces)");
          return;
        }
      }
      inst.shape = std::move(points.points);
    } catch (const InputError& e) {
      r_.problem(path, e.what());
    }
  }

  void readDeltas(const Json& v, const std::string& path, std::optional<int> dofs,
                  PoseInstance& inst) {
    if (!r_.array(v, path)) return;
    Points3d deltas(static_cast<Eigen::Index>(v.size()), 3);
    bool good = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto d = r_.vector3(v[i], indexPath(path, i));
      if (!d) {
        good = false;
        if (r_.problemCount() > 40) break;  // a huge broken array: the first problems suffice
        continue;
      }
      deltas.row(static_cast<Eigen::Index>(i)) = d->transpose();
    }
    if (dofs && static_cast<int>(v.size()) != *dofs) {
      r_.problem(path, std::to_string(v.size()) + " deltas, the carrier has " +
                           std::to_string(*dofs) + " points (one [dx, dy, dz] per point)");
      return;
    }
    if (good) inst.shape = std::move(deltas);
  }

  // ----------------------------------------------------------------- output

  void readOutput(const Json& v, const std::string& path) {
    if (!r_.object(v, path, sceneKeys("output"))) return;
    OutputSettings& o = scene_.output;
    if (v.contains("level"))
      if (auto l = r_.integer(v["level"], childPath(path, "level"))) {
        if (*l >= 0 && *l <= 6) o.level = *l;
        else r_.problem(childPath(path, "level"), "expected 0..6, got " + std::to_string(*l));
      }
    if (v.contains("limit"))
      if (auto l = r_.boolean(v["limit"], childPath(path, "limit"))) o.limit = *l;
    if (v.contains("formats") && r_.array(v["formats"], childPath(path, "formats"))) {
      o.formats.clear();
      const Json& formats = v["formats"];
      for (std::size_t i = 0; i < formats.size(); ++i) {
        const std::string fp = indexPath(childPath(path, "formats"), i);
        const auto f = r_.string(formats[i], fp);
        if (!f) continue;
        if (std::find(kFormats.begin(), kFormats.end(), *f) == kFormats.end()) {
          r_.unknownChoice(fp, *f, kFormats);
          continue;
        }
        if (std::find(o.formats.begin(), o.formats.end(), *f) != o.formats.end())
          r_.problem(fp, "\"" + *f + "\" is listed twice");
        else o.formats.push_back(*f);
      }
    }
    if (v.contains("name"))
      if (auto n = r_.string(v["name"], childPath(path, "name"))) {
        if (n->find_first_of("/\\") != std::string::npos)
          r_.problem(childPath(path, "name"), "a base name without folders, got " + describeJson(v["name"]));
        else o.name = *n;
      }
  }

 private:
  JsonReader r_;
  Scene& scene_;
  fs::path dir_;
  bool cageLoaded_ = false;
  std::vector<std::string> channelNames_;
  std::string vertices_;  // path of a valid animation.vertices, whose frames load after "frames"
};

}  // namespace

Scene parseScene(std::string_view text, const std::string& path) {
  const Json doc = parseJsonText(text, path);
  Scene scene;
  scene.path = path;
  SceneReader reader(path, scene);
  reader.read(doc);
  return scene;
}

Scene loadScene(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": scene file not found");
  return parseScene(readWholeFile(path), path);
}

}  // namespace squashpose::scene
