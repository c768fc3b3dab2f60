#pragma once
// Blender 3.4's F-curves for the first-shot walkthrough's keys (docs/blender.md),
// in closed form, for tests that check the recipe without Blender.
#include <vector>

namespace squashpose::test {

/// A key of a Bézier F-curve: auto-clamped handles unless `vectorHandles`.
struct BezierKey {
  int frame;
  double value;
  bool vectorHandles;
};

/// The F-curve through `keys` at frame `f`. A segment's handles reach a third
/// of the way along in frames, so frame is linear in the curve parameter and the
/// value is the cubic Bézier of its four heights. An auto-clamped handle at an
/// extreme is flat; a Vector handle points at the neighbouring key's (flat)
/// handle and reaches half way to it, so its height is half way to the
/// neighbour's (a kink: the bounce). For keys that alternate up and down, as a
/// bounce's do, these are Blender's curves to within 3e-7 (its F-curves are
/// floats). Constant before the first key and after the last.
inline double bezierCurve(const std::vector<BezierKey>& keys, double f) {
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const BezierKey& a = keys[k];
    const BezierKey& b = keys[k + 1];
    if (f < a.frame || f > b.frame) continue;
    const double s = (f - a.frame) / (b.frame - a.frame);
    const double c0 = a.vectorHandles ? a.value + (b.value - a.value) / 2 : a.value;
    const double c1 = b.vectorHandles ? b.value + (a.value - b.value) / 2 : b.value;
    const double u = 1 - s;
    return u * u * u * a.value + 3 * u * u * s * c0 + 3 * u * s * s * c1 + s * s * s * b.value;
  }
  return f < keys.front().frame ? keys.front().value : keys.back().value;
}

/// The walkthrough's ball (radius 0.25): its centre's height keys (contacts at
/// 13, 37 and 55, apexes 1.2 and 0.6, at rest from 55), Vector handles at the
/// contacts when `vector`; and its forward travel, 0 → 3 over frames 1..72.
inline std::vector<BezierKey> firstShotHeightKeys(bool vector) {
  constexpr double kContact = 0.25;
  return {{1, 2.0, false},  {13, kContact, vector}, {25, 1.2, false},     {37, kContact, vector},
          {46, 0.6, false}, {55, kContact, vector}, {72, kContact, false}};
}
inline std::vector<BezierKey> firstShotForwardKeys() { return {{1, 0.0, false}, {72, 3.0, false}}; }

}  // namespace squashpose::test
