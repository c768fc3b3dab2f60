#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "base/error.h"
#include "deformer/animation.h"
#include "deformer/pose_features.h"
#include "fixtures.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

std::vector<Eigen::Affine3d> transformsOf(const Scene& s) {
  std::vector<Eigen::Affine3d> m;
  for (int f = s.animation.range.first; f <= s.animation.range.last; ++f)
    m.push_back(evaluateTransform(s.animation.transform, f));
  return m;
}

PoseTrack track(const Scene& s, const PoseSpaceSpec& spec) {
  return computePoseTrack(spec, transformsOf(s), s.animation, s.cage.restPositions, {}, "layers[0] \"l\"");
}

Eigen::Vector3d quad(double t) { return {1 + 2 * t - 3 * t * t, -t * t, 4 * t}; }
Eigen::Vector3d dquad(double t) { return {2 - 6 * t, -2 * t, 4}; }
Eigen::Vector3d ddquad(double) { return {-6, -2, 0}; }

}  // namespace

TEST(Differentiate, ExactForQuadraticsInsideAndAtTheEnds) {
  const double fps = 24;
  for (int n : {3, 4, 7}) {
    Trajectory x(n, 3), v, a;
    for (int i = 0; i < n; ++i) x.row(i) = quad(i / fps).transpose();
    differentiate(x, fps, v, a);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR((v.row(i).transpose() - dquad(i / fps)).norm(), 0, 1e-10) << n << " " << i;
      EXPECT_NEAR((a.row(i).transpose() - ddquad(i / fps)).norm(), 0, 1e-8) << n << " " << i;
    }
  }
}

