// A "layers[]" entry: name, enabled, σ, λ, weight mode, its carrier (cage or lattice), then
// its pose space and instances (scene_read_pose.cpp, scene_read_instances.cpp).
#include "base/did_you_mean.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/names.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {

void SceneReader::readLayer(const Json& v, const std::string& path) {
  Layer layer;
  if (!r_.object(v, path, sceneKeys("layers[]"), {"name", "pose"})) {
    scene_.layers.push_back(layer);
    return;
  }
  if (v.contains("name"))
    if (auto name = r_.string(v["name"], childPath(path, "name"))) {
      layer.name = *name;
      if (name->empty())
        r_.problem(childPath(path, "name"), kEmptyNameMessage);
      else if (const auto [it, added] = layerNames_.emplace(*name, scene_.layers.size()); !added)
        r_.problem(childPath(path, "name"), duplicateNameMessage(*name, "layers", it->second));
    }
  if (v.contains("enabled"))
    if (auto e = r_.boolean(v["enabled"], childPath(path, "enabled"))) layer.enabled = *e;
  if (v.contains("pose")) readPose(v["pose"], childPath(path, "pose"), layer.poseSpace);
  if (v.contains("sigma"))
    if (auto s = r_.number(v["sigma"], childPath(path, "sigma"))) {
      if (*s > 0)
        layer.sigma = *s;
      else
        r_.problem(childPath(path, "sigma"),
                   "must be > 0, got " + describeJson(v["sigma"]) + " (omit it to use the suggested σ)");
    }
  if (v.contains("lambda"))
    if (auto l = r_.number(v["lambda"], childPath(path, "lambda"))) {
      if (*l >= 0)
        layer.lambda = *l;
      else
        r_.problem(childPath(path, "lambda"), "must be >= 0, got " + describeJson(v["lambda"]));
    }
  if (v.contains("weights"))
    if (auto w = r_.choice(v["weights"], childPath(path, "weights"), kWeightModeNames)) layer.weights = *w;
  bool carrierKnown = true;
  if (v.contains("carrier")) carrierKnown = readCarrier(v["carrier"], childPath(path, "carrier"), layer);
  std::optional<int> dofs;
  if (carrierKnown && (layer.carrier == CarrierKind::Lattice || cageLoaded_)) dofs = carrierDofs(layer, scene_.cage);
  if (v.contains("instances") && r_.array(v["instances"], childPath(path, "instances"))) {
    const Json& instances = v["instances"];
    instanceNames_.clear();
    for (std::size_t i = 0; i < instances.size(); ++i)
      readInstance(instances[i], indexPath(childPath(path, "instances"), i), layer, dofs);
  }
  scene_.layers.push_back(std::move(layer));
}

bool SceneReader::readCarrier(const Json& v, const std::string& path, Layer& layer) {
  if (v.is_string()) {
    if (valueNamed(kCarrierNames, v.get<std::string>()) == CarrierKind::Cage) return true;
    std::string message = "expected \"cage\" or {\"lattice\": {...}}, got " + describeJson(v);
    if (auto hint = didYouMean(v.get<std::string>(), namesOf(kCarrierNames)))
      message += " (did you mean " + (*hint == "cage" ? std::string("\"cage\"") : "{\"lattice\": {}}") + "?)";
    r_.problem(path, message);
    return false;
  }
  if (!v.is_object()) {
    r_.problem(path, "expected \"cage\" or {\"lattice\": {...}}, got " + describeJson(v));
    return false;
  }
  if (!r_.object(v, path, sceneKeys("layers[].carrier"), {"lattice"}) || !v.contains("lattice")) return false;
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
        if (!n)
          good = false;
        else if (*n < 2 || *n > kMaxLatticePoints) {
          r_.problem(indexPath(pp, k), "expected 2.." + std::to_string(kMaxLatticePoints) + " points per axis, got " +
                                           std::to_string(*n));
          good = false;
        } else {
          layer.lattice.points[k] = *n;
        }
      }
    }
  }
  if (l.contains("padding"))
    if (auto p = r_.number(l["padding"], childPath(lp, "padding"))) {
      if (*p >= 0)
        layer.lattice.padding = *p;
      else
        r_.problem(childPath(lp, "padding"), "must be >= 0, got " + describeJson(l["padding"]));
    }
  if (l.contains("basis"))
    if (auto b = r_.choice(l["basis"], childPath(lp, "basis"), kLatticeBasisNames)) layer.lattice.basis = *b;
  if (good && layer.lattice.basis == LatticeBasis::BSpline)
    for (int n : layer.lattice.points)
      if (n < 4) {
        r_.problem(childPath(lp, "points"), "a \"bspline\" lattice needs at least 4 points per axis");
        break;
      }
  return good;
}

}  // namespace squashpose::scene
