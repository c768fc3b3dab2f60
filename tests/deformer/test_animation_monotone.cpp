// Monotone interpolation: through the keys, C1, and never outside the values
// of the two keys it runs between, on the sparse jump keys where Catmull-Rom
// dips below the ground; on curves and on transforms alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// A ball keyed every few frames: on the ground, a jump to 1.2 m, landing, rest.
const std::vector<std::pair<double, double>> kJump = {{0, 0},    {6, 0},  {9, 0.9}, {12, 1.2},
                                                      {15, 0.9}, {18, 0}, {21, 0},  {30, 0}};

/// The lowest value between each pair of neighbouring keys minus the lower
/// key, and the highest minus the higher, sampled at 1/64 frame: both <= 0
/// when the curve stays between its keys.
std::pair<double, double> worstExcursion(const ScalarCurve& c) {
  double below = -1e300, above = -1e300;
  for (std::size_t i = 0; i + 1 < c.keys.size(); ++i) {
    const double lo = std::min(c.keys[i].value, c.keys[i + 1].value);
    const double hi = std::max(c.keys[i].value, c.keys[i + 1].value);
    for (double f = c.keys[i].frame; f <= c.keys[i + 1].frame; f += 1.0 / 64) {
      const double v = evaluateCurve(c, f);
      below = std::max(below, lo - v);
      above = std::max(above, v - hi);
    }
  }
  return {below, above};
}

}  // namespace

TEST(Monotone, CatmullRomOvershootsTheJumpAndMonotoneDoesNot) {
  const auto [crBelow, crAbove] = worstExcursion(curve(Interpolation::CatmullRom, kJump));
  EXPECT_GT(crBelow, 0.01);  // the dip under the ground this mode exists to avoid
  const auto [below, above] = worstExcursion(curve(Interpolation::Monotone, kJump));
  EXPECT_LE(below, 0.0);
  EXPECT_LE(above, 0.0);
}

TEST(Monotone, PassesThroughKeysIsC1AndHoldsItsEnds) {
  const ScalarCurve c = curve(Interpolation::Monotone, kJump);
  for (const auto& k : c.keys) EXPECT_DOUBLE_EQ(evaluateCurve(c, k.frame), k.value);
  const double h = 1e-6;
  for (double f : {9.0, 12.0, 15.0}) {
    const double left = (evaluateCurve(c, f) - evaluateCurve(c, f - h)) / h;
    const double right = (evaluateCurve(c, f + h) - evaluateCurve(c, f)) / h;
    EXPECT_NEAR(left, right, 1e-4) << f;
  }
  EXPECT_NEAR((evaluateCurve(c, 12 + h) - evaluateCurve(c, 12 - h)) / (2 * h), 0.0, 1e-6);  // apex: flat
  EXPECT_EQ(evaluateCurve(c, -5), 0.0);
  EXPECT_EQ(evaluateCurve(c, 99), 0.0);
}

// Keys (0,0), (1,1), (3,2): secants 1 and 1/2 over 1 and 2 frames; the
// Fritsch-Butland slope at the middle key is (5+4)/(5/1 + 4/0.5) = 9/13 and
// the end slope is the first secant, 1. Hermite at s = 1/2 of the first
// segment: 0.125·1 + 0.5·1 − 0.125·9/13 = 7/13.
TEST(Monotone, MatchesTheHermiteFormByHand) {
  const ScalarCurve c = curve(Interpolation::Monotone, {{0, 0}, {1, 1}, {3, 2}});
  EXPECT_NEAR(evaluateCurve(c, 0.5), 7.0 / 13.0, 1e-15);
  EXPECT_NEAR(evaluateCurve(curve(Interpolation::Monotone, {{0, 1}, {4, 3}}), 1), 1.5, 1e-15);  // two keys: a line
}

TEST(Monotone, TransformTranslationStaysAboveTheGround) {
  TransformTrack monotone, catmullRom;
  monotone.interpolation = Interpolation::Monotone;
  catmullRom.interpolation = Interpolation::CatmullRom;
  for (const auto& [f, y] : kJump) {
    TransformKey k;
    k.frame = f;
    k.translation = {0.1 * f, y, 0};
    monotone.keys.push_back(k);
    catmullRom.keys.push_back(k);
  }
  double lowest = 0, lowestCatmullRom = 0;
  for (double f = 0; f <= 30; f += 1.0 / 16) {
    lowest = std::min(lowest, evaluateTransform(monotone, f).translation().y());
    lowestCatmullRom = std::min(lowestCatmullRom, evaluateTransform(catmullRom, f).translation().y());
    EXPECT_NEAR(evaluateTransform(monotone, f).translation().x(), 0.1 * f, 1e-12) << f;  // a line stays one
  }
  EXPECT_EQ(lowest, 0.0);
  EXPECT_LT(lowestCatmullRom, -0.01);
}
