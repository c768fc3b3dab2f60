#include <gtest/gtest.h>

#include <cmath>

#include "base/error.h"
#include "deformer/animation.h"

using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

ScalarCurve curve(Interpolation mode, std::vector<std::pair<double, double>> kv) {
  ScalarCurve c;
  c.interpolation = mode;
  for (auto [f, v] : kv) c.keys.push_back({f, v, std::nullopt, std::nullopt});
  return c;
}

}  // namespace

TEST(Curve, NoKeysIsZeroAndEndsHold) {
  EXPECT_EQ(evaluateCurve(ScalarCurve{}, 3.0), 0.0);
  const ScalarCurve c = curve(Interpolation::Linear, {{1, 2}, {5, 10}});
  EXPECT_EQ(evaluateCurve(c, -4), 2.0);
  EXPECT_EQ(evaluateCurve(c, 99), 10.0);
}

TEST(Curve, StepHoldsPreviousKey) {
  const ScalarCurve c = curve(Interpolation::Step, {{1, 2}, {5, 10}, {9, -1}});
  EXPECT_EQ(evaluateCurve(c, 1), 2.0);
  EXPECT_EQ(evaluateCurve(c, 4.99), 2.0);
  EXPECT_EQ(evaluateCurve(c, 5), 10.0);
  EXPECT_EQ(evaluateCurve(c, 8), 10.0);
  EXPECT_EQ(evaluateCurve(c, 9), -1.0);
}

TEST(Curve, LinearInterpolates) {
  const ScalarCurve c = curve(Interpolation::Linear, {{1, 2}, {5, 10}});
  EXPECT_DOUBLE_EQ(evaluateCurve(c, 2), 4.0);
  EXPECT_DOUBLE_EQ(evaluateCurve(c, 3), 6.0);
}

TEST(Curve, CatmullRomPassesThroughKeysAndIsSmooth) {
  const ScalarCurve c = curve(Interpolation::CatmullRom, {{0, 0}, {1, 1}, {2, 0}, {3, 1}});
  for (int f = 0; f <= 3; ++f) EXPECT_DOUBLE_EQ(evaluateCurve(c, f), c.keys[f].value);
  // Segment 1..2: slopes (0-0)/2 = 0 at key 1 and (1-1)/2 = 0 at key 2, so the
  // midpoint is the Hermite average 0.5 and the curve is symmetric about it.
  EXPECT_NEAR(evaluateCurve(c, 1.5), 0.5, 1e-15);
  EXPECT_NEAR(evaluateCurve(c, 1.25), 1.0 - (evaluateCurve(c, 1.75) - 0.0), 1e-12);
  // C1 at a key: one-sided difference quotients agree.
  const double h = 1e-6;
  const double left = (evaluateCurve(c, 2) - evaluateCurve(c, 2 - h)) / h;
  const double right = (evaluateCurve(c, 2 + h) - evaluateCurve(c, 2)) / h;
  EXPECT_NEAR(left, right, 1e-4);
}

TEST(Curve, CatmullRomReproducesALine) {
  const ScalarCurve c = curve(Interpolation::CatmullRom, {{0, 1}, {2, 5}, {3, 7}, {7, 15}});
  for (double f = 0; f <= 7; f += 0.25) EXPECT_NEAR(evaluateCurve(c, f), 1 + 2 * f, 1e-12);
}

TEST(Curve, BezierWithExactSlopesReproducesACubic) {
  auto g = [](double f) { return 0.5 * f * f * f - f * f + 3; };
  auto dg = [](double f) { return 1.5 * f * f - 2 * f; };
  ScalarCurve c;
  c.interpolation = Interpolation::Bezier;
  for (double f : {0.0, 1.5, 4.0}) c.keys.push_back({f, g(f), dg(f), dg(f)});
  for (double f = 0; f <= 4; f += 0.125) EXPECT_NEAR(evaluateCurve(c, f), g(f), 1e-12) << f;
}

TEST(Curve, BezierWithoutSlopesIsCatmullRom) {
  ScalarCurve b = curve(Interpolation::Bezier, {{0, 0}, {1, 3}, {4, -1}, {5, 2}});
  ScalarCurve cr = b;
  cr.interpolation = Interpolation::CatmullRom;
  for (double f = 0; f <= 5; f += 0.3) EXPECT_DOUBLE_EQ(evaluateCurve(b, f), evaluateCurve(cr, f));
  b.keys[1].outSlope = 10.0;  // a given tangent changes only the segments it touches
  EXPECT_NE(evaluateCurve(b, 2), evaluateCurve(cr, 2));
  EXPECT_DOUBLE_EQ(evaluateCurve(b, 4.5), evaluateCurve(cr, 4.5));
}

