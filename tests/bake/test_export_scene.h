#pragma once
// A small shot for the export and bake tests: a cube cage bouncing, turning
// and stretching under a transform animation, with a squash/stretch layer of
// two sculpts and a null on (height, speed), and optionally a second layer on
// a 2×2×2 lattice. Plus small readers for what the bake writes.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "deformer/rig.h"
#include "scene/scene.h"
#include "support/scratch_dir.h"

namespace squashpose::test {

inline cage::Cage exportCube() {
  cage::Cage c;
  c.restPositions.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    c.restPositions.row(i) << ((i & 1) ? 0.5 : -0.5), ((i & 2) ? 0.5 : -0.5), ((i & 4) ? 0.5 : -0.5);
  c.faceVertexCounts = {4, 4, 4, 4, 4, 4};
  c.faceVertexIndices = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
  return c;
}

inline cage::Points3d exportCubeScaled(double sx, double sy, double sz) {
  cage::Points3d p = exportCube().restPositions;
  p.col(0) *= sx;
  p.col(1) *= sy;
  p.col(2) *= sz;
  return p;
}

/// Height of the bounce at `frame` (contact every 24 frames).
inline double bounceHeight(int frame) {
  const double phase = std::fmod((frame - 1) / 24.0, 1.0);
  return 0.5 + 2.0 * 4.0 * phase * (1.0 - phase);
}

inline scene::Scene makeExportScene(int frames = 48, bool latticeLayer = false) {
  using namespace deformer;
  using namespace scene;
  Scene s;
  s.cage = exportCube();
  s.cagePath = "cube.obj";
  s.animation.fps = 24.0;
  s.animation.range = {1, frames};
  s.animation.transform.interpolation = Interpolation::Linear;
  for (int f = 1; f <= frames; ++f) {
    TransformKey k;
    k.frame = f;
    k.translation = Eigen::Vector3d(0.05 * (f - 1), bounceHeight(f), 0.0);
    k.rotation.eulerXyzDegrees = Eigen::Vector3d(0.0, 3.0 * (f - 1), 10.0 * std::sin(f * 0.2));
    k.scale = Eigen::Vector3d(1.0, 1.0 + 0.1 * std::sin(f * 0.3), 1.0);
    s.animation.transform.keys.push_back(k);
  }

  Layer layer;
  layer.name = "squash-stretch";
  layer.sigma = 1.0;
  layer.poseSpace.features.push_back({FeatureKind::Position, {false, true, false}, ""});
  layer.poseSpace.features.push_back({FeatureKind::Speed, {true, true, true}, ""});
  auto sculpt = [](const std::string& name, int frame, const cage::Points3d& shape) {
    PoseInstance i;
    i.name = name;
    i.frame = frame;
    i.kind = InstanceShape::Sculpt;
    i.shape = shape;
    return i;
  };
  layer.instances.push_back(sculpt("stretch", 20, exportCubeScaled(0.8, 1.35, 0.8)));
  layer.instances.push_back(sculpt("squash", 25, exportCubeScaled(1.3, 0.65, 1.3)));
  PoseInstance rest;
  rest.name = "rest-high";
  rest.frame = 13;
  rest.kind = InstanceShape::Null;
  layer.instances.push_back(rest);
  s.layers.push_back(layer);

  if (latticeLayer) {
    Layer wobble;
    wobble.name = "wobble";
    wobble.sigma = 1.0;
    wobble.carrier = CarrierKind::Lattice;
    wobble.lattice.points = {2, 2, 2};
    wobble.poseSpace.features.push_back({FeatureKind::Velocity, {true, true, false}, ""});
    PoseInstance lean;
    lean.name = "lean";
    lean.frame = 30;
    lean.kind = InstanceShape::Delta;
    lean.shape = cage::Points3d::Zero(8, 3);
    for (int p = 0; p < 8; ++p)
      if (p & 2) lean.shape(p, 0) = 0.2;  // top points lean along +x
    wobble.instances.push_back(lean);
    PoseInstance still;
    still.name = "still";
    still.frame = 2;
    still.kind = InstanceShape::Null;
    wobble.instances.push_back(still);
    s.layers.push_back(wobble);
  }

  // A short shot keeps only the instances inside it.
  for (Layer& l : s.layers) std::erase_if(l.instances, [&](const PoseInstance& i) { return i.frame > frames; });

  s.output.level = 2;
  s.output.limit = true;
  s.output.formats = {"glb", "obj", "csv", "png"};
  s.output.name = "cube";
  return s;
}

/// Rig options for a rig without refiner (pose, α and cage only).
inline deformer::RigOptions cageOnly() {
  deformer::RigOptions o;
  o.buildRefiner = false;
  return o;
}

/// A fresh empty folder of the process's own, named for the test.
inline std::filesystem::path freshDir(const std::string& name) { return scratchDir(name); }

inline std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The `v` and `vn` rows of an OBJ file, #V by 3 each.
struct ObjVertices {
  std::vector<Eigen::Vector3d> positions, normals;
  int faces = 0;
};

inline ObjVertices readObjVertices(const std::filesystem::path& path) {
  ObjVertices out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    Eigen::Vector3d v;
    if (tag == "v" && (s >> v.x() >> v.y() >> v.z())) out.positions.push_back(v);
    if (tag == "vn" && (s >> v.x() >> v.y() >> v.z())) out.normals.push_back(v);
    if (tag == "f") ++out.faces;
  }
  return out;
}

/// Files in `dir` (names only, sorted).
inline std::vector<std::string> listDir(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace squashpose::test
