#pragma once
// Small scenes for the deformer tests: a unit cube cage, an object moving along
// a given trajectory (one Linear key per frame, so sampled positions are exact).
#include <functional>
#include <string>

#include "scene/scene.h"

namespace squashpose::test {

inline cage::Cage makeCube(double half = 0.5) {
  cage::Cage c;
  c.restPositions.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    c.restPositions.row(i) << ((i & 1) ? half : -half), ((i & 2) ? half : -half), ((i & 4) ? half : -half);
  c.faceVertexCounts = {4, 4, 4, 4, 4, 4};
  c.faceVertexIndices = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
  return c;
}

/// Scene over frames first..last whose object origin follows `path(frame)`.
inline scene::Scene makeScene(int first, int last, const std::function<Eigen::Vector3d(int)>& path, double fps = 24.0) {
  scene::Scene s;
  s.cage = makeCube();
  s.animation.fps = fps;
  s.animation.range = {first, last};
  s.animation.transform.interpolation = scene::Interpolation::Linear;
  for (int f = first; f <= last; ++f) {
    scene::TransformKey k;
    k.frame = f;
    k.translation = path(f);
    s.animation.transform.keys.push_back(k);
  }
  return s;
}

/// A layer on the origin tracker's position (all axes), StdDev normalisation.
inline scene::Layer positionLayer(const std::string& name, double sigma) {
  scene::Layer l;
  l.name = name;
  l.sigma = sigma;
  l.poseSpace.features.push_back({scene::FeatureKind::Position, {true, true, true}, ""});
  return l;
}

inline scene::PoseInstance sculpt(const std::string& name, int frame, const cage::Points3d& shape) {
  scene::PoseInstance i;
  i.name = name;
  i.frame = frame;
  i.kind = scene::InstanceShape::Sculpt;
  i.shape = shape;
  return i;
}

inline scene::PoseInstance nullInstance(const std::string& name, int frame) {
  scene::PoseInstance i;
  i.name = name;
  i.frame = frame;
  i.kind = scene::InstanceShape::Null;
  return i;
}

/// The rest cube scaled per axis about its centre (a squash or a stretch).
inline cage::Points3d scaledCube(double sx, double sy, double sz) {
  cage::Points3d p = makeCube().restPositions;
  p.col(0) *= sx;
  p.col(1) *= sy;
  p.col(2) *= sz;
  return p;
}

}  // namespace squashpose::test