TEST(Transform, EulerXyzIsXFirst) {
  Rotation r;
  r.eulerXyzDegrees = Eigen::Vector3d(90, 0, 90);
  // X first: +y -> +z; then Z: +z stays +z.
  const Eigen::Vector3d y = toQuaternion(r) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR((y - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  // +x: X leaves it, Z turns it to +y.
  const Eigen::Vector3d x = toQuaternion(r) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

TEST(Transform, TrsAndSlerp) {
  TransformTrack tr;
  tr.interpolation = Interpolation::Linear;
  TransformKey a, b;
  a.frame = 0;
  b.frame = 10;
  b.translation = {10, 0, 0};
  b.scale = {3, 1, 1};
  b.rotation.quaternion = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  a.rotation.eulerXyzDegrees = Eigen::Vector3d(0, 0, 0);
  tr.keys = {a, b};
  const Eigen::Affine3d m = evaluateTransform(tr, 5);
  // Halfway: translation 5, scale 2, rotation 45° about z. M = T·R·S.
  const Eigen::Vector3d p = m * Eigen::Vector3d(1, 0, 0);
  const double c = std::cos(M_PI / 4);
  EXPECT_NEAR((p - Eigen::Vector3d(5 + 2 * c, 2 * c, 0)).norm(), 0, 1e-12);
  EXPECT_TRUE(evaluateTransform(TransformTrack{}, 3).matrix().isIdentity());
  tr.interpolation = Interpolation::Step;
  EXPECT_TRUE(evaluateTransform(tr, 9.9).matrix().isIdentity());
}

TEST(Transform, QuaternionKeysSlerpTheShortArc) {
  TransformTrack tr;
  tr.interpolation = Interpolation::CatmullRom;
  TransformKey a, b;
  a.frame = 0;
  b.frame = 2;
  a.rotation.quaternion = Eigen::Quaterniond(Eigen::AngleAxisd(170 * M_PI / 180, Eigen::Vector3d::UnitZ()));
  b.rotation.quaternion = Eigen::Quaterniond(Eigen::AngleAxisd(-170 * M_PI / 180, Eigen::Vector3d::UnitZ()));
  tr.keys = {a, b};
  const Eigen::Vector3d x = evaluateTransform(tr, 1).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-9);  // through 180°, not 0°
}

namespace {

// Rz·Ry·Rx of angles in degrees, written out from the axis matrices.
Eigen::Matrix3d eulerMatrix(double xd, double yd, double zd) {
  const double x = xd * M_PI / 180, y = yd * M_PI / 180, z = zd * M_PI / 180;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(x), -std::sin(x), 0, std::sin(x), std::cos(x);
  ry << std::cos(y), 0, std::sin(y), 0, 1, 0, -std::sin(y), 0, std::cos(y);
  rz << std::cos(z), -std::sin(z), 0, std::sin(z), std::cos(z), 0, 0, 0, 1;
  return rz * ry * rx;
}

TransformTrack eulerTrack(Interpolation mode, std::vector<std::pair<double, Eigen::Vector3d>> keys) {
  TransformTrack tr;
  tr.interpolation = mode;
  for (const auto& [f, angles] : keys) {
    TransformKey k;
    k.frame = f;
    k.rotation.eulerXyzDegrees = angles;
    tr.keys.push_back(k);
  }
  return tr;
}

}  // namespace

// Euler keys turn per angle, as Blender's and Maya's Euler channels do: the
// long way when the keys say so, and several turns.
TEST(Transform, EulerKeysInterpolateEachAngle) {
  const TransformTrack quarter = eulerTrack(Interpolation::Linear, {{0, {0, 0, 0}}, {10, {0, 270, 0}}});
  EXPECT_TRUE(evaluateTransform(quarter, 5).linear().isApprox(eulerMatrix(0, 135, 0), 1e-12));
  const TransformTrack roll = eulerTrack(Interpolation::Linear, {{0, {0, 0, 0}}, {8, {0, 0, 720}}});
  for (double f : {1.0, 2.0, 3.0, 5.0, 7.0})
    EXPECT_TRUE(evaluateTransform(roll, f).linear().isApprox(eulerMatrix(0, 0, 90 * f), 1e-12)) << f;
  const TransformTrack across = eulerTrack(Interpolation::CatmullRom, {{0, {0, 0, 170}}, {2, {0, 0, -170}}});
  EXPECT_TRUE(evaluateTransform(across, 1).linear().isApprox(eulerMatrix(0, 0, 0), 1e-12));  // through 0°
  // All three angles at once, with a curve's interpolation (3 keys, Catmull-Rom).
  const TransformTrack three =
      eulerTrack(Interpolation::CatmullRom, {{0, {0, 0, 0}}, {4, {40, -80, 200}}, {8, {120, 10, 360}}});
  ScalarCurve cx = curve(Interpolation::CatmullRom, {{0, 0}, {4, 40}, {8, 120}});
  ScalarCurve cy = curve(Interpolation::CatmullRom, {{0, 0}, {4, -80}, {8, 10}});
  ScalarCurve cz = curve(Interpolation::CatmullRom, {{0, 0}, {4, 200}, {8, 360}});
  for (double f : {1.0, 3.5, 6.25})
    EXPECT_TRUE(evaluateTransform(three, f).linear().isApprox(
        eulerMatrix(evaluateCurve(cx, f), evaluateCurve(cy, f), evaluateCurve(cz, f)), 1e-12))
        << f;
}

// Transform keys have no slopes, so Bezier on a transform is refused rather
// than silently being Catmull-Rom.
TEST(Transform, BezierIsRefused) {
  TransformTrack tr = eulerTrack(Interpolation::Bezier, {{0, {0, 0, 0}}, {4, {0, 0, 90}}});
  EXPECT_THROW(checkTransformTrack(tr), squashpose::InputError);
  EXPECT_THROW(evaluateTransform(tr, 2), squashpose::InputError);
  tr.interpolation = Interpolation::Monotone;
  EXPECT_NO_THROW(evaluateTransform(tr, 2));
}
