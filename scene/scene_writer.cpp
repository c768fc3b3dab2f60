// sceneToJson / saveScene: Scene → JSON in the documented key order, plus the
// sculpt files it refers to.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

#include "base/file_io.h"
#include "base/staging_folder.h"
#include "cage/cage_io.h"
#include "base/error.h"
#include "scene/json_format.h"
#include "scene/json_reader.h"
#include "scene/names.h"
#include "scene/point_file.h"
#include "scene/scene_io.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;

/// A table name as a JSON string.
Json named(std::string_view name) { return std::string(name); }

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::string slug(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    out += keep ? c : '_';
  }
  return out.empty() ? "_" : out;
}

/// Sculpt file names (relative to the written scene) of the instances that have
/// no sculptFile, unique among themselves and the files already referenced.
std::map<std::pair<int, int>, std::string> newSculptFiles(const Scene& scene, const std::string& scenePath) {
  std::set<std::string> used;
  for (const Layer& l : scene.layers)
    for (const PoseInstance& i : l.instances)
      if (!i.sculptFile.empty()) used.insert(i.sculptFile);
  const std::string stem = scenePath.empty() ? "scene" : fs::path(scenePath).stem().string();
  std::map<std::pair<int, int>, std::string> out;
  for (std::size_t li = 0; li < scene.layers.size(); ++li) {
    const Layer& l = scene.layers[li];
    for (std::size_t ii = 0; ii < l.instances.size(); ++ii) {
      const PoseInstance& i = l.instances[ii];
      if (i.kind != InstanceShape::Sculpt || !i.sculptFile.empty()) continue;
      const std::string base = stem + "." + slug(l.name) + "." + slug(i.name);
      std::string name = base + ".obj";
      for (int n = 2; used.count(name); ++n) name = base + "-" + std::to_string(n) + ".obj";
      used.insert(name);
      out[{static_cast<int>(li), static_cast<int>(ii)}] = name;
    }
  }
  return out;
}

using Rebase = std::function<std::string(const std::string&)>;

Json curveJson(const ScalarCurve& c) {
  Json keys = Json::array();
  for (const ScalarKey& k : c.keys) {
    if (!k.inSlope && !k.outSlope) {
      keys.push_back(Json::array({k.frame, k.value}));
      continue;
    }
    Json key = {{"frame", k.frame}, {"value", k.value}};
    if (k.inSlope) key["in"] = *k.inSlope;
    if (k.outSlope) key["out"] = *k.outSlope;
    keys.push_back(key);
  }
  return {{"interpolation", named(nameOf(kInterpolationNames, c.interpolation))}, {"keys", keys}};
}

Json animationJson(const Animation& a, const Rebase& rebase) {
  Json out = {{"fps", a.fps}, {"frames", Json::array({a.range.first, a.range.last})}};
  if (!a.gltf.clip.empty()) out["clip"] = a.gltf.clip;
  if (!a.gltf.scalesClip.empty()) out["scalesClip"] = a.gltf.scalesClip;
  if (!a.transform.keys.empty()) {
    Json keys = Json::array();
    for (const TransformKey& k : a.transform.keys) {
      Json key = {{"frame", k.frame}, {"translate", vec3(k.translation)}};
      if (k.rotation.quaternion) {
        const Eigen::Quaterniond& q = *k.rotation.quaternion;
        key["quaternion"] = Json::array({q.w(), q.x(), q.y(), q.z()});
      } else if (k.rotation.eulerXyzDegrees) {
        key["rotate"] = vec3(*k.rotation.eulerXyzDegrees);
      }
      key["scale"] = vec3(k.scale);
      keys.push_back(key);
    }
    out["transform"] = {{"interpolation", named(nameOf(kInterpolationNames, a.transform.interpolation))},
                        {"keys", keys}};
  }
  if (!a.perVertex.pattern.empty())
    out["vertices"] = {{"pattern", rebase(a.perVertex.pattern)}, {"first", a.perVertex.firstFrame}};
  if (!a.channels.empty()) {
    Json channels = Json::object();
    // Appended, not assigned: the keys of a std::map are distinct, and
    // assigning would search the ordered object for each (quadratic).
    auto& object = channels.get_ref<Json::object_t&>();
    for (const auto& [name, curve] : a.channels) object.emplace_back(name, curveJson(curve));
    out["channels"] = channels;
  }
  return out;
}

