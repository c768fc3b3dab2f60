// findSceneProblems for one layer: name, σ, λ, carrier, pose space, instances,
// in the loader's words (scene_read_layers, _pose, _instances).
#include <cmath>
#include <set>
#include <unordered_map>

#include "base/number_text.h"
#include "scene/json_reader.h"
#include "scene/names.h"
#include "scene/pose_dimensions.h"
#include "scene/scene_problems.h"
#include "scene/scene_reader.h"

namespace squashpose::scene {

std::string carrierDofsText(const Layer& layer, int dofs) {
  if (layer.carrier == CarrierKind::Lattice)
    return std::to_string(dofs) + " lattice points (" + std::to_string(layer.lattice.points[0]) + "x" +
           std::to_string(layer.lattice.points[1]) + "x" + std::to_string(layer.lattice.points[2]) + ")";
  return std::to_string(dofs) + " cage vertices";
}

std::string deltaCountMessage(std::size_t deltas, int dofs) {
  return std::to_string(deltas) + " deltas, the carrier has " + std::to_string(dofs) +
         " points (one [dx, dy, dz] per point)";
}

int carrierDofs(const Layer& layer, const cage::Cage& cage) {
  if (layer.carrier == CarrierKind::Lattice)
    return layer.lattice.points[0] * layer.lattice.points[1] * layer.lattice.points[2];
  return cage.vertexCount();
}

namespace {

void findVertexProblem(int v, int vertexCount, const std::string& path, SceneProblems& out) {
  if (v < 0)
    out.add(path, "vertex " + std::to_string(v) + " is negative (vertices are 0-based)");
  else if (v >= vertexCount)
    out.add(path, "vertex " + std::to_string(v) + " out of range (the cage has vertices 0.." +
                      std::to_string(vertexCount - 1) + ")");
}

void findTrackerProblems(const Tracker& t, int vertexCount, const std::string& path, SceneProblems& out) {
  if (t.kind == TrackerKind::Vertex) {
    if (t.vertices.size() != 1)
      out.add(path, "a vertex tracker needs exactly one vertex, got " + std::to_string(t.vertices.size()));
    else
      findVertexProblem(t.vertices[0], vertexCount, childPath(path, "vertex"), out);
  } else if (t.kind == TrackerKind::Centroid) {
    const std::string cp = childPath(path, "centroid");
    if (t.vertices.empty()) out.add(cp, "needs at least one vertex");
    std::set<int> seen;
    for (std::size_t k = 0; k < t.vertices.size() && !out.full(); ++k) {
      findVertexProblem(t.vertices[k], vertexCount, indexPath(cp, k), out);
      if (!seen.insert(t.vertices[k]).second)
        out.add(indexPath(cp, k), "vertex " + std::to_string(t.vertices[k]) + " is listed twice");
    }
  }
}

void findFeatureProblems(const Scene& scene, const PoseSpaceSpec& pose, const std::string& path, SceneProblems& out) {
  const std::string fp = childPath(path, "features");
  if (pose.features.empty()) out.add(fp, std::string(kNoFeaturesMessage));
  bool masksGood = true;
  for (std::size_t i = 0; i < pose.features.size() && !out.full(); ++i) {
    const Feature& f = pose.features[i];
    const std::string p = indexPath(fp, i);
    if (featureTakesMask(f.kind) && !(f.mask[0] || f.mask[1] || f.mask[2])) {
      out.add(childPath(p, "mask"), "expected a non-empty subset of \"xyz\" such as \"y\" or \"xz\", got \"\"");
      masksGood = false;
    }
    if (f.kind == FeatureKind::Channel && !scene.animation.channels.count(f.channel))
      out.add(childPath(p, "name"), "no channel \"" + f.channel + "\" in animation.channels");
  }
  if (masksGood)
    if (const auto repeated = firstRepeatedDimension(pose.features))
      out.add(indexPath(fp, static_cast<std::size_t>(repeated->feature)), repeatedDimensionMessage(*repeated));
}

void findNormaliseProblems(const PoseSpaceSpec& pose, const std::string& path, SceneProblems& out) {
  if (pose.normalisation != Normalisation::Explicit) return;
  int dimensions = 0;
  for (const Feature& f : pose.features) dimensions += featureDimensions(f);
  for (std::size_t i = 0; i < pose.scales.size() && !out.full(); ++i)
    if (!(pose.scales[i] > 0) || !std::isfinite(pose.scales[i]))
      out.add(indexPath(path, i), "a scale must be > 0, got " + numberText(pose.scales[i]));
  if (static_cast<int>(pose.scales.size()) != dimensions)
    out.add(path, std::to_string(pose.scales.size()) + " scales for a pose space of " + std::to_string(dimensions) +
                      " dimensions (one scale per dimension)");
}

void findCarrierProblems(const Layer& layer, const std::string& path, SceneProblems& out) {
  if (layer.carrier != CarrierKind::Lattice) return;
  const std::string lp = childPath(childPath(path, "carrier"), "lattice");
  bool good = true;
  for (std::size_t k = 0; k < 3; ++k) {
    const int n = layer.lattice.points[k];
    if (n < 2 || n > kMaxLatticePoints) {
      out.add(indexPath(childPath(lp, "points"), k),
              "expected 2.." + std::to_string(kMaxLatticePoints) + " points per axis, got " + std::to_string(n));
      good = false;
    }
  }
  if (!(layer.lattice.padding >= 0) || !std::isfinite(layer.lattice.padding))
    out.add(childPath(lp, "padding"), "must be >= 0, got " + numberText(layer.lattice.padding));
  if (good && layer.lattice.basis == LatticeBasis::BSpline)
    for (int n : layer.lattice.points)
      if (n < 4) {
        out.add(childPath(lp, "points"), "a \"bspline\" lattice needs at least 4 points per axis");
        break;
      }
}

void findShapeProblems(const Layer& layer, const PoseInstance& inst, int dofs, const std::string& path,
                       SceneProblems& out) {
  if (inst.kind == InstanceShape::Null) return;
  const std::string sp = childPath(path, nameOf(kInstanceShapeNames, inst.kind));
  if (inst.shape.rows() != dofs) {
    if (inst.kind == InstanceShape::Delta)
      out.add(sp, deltaCountMessage(static_cast<std::size_t>(inst.shape.rows()), dofs));
    else
      out.add(sp, "the sculpt has " + std::to_string(inst.shape.rows()) + " points, the carrier has " +
                      carrierDofsText(layer, dofs));
  } else if (!inst.shape.allFinite()) {
    out.add(sp, "the shape contains NaN or infinity");
  }
}

void findInstanceProblems(const Scene& scene, const Layer& layer, const std::string& path, SceneProblems& out) {
  const int dofs = carrierDofs(layer, scene.cage);
  std::unordered_map<std::string, std::size_t> firstWithName;
  firstWithName.reserve(layer.instances.size());
  const std::string ip = childPath(path, "instances");
  for (std::size_t i = 0; i < layer.instances.size() && !out.full(); ++i) {
    const PoseInstance& inst = layer.instances[i];
    const std::string p = indexPath(ip, i);
    if (inst.name.empty())
      out.add(childPath(p, "name"), kEmptyNameMessage);
    else if (const auto [it, added] = firstWithName.emplace(inst.name, i); !added)
      out.add(childPath(p, "name"), duplicateNameMessage(inst.name, "instances", it->second));
    findShapeProblems(layer, inst, dofs, p, out);
  }
}

/// The first layer named `name`.
std::size_t firstLayerNamed(const Scene& scene, const std::string& name, std::size_t upTo) {
  for (std::size_t l = 0; l < upTo; ++l)
    if (scene.layers[l].name == name) return l;
  return upTo;
}

}  // namespace

void findLayerProblems(const Scene& scene, std::size_t index, SceneProblems& out,
                       std::unordered_map<std::string, std::size_t>* firstWithName) {
  const Layer& layer = scene.layers[index];
  const std::string path = indexPath("layers", index);
  if (layer.name.empty()) {
    out.add(childPath(path, "name"), kEmptyNameMessage);
  } else {
    const std::size_t first = firstWithName ? firstWithName->emplace(layer.name, index).first->second
                                            : firstLayerNamed(scene, layer.name, index);
    if (first != index) out.add(childPath(path, "name"), duplicateNameMessage(layer.name, "layers", first));
  }
  const std::string pose = childPath(path, "pose");
  findTrackerProblems(layer.poseSpace.tracker, scene.cage.vertexCount(), childPath(pose, "tracker"), out);
  if (layer.poseSpace.tracker.kind == TrackerKind::Joint)
    findJointTrackerProblems(scene, layer.poseSpace.tracker, childPath(childPath(pose, "tracker"), "joint"), out);
  findFeatureProblems(scene, layer.poseSpace, pose, out);
  findNormaliseProblems(layer.poseSpace, childPath(pose, "normalise"), out);
  if (layer.sigma && (!(*layer.sigma > 0) || !std::isfinite(*layer.sigma)))
    out.add(childPath(path, "sigma"),
            "must be > 0, got " + numberText(*layer.sigma) + " (omit it to use the suggested σ)");
  if (!(layer.lambda >= 0) || !std::isfinite(layer.lambda))
    out.add(childPath(path, "lambda"), "must be >= 0, got " + numberText(layer.lambda));
  findCarrierProblems(layer, path, out);
  findInstanceProblems(scene, layer, path, out);
}

}  // namespace squashpose::scene
