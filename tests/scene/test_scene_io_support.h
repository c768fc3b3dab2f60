#pragma once
// Field-by-field Scene comparison for the scene file tests: the round trip
// must be exact, so doubles are compared with ==.
#include <gtest/gtest.h>

#include "scene/scene.h"

namespace squashpose::test {

inline void expectSameCurve(const scene::ScalarCurve& a, const scene::ScalarCurve& b, const std::string& what) {
  EXPECT_EQ(a.interpolation, b.interpolation) << what;
  ASSERT_EQ(a.keys.size(), b.keys.size()) << what;
  for (size_t i = 0; i < a.keys.size(); ++i) {
    EXPECT_EQ(a.keys[i].frame, b.keys[i].frame) << what << " key " << i;
    EXPECT_EQ(a.keys[i].value, b.keys[i].value) << what << " key " << i;
    EXPECT_EQ(a.keys[i].inSlope, b.keys[i].inSlope) << what << " key " << i;
    EXPECT_EQ(a.keys[i].outSlope, b.keys[i].outSlope) << what << " key " << i;
  }
}

/// Everything but Scene::path and the relative spellings of file names
/// (compared only when `samePaths`).
inline void expectSameScene(const scene::Scene& a, const scene::Scene& b, bool samePaths = true) {
  if (samePaths) {
    EXPECT_EQ(a.cagePath, b.cagePath);
    EXPECT_EQ(a.animation.perVertex.pattern, b.animation.perVertex.pattern);
  }
  EXPECT_EQ(a.schemeOverride, b.schemeOverride);
  EXPECT_EQ(a.cage.scheme, b.cage.scheme);
  EXPECT_EQ(a.cage.faceVertexCounts, b.cage.faceVertexCounts);
  EXPECT_EQ(a.cage.faceVertexIndices, b.cage.faceVertexIndices);
  EXPECT_TRUE(a.cage.restPositions == b.cage.restPositions);

  const scene::Animation& x = a.animation;
  const scene::Animation& y = b.animation;
  EXPECT_EQ(x.fps, y.fps);
  EXPECT_EQ(x.range.first, y.range.first);
  EXPECT_EQ(x.range.last, y.range.last);
  EXPECT_EQ(x.transform.interpolation, y.transform.interpolation);
  EXPECT_EQ(x.transform.keys.size(), y.transform.keys.size());
  for (size_t i = 0; i < std::min(x.transform.keys.size(), y.transform.keys.size()); ++i) {
    const scene::TransformKey& p = x.transform.keys[i];
    const scene::TransformKey& q = y.transform.keys[i];
    EXPECT_EQ(p.frame, q.frame);
    EXPECT_EQ(p.translation, q.translation);
    EXPECT_EQ(p.scale, q.scale);
    EXPECT_EQ(p.rotation.eulerXyzDegrees.has_value(), q.rotation.eulerXyzDegrees.has_value());
    if (p.rotation.eulerXyzDegrees && q.rotation.eulerXyzDegrees) {
      EXPECT_EQ(*p.rotation.eulerXyzDegrees, *q.rotation.eulerXyzDegrees);
    }
    EXPECT_EQ(p.rotation.quaternion.has_value(), q.rotation.quaternion.has_value());
    if (p.rotation.quaternion && q.rotation.quaternion) {
      EXPECT_EQ(p.rotation.quaternion->coeffs(), q.rotation.quaternion->coeffs());
    }
  }
  EXPECT_EQ(x.perVertex.firstFrame, y.perVertex.firstFrame);
  ASSERT_EQ(x.perVertex.positions.size(), y.perVertex.positions.size());
  for (size_t i = 0; i < x.perVertex.positions.size(); ++i)
    EXPECT_TRUE(x.perVertex.positions[i] == y.perVertex.positions[i]) << "per-vertex frame " << i;
  ASSERT_EQ(x.channels.size(), y.channels.size());
  for (const auto& [name, curve] : x.channels) {
    ASSERT_TRUE(y.channels.count(name)) << name;
    expectSameCurve(curve, y.channels.at(name), name);
  }

  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (size_t l = 0; l < a.layers.size(); ++l) {
    const scene::Layer& p = a.layers[l];
    const scene::Layer& q = b.layers[l];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.enabled, q.enabled);
    EXPECT_EQ(p.sigma, q.sigma);
    EXPECT_EQ(p.lambda, q.lambda);
    EXPECT_EQ(p.weights, q.weights);
    EXPECT_EQ(p.carrier, q.carrier);
    EXPECT_EQ(p.lattice.points, q.lattice.points);
    EXPECT_EQ(p.lattice.padding, q.lattice.padding);
    EXPECT_EQ(p.lattice.basis, q.lattice.basis);
    EXPECT_EQ(p.poseSpace.tracker.kind, q.poseSpace.tracker.kind);
    EXPECT_EQ(p.poseSpace.tracker.vertices, q.poseSpace.tracker.vertices);
    EXPECT_EQ(p.poseSpace.normalisation, q.poseSpace.normalisation);
    EXPECT_EQ(p.poseSpace.scales, q.poseSpace.scales);
    ASSERT_EQ(p.poseSpace.features.size(), q.poseSpace.features.size());
    for (size_t f = 0; f < p.poseSpace.features.size(); ++f) {
      EXPECT_EQ(p.poseSpace.features[f].kind, q.poseSpace.features[f].kind);
      EXPECT_EQ(p.poseSpace.features[f].mask, q.poseSpace.features[f].mask);
      EXPECT_EQ(p.poseSpace.features[f].channel, q.poseSpace.features[f].channel);
    }
    ASSERT_EQ(p.instances.size(), q.instances.size());
    for (size_t i = 0; i < p.instances.size(); ++i) {
      const scene::PoseInstance& s = p.instances[i];
      const scene::PoseInstance& t = q.instances[i];
      EXPECT_EQ(s.name, t.name);
      EXPECT_EQ(s.frame, t.frame);
      EXPECT_EQ(s.enabled, t.enabled);
      EXPECT_EQ(s.kind, t.kind);
      EXPECT_TRUE(s.shape.rows() == t.shape.rows() && s.shape == t.shape) << s.name;
      if (samePaths) {
        EXPECT_EQ(s.sculptFile, t.sculptFile);
      }
    }
  }
  EXPECT_EQ(a.output.level, b.output.level);
  EXPECT_EQ(a.output.viewportLevel, b.output.viewportLevel);
  EXPECT_EQ(a.output.limit, b.output.limit);
  EXPECT_EQ(a.output.formats, b.output.formats);
  EXPECT_EQ(a.output.name, b.output.name);
}

}  // namespace squashpose::test