Json poseJson(const PoseSpaceSpec& p) {
  Json tracker;
  switch (p.tracker.kind) {
    case TrackerKind::Origin:
      tracker = named(nameOf(kTrackerNames, TrackerKind::Origin));
      break;
    case TrackerKind::Vertex:
      tracker = {
          {named(nameOf(kTrackerNames, TrackerKind::Vertex)), p.tracker.vertices.empty() ? 0 : p.tracker.vertices[0]}};
      break;
    case TrackerKind::Centroid:
      tracker = {{named(nameOf(kTrackerNames, TrackerKind::Centroid)), p.tracker.vertices}};
      break;
    case TrackerKind::Joint:
      tracker = {{named(nameOf(kTrackerNames, TrackerKind::Joint)), p.tracker.joint}};
      break;
  }
  Json features = Json::array();
  for (const Feature& f : p.features) {
    Json feature = {{"type", named(featureKindName(f.kind))}};
    if (f.kind == FeatureKind::Channel) feature["name"] = f.channel;
    if (featureTakesMask(f.kind)) {
      std::string mask;
      for (int k = 0; k < 3; ++k)
        if (f.mask[k]) mask += "xyz"[k];
      feature["mask"] = mask;
    }
    features.push_back(feature);
  }
  Json normalise;
  switch (p.normalisation) {
    case Normalisation::StdDev:
    case Normalisation::Instances:
    case Normalisation::None:
      normalise = named(nameOf(kNormalisationNames, p.normalisation));
      break;
    case Normalisation::Explicit:
      normalise = p.scales;
      break;
  }
  return {{"tracker", tracker},
          {"features", features},
          {"difference", named(nameOf(kDifferenceNames, p.difference))},
          {"normalise", normalise}};
}

Json instanceJson(const PoseInstance& i, const std::string& sculptRef) {
  Json out = {{"name", i.name}, {"frame", i.frame}, {"enabled", i.enabled}};
  switch (i.kind) {
    case InstanceShape::Null:
      out[std::string(nameOf(kInstanceShapeNames, i.kind))] = true;
      break;
    case InstanceShape::Sculpt:
      out[std::string(nameOf(kInstanceShapeNames, i.kind))] = sculptRef;
      break;
    case InstanceShape::Delta: {
      Json deltas = Json::array();
      for (Eigen::Index r = 0; r < i.shape.rows(); ++r)
        deltas.push_back(Json::array({i.shape(r, 0), i.shape(r, 1), i.shape(r, 2)}));
      out[std::string(nameOf(kInstanceShapeNames, i.kind))] = deltas;
      break;
    }
  }
  return out;
}

Json layerJson(const Layer& l, int layerIndex, const Rebase& rebase,
               const std::map<std::pair<int, int>, std::string>& newFiles) {
  Json out = {{"name", l.name}, {"enabled", l.enabled}, {"pose", poseJson(l.poseSpace)}};
  if (l.sigma) out["sigma"] = *l.sigma;
  out["lambda"] = l.lambda;
  out["weights"] = weightModeName(l.weights);
  if (l.carrier == CarrierKind::Cage) {
    out["carrier"] = named(nameOf(kCarrierNames, CarrierKind::Cage));
  } else {
    out["carrier"] = {{named(nameOf(kCarrierNames, CarrierKind::Lattice)),
                       {{"points", l.lattice.points},
                        {"padding", l.lattice.padding},
                        {"basis", named(nameOf(kLatticeBasisNames, l.lattice.basis))}}}};
  }
  Json instances = Json::array();
  for (std::size_t ii = 0; ii < l.instances.size(); ++ii) {
    const PoseInstance& i = l.instances[ii];
    std::string ref;
    if (i.kind == InstanceShape::Sculpt) {
      const auto found = newFiles.find({layerIndex, static_cast<int>(ii)});
      ref = found != newFiles.end() ? found->second : rebase(i.sculptFile);
    }
    instances.push_back(instanceJson(i, ref));
  }
  out["instances"] = instances;
  return out;
}

std::string sceneText(const Scene& scene, const Rebase& rebase,
                      const std::map<std::pair<int, int>, std::string>& newFiles) {
  Json doc = {{"squashpose", 1}, {"cage", rebase(scene.cagePath)}};
  if (!scene.animation.gltf.mesh.empty()) doc["mesh"] = scene.animation.gltf.mesh;
  if (scene.schemeOverride) doc["scheme"] = named(cage::schemeName(*scene.schemeOverride));
  doc["animation"] = animationJson(scene.animation, rebase);
  Json layers = Json::array();
  for (std::size_t li = 0; li < scene.layers.size(); ++li)
    layers.push_back(layerJson(scene.layers[li], static_cast<int>(li), rebase, newFiles));
  doc["layers"] = layers;
  Json output = {{"level", scene.output.level}};
  if (scene.output.viewportLevel) output["viewportLevel"] = *scene.output.viewportLevel;
  output["limit"] = scene.output.limit;
  output["formats"] = scene.output.formats;
  if (!scene.output.name.empty()) output["name"] = scene.output.name;
  doc["output"] = output;
  return formatJson(doc);
}