TEST(Differentiate, EndsAreSecondOrderNotFirst) {
  // A cubic: the 4-point one-sided acceleration is exact for cubics, the
  // first-order (x0-2x1+x2)/dt² is not, so this tells the two apart.
  const double fps = 10;
  Trajectory x(6, 3), v, a;
  for (int i = 0; i < 6; ++i) {
    const double t = i / fps;
    x.row(i) << t * t * t, 0, 0;
  }
  differentiate(x, fps, v, a);
  EXPECT_NEAR(a(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(a(5, 0), 6 * 0.5, 1e-9);
}

TEST(Differentiate, ShortShots) {
  Trajectory x(2, 3), v, a;
  x << 0, 0, 0, 1, 2, 3;
  differentiate(x, 2, v, a);
  EXPECT_DOUBLE_EQ(v(0, 2), 6);
  EXPECT_DOUBLE_EQ(v(1, 1), 4);
  EXPECT_EQ(a.norm(), 0);
  Trajectory one(1, 3);
  one.setOnes();
  differentiate(one, 2, v, a);
  EXPECT_EQ(v.norm() + a.norm(), 0);
}

// One-sided velocities: for a quadratic, (x[t] - x[t-1])/Δt is the derivative
// half a frame earlier and (x[t+1] - x[t])/Δt half a frame later, exactly.
TEST(Differentiate, BackwardAndForwardAreTheHalfFrameDerivatives) {
  const double fps = 24, dt = 1 / fps;
  for (int n : {3, 4, 9}) {
    Trajectory x(n, 3), vc, ac, vb, ab, vf, af;
    for (int i = 0; i < n; ++i) x.row(i) = quad(i * dt).transpose();
    differentiate(x, fps, vc, ac);
    differentiate(x, fps, vb, ab, VelocityDifference::Backward);
    differentiate(x, fps, vf, af, VelocityDifference::Forward);
    for (int i = 0; i < n; ++i) {
      SCOPED_TRACE(std::to_string(n) + " frames, frame " + std::to_string(i));
      const double back = i == 0 ? 0.5 * dt : (i - 0.5) * dt;
      const double ahead = i == n - 1 ? (i - 0.5) * dt : (i + 0.5) * dt;
      EXPECT_NEAR((vb.row(i).transpose() - dquad(back)).norm(), 0, 1e-10);
      EXPECT_NEAR((vf.row(i).transpose() - dquad(ahead)).norm(), 0, 1e-10);
      // The acceleration does not depend on how velocity is taken.
      EXPECT_EQ(ab.row(i), ac.row(i));
      EXPECT_EQ(af.row(i), ac.row(i));
    }
  }
}

TEST(Differentiate, OneSidedShortShots) {
  for (VelocityDifference d : {VelocityDifference::Backward, VelocityDifference::Forward}) {
    Trajectory x(2, 3), v, a;
    x << 0, 0, 0, 1, 2, 3;
    differentiate(x, 2, v, a, d);
    EXPECT_EQ(v.row(0), Eigen::RowVector3d(2, 4, 6));
    EXPECT_EQ(v.row(1), Eigen::RowVector3d(2, 4, 6));
    EXPECT_EQ(a.norm(), 0);
    Trajectory one = Trajectory::Ones(1, 3);
    differentiate(one, 2, v, a, d);
    EXPECT_EQ(v.norm() + a.norm(), 0);
  }
}

// A bounce keyed as a kink: down one unit a frame, then up. Central velocity
// at the contact averages the two to 0 (no direction); backward says it
// arrives going down, forward that it leaves going up; the acceleration is
// the impulse, on the contact frame, whichever way velocity is taken.
TEST(PoseTrack, DifferenceDecidesWhatAContactFrameIsMovingLike) {
  Scene s = test::makeScene(
      0, 8, [](int f) { return Eigen::Vector3d(0, std::abs(f - 4), 0); }, 1.0);
  PoseSpaceSpec spec;
  spec.normalisation = Normalisation::None;
  spec.features = {{FeatureKind::Direction, {false, true, false}, ""},
                   {FeatureKind::Speed, {false, true, false}, ""},
                   {FeatureKind::Acceleration, {false, true, false}, ""}};
  const struct {
    VelocityDifference difference;
    double direction, speed;
  } cases[] = {
      {VelocityDifference::Central, 0, 0}, {VelocityDifference::Backward, -1, 1}, {VelocityDifference::Forward, 1, 1}};
  for (const auto& c : cases) {
    spec.difference = c.difference;
    const PoseTrack t = track(s, spec);
    EXPECT_EQ(t.raw(4, 0), c.direction);
    EXPECT_EQ(t.raw(4, 1), c.speed);
    EXPECT_EQ(t.raw(4, 2), 2);
    EXPECT_EQ(t.raw(3, 0), -1);  // one frame before: going down whichever way
  }
}

// Instances normalisation: each dimension over the spread of the instance
// poses, so what tells the sculpted frames apart sets the unit of distance.
TEST(PoseTrack, InstancesScalesAreTheSpreadOverTheInstancePoses) {
  Scene s = test::makeScene(0, 9, [](int f) { return Eigen::Vector3d(f, f * f, 2.0); });
  PoseSpaceSpec spec;
  spec.normalisation = Normalisation::Instances;
  spec.features = {{FeatureKind::Position, {true, true, true}, ""}};
  const PoseTrack t =
      computePoseTrack(spec, transformsOf(s), s.animation, s.cage.restPositions, {1, 3, 3, 42}, "layers[0] \"l\"");
  // Frames 1, 3, 3 (42 is outside the shot and left out): x = 1, 3, 3.
  const double mx = 7.0 / 3, sx = std::sqrt(((1 - mx) * (1 - mx) + 2 * (3 - mx) * (3 - mx)) / 3);
  EXPECT_NEAR(t.scales[0], sx, 1e-12);
  const double my = 19.0 / 3, sy = std::sqrt(((1 - my) * (1 - my) + 2 * (9 - my) * (9 - my)) / 3);
  EXPECT_NEAR(t.scales[1], sy, 1e-12);
  // z is the same everywhere: the shot's rule, scale 1, with both warnings.
  EXPECT_EQ(t.scales[2], 1.0);
  ASSERT_EQ(t.warnings.size(), 2u);
  EXPECT_NE(t.warnings[0].find("\"position.z\" is the same at every instance"), std::string::npos);
  EXPECT_NE(t.warnings[1].find("\"position.z\" is constant over the shot"), std::string::npos);

  // One instance has no spread: the shot's standard deviation, and no warning.
  const PoseTrack one =
      computePoseTrack(spec, transformsOf(s), s.animation, s.cage.restPositions, {4}, "layers[0] \"l\"");
  spec.normalisation = Normalisation::StdDev;
  const PoseTrack shot = track(s, spec);
  EXPECT_EQ(one.scales, shot.scales);
  EXPECT_EQ(one.warnings, shot.warnings);
}

TEST(PoseTrack, FeaturesMasksAndNames) {
  const double fps = 24;
  Scene s = test::makeScene(
      1, 20, [&](int f) { return quad((f - 1) / fps); }, fps);
  PoseSpaceSpec spec;
  spec.normalisation = Normalisation::None;
  spec.features = {{FeatureKind::Position, {false, true, false}, ""},
                   {FeatureKind::Velocity, {true, false, true}, ""},
                   {FeatureKind::Acceleration, {true, true, true}, ""},
                   {FeatureKind::Speed, {true, true, true}, ""},
                   {FeatureKind::Direction, {false, true, false}, ""}};
  const PoseTrack t = track(s, spec);
  const std::vector<std::string> names = {"position.y",     "velocity.x",     "velocity.z", "acceleration.x",
                                          "acceleration.y", "acceleration.z", "speed",      "direction.y"};
  EXPECT_EQ(t.names, names);
  ASSERT_EQ(t.raw.cols(), 8);
  for (int i = 0; i < 20; ++i) {
    const double tt = i / fps;
    EXPECT_NEAR(t.raw(i, 0), quad(tt).y(), 1e-12);
    EXPECT_NEAR(t.raw(i, 1), dquad(tt).x(), 1e-9);
    EXPECT_NEAR(t.raw(i, 2), dquad(tt).z(), 1e-9);
    EXPECT_NEAR(t.raw(i, 3), -6, 1e-6);
    EXPECT_NEAR(t.raw(i, 6), dquad(tt).norm(), 1e-9);
    // direction restricted to Y: the sign of vy (0 at t = 0 where vy = 0)
    EXPECT_NEAR(t.raw(i, 7), i == 0 ? 0.0 : -1.0, 1e-9) << i;
  }
  EXPECT_TRUE(t.scales.isOnes());
}

TEST(PoseTrack, StdDevScalesAreTheStandardDeviations) {
  Scene s = test::makeScene(0, 9, [](int f) { return Eigen::Vector3d(f, f * f, 2.0); });
  PoseSpaceSpec spec;
  spec.features = {{FeatureKind::Position, {true, true, true}, ""}};
  const PoseTrack t = track(s, spec);
  for (int d = 0; d < 2; ++d) {
    const Eigen::VectorXd c = t.raw.col(d);
    const double sd = std::sqrt((c.array() - c.mean()).square().mean());
    EXPECT_NEAR(t.scales[d], sd, 1e-12);
    EXPECT_NEAR(t.normalised(4, d), t.raw(4, d) / sd, 1e-12);
  }
  EXPECT_EQ(t.scales[2], 1.0);  // z is constant: scale 1 and a warning
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("position.z"), std::string::npos);

  spec.normalisation = Normalisation::Explicit;
  spec.scales = {2, 4, 8};
  EXPECT_DOUBLE_EQ(track(s, spec).normalised(3, 1), 9.0 / 4);
  spec.scales = {2, 4};
  EXPECT_THROW(track(s, spec), InputError);
  spec.scales = {2, 0, 1};
  EXPECT_THROW(track(s, spec), InputError);
}

TEST(PoseTrack, TrackersAndChannels) {
  Scene s = test::makeScene(1, 5, [](int f) { return Eigen::Vector3d(f, 0, 0); });
  ScalarCurve exhale;
  exhale.interpolation = Interpolation::Linear;
  exhale.keys = {{1, 0, {}, {}}, {5, 8, {}, {}}};
  s.animation.channels["exhale"] = exhale;
  PoseSpaceSpec spec;
  spec.normalisation = Normalisation::None;
  spec.tracker = {TrackerKind::Vertex, {7}};
  spec.features = {{FeatureKind::Position, {true, true, true}, ""},
                   {FeatureKind::Channel, {true, true, true}, "exhale"}};
  PoseTrack t = track(s, spec);
  EXPECT_EQ(t.names.back(), "exhale");
  EXPECT_NEAR(t.raw(2, 0), 3 + 0.5, 1e-12);  // vertex 7 is (+.5,+.5,+.5)
  EXPECT_NEAR(t.raw(2, 3), 4, 1e-12);
  spec.tracker = {TrackerKind::Centroid, {0, 7}};
  t = track(s, spec);
  EXPECT_NEAR(t.raw(2, 0), 3, 1e-12);
  EXPECT_NEAR(t.raw(2, 1), 0, 1e-12);
}

TEST(PoseTrack, Errors) {
  Scene s = test::makeScene(1, 5, [](int f) { return Eigen::Vector3d(f, 0, 0); });
  PoseSpaceSpec spec;
  auto message = [&] {
    try {
      track(s, spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(), "layers[0] \"l\": poseSpace.features: a pose space needs at least one feature");
  spec.features = {{FeatureKind::Channel, {true, true, true}, "exhale"}};
  EXPECT_EQ(message(), "layers[0] \"l\": poseSpace.features[0]: channel \"exhale\" not found in animation.channels");
  spec.features = {{FeatureKind::Velocity, {false, false, false}, ""}};
  EXPECT_NE(message().find("mask selects no axis"), std::string::npos);
  spec.features = {{FeatureKind::Position, {true, true, true}, ""}};
  spec.tracker = {TrackerKind::Vertex, {8}};
  EXPECT_EQ(message(), "layers[0] \"l\": poseSpace.tracker.vertices[0]: vertex 8 out of range (0..7)");
}

// Two features sharing an axis would give two columns of one name (the CSV's
// raw:position.x twice): the later feature is refused, naming both.
TEST(PoseTrack, ARepeatedDimensionIsRefused) {
  const Scene s = test::makeScene(1, 10, [](int f) { return Eigen::Vector3d(f, 0.1 * f * f, 0); });
  auto refusal = [&](const std::vector<Feature>& features) {
    PoseSpaceSpec spec;
    spec.features = features;
    try {
      track(s, spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const Feature px{FeatureKind::Position, {true, true, false}, ""};
  const Feature pzx{FeatureKind::Position, {true, false, true}, ""};
  EXPECT_EQ(refusal({px, {FeatureKind::Speed, {true, true, true}, ""}, pzx}),
            "layers[0] \"l\": poseSpace.features[2]: repeats dimension \"position.x\" of features[0] (each "
            "pose dimension can appear once: drop the axis from one mask, or the feature)");
  EXPECT_NE(refusal({{FeatureKind::Speed, {false, true, false}, ""}, {FeatureKind::Speed, {true, false, true}, ""}})
                .find("features[1]: repeats dimension \"speed\" of features[0]"),
            std::string::npos);
  // Different kinds on one axis are different dimensions.
  PoseSpaceSpec spec;
  spec.features = {
      px, {FeatureKind::Velocity, {true, false, false}, ""}, {FeatureKind::Direction, {true, false, false}, ""}};
  EXPECT_EQ(track(s, spec).names, (std::vector<std::string>{"position.x", "position.y", "velocity.x", "direction.x"}));
}

// Speed takes a mask (scene/names.h): the length of the masked velocity, one
// dimension. A straight line at (3, 4, 12) units per frame has ground (xz)
// speed √(3² + 12²)·fps and full speed 13·fps.
TEST(PoseTrack, MaskedSpeedIsTheLengthOfTheMaskedVelocity) {
  const double fps = 24;
  const Scene s = test::makeScene(
      1, 5, [](int f) { return Eigen::Vector3d(3 * f, 4 * f, 12 * f); }, fps);
  // One speed per pose space: a speed is one dimension whatever its mask.
  const auto speedTrack = [&](std::array<bool, 3> mask) {
    PoseSpaceSpec spec;
    spec.normalisation = Normalisation::None;
    spec.features = {{FeatureKind::Speed, mask, ""}};
    return track(s, spec);
  };
  const PoseTrack xz = speedTrack({true, false, true});
  const PoseTrack xyz = speedTrack({true, true, true});
  ASSERT_EQ(xz.raw.cols(), 1);
  ASSERT_EQ(xyz.raw.cols(), 1);
  for (Eigen::Index f = 0; f < xz.raw.rows(); ++f) {
    EXPECT_NEAR(xz.raw(f, 0), std::sqrt(153.0) * fps, 1e-9) << f;
    EXPECT_NEAR(xyz.raw(f, 0), 13.0 * fps, 1e-9) << f;
  }
}