fs::path folderOf(const std::string& scenePath) {
  const fs::path parent = fs::path(scenePath).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/// `file` relative to `folder` when it is inside it (a subfolder included),
/// else empty.
fs::path pathInside(const fs::path& file, const fs::path& folder) {
  std::error_code ec;
  const fs::path rel = fs::weakly_canonical(file, ec).lexically_relative(fs::weakly_canonical(folder, ec));
  if (ec || rel.empty() || rel.is_absolute() || *rel.begin() == "..") return {};
  return rel;
}

/// The text a sculpt file holds: the cage with the sculpted positions (so it
/// opens in any modeller with its faces and tags), or bare lattice points.
std::string sculptText(const Scene& scene, const Layer& layer, const PoseInstance& i) {
  if (layer.carrier == CarrierKind::Cage && i.shape.rows() == scene.cage.vertexCount() && scene.cage.faceCount() > 0) {
    cage::Cage sculpt = scene.cage;
    sculpt.restPositions = i.shape;
    return "# squashpose sculpt \"" + i.name + "\" of layer \"" + layer.name + "\", frame " + std::to_string(i.frame) +
           "\n" + cage::writeObjText(sculpt);
  }
  return writePointFile(i.shape, "squashpose lattice sculpt \"" + i.name + "\" of layer \"" + layer.name +
                                     "\", frame " + std::to_string(i.frame) + ": points x fastest, then y, then z");
}

/// True if `file` already holds exactly `shape` (then it is left untouched,
/// keeping whatever else the artist's tool wrote in it).
bool fileHolds(const fs::path& file, const Points3d& shape) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  try {
    const PointFile existing = parsePointFile(readWholeFile(file.string()), file.string());
    return existing.points.rows() == shape.rows() && existing.points == shape;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

std::string sceneDirectory(const Scene& scene) { return folderOf(scene.path).string(); }

std::string defaultSculptFile(const Scene& scene, int layer, int instance) {
  const auto files = newSculptFiles(scene, scene.path);
  const auto found = files.find({layer, instance});
  if (found != files.end()) return found->second;
  const std::string stem = scene.path.empty() ? "scene" : fs::path(scene.path).stem().string();
  return stem + "." + slug(scene.layers.at(layer).name) + "." +
         slug(scene.layers.at(layer).instances.at(instance).name) + ".obj";
}

std::string sceneToJson(const Scene& scene) {
  return sceneText(
      scene, [](const std::string& p) { return p; }, newSculptFiles(scene, scene.path));
}

void saveScene(const Scene& scene, const std::string& path) {
  // Nothing is written that the loader would refuse (scene_validation.h).
  if (scene.cagePath.empty())
    throw InputError(path + ": cage: expected a file name, got \"\" (give the scene the path of its cage file)");
  validateScene(scene, {}, path);
  const fs::path oldDir = folderOf(scene.path);
  const fs::path newDir = folderOf(path);
  std::error_code ec;
  const bool sameFolder = scene.path.empty() || fs::equivalent(oldDir, newDir, ec) ||
                          fs::weakly_canonical(oldDir, ec) == fs::weakly_canonical(newDir, ec);
  // Relative paths keep naming the same files when the scene moves folders.
  const Rebase rebase = [&](const std::string& p) -> std::string {
    if (p.empty() || sameFolder || fs::path(p).is_absolute()) return p;
    std::error_code e;
    const fs::path target = fs::weakly_canonical(oldDir / p, e);
    const fs::path rel = target.lexically_relative(fs::weakly_canonical(newDir, e));
    return rel.empty() ? target.generic_string() : rel.generic_string();
  };

  const auto newFiles = newSculptFiles(scene, path);
  // Everything the save writes is staged beside the scene and moved into place
  // together (base/staging_folder.h): a save interrupted at any point leaves
  // the old scene and sculpts, or the new ones. The staging folder creates the
  // scene's folder for a "save as" into a new one, and removes it on failure.
  StagingFolder staging(newDir, fs::path(path).stem().string());
  std::vector<std::string> staged;
  try {
    for (std::size_t li = 0; li < scene.layers.size(); ++li) {
      const Layer& layer = scene.layers[li];
      for (std::size_t ii = 0; ii < layer.instances.size(); ++ii) {
        const PoseInstance& i = layer.instances[ii];
        if (i.kind != InstanceShape::Sculpt) continue;
        const auto found = newFiles.find({static_cast<int>(li), static_cast<int>(ii)});
        fs::path file = found != newFiles.end() ? newDir / found->second : fs::path(i.sculptFile);
        if (found == newFiles.end() && file.is_relative()) file = oldDir / file;
        if (fileHolds(file, i.shape)) continue;
        const fs::path inside = pathInside(file, newDir);
        if (inside.empty()) {
          // A sculpt outside the scene's folder cannot be moved in with the
          // rest (it may be on another file system): written first, on its own.
          writeFileAtomically(file.string(), sculptText(scene, layer, i));
          continue;
        }
        const fs::path target = staging.path() / inside;
        fs::create_directories(target.parent_path(), ec);
        writeFileAtomically(target.string(), sculptText(scene, layer, i));
        // Two instances may share a file: it is moved once (the last one written wins, as before).
        if (std::find(staged.begin(), staged.end(), target.string()) == staged.end()) staged.push_back(target.string());
      }
    }
    const fs::path target = staging.path() / fs::path(path).filename();
    writeFileAtomically(target.string(), sceneText(scene, rebase, newFiles));
    // The scene last: moved in order, it never refers to a sculpt not yet in place.
    staged.push_back(target.string());
    staging.commit(staged);
  } catch (const InputError& e) {
    throw InputError(staging.inFinalTerms(e.what()));
  }
}

}  // namespace squashpose::scene
