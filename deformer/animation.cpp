#include "deformer/animation.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace squashpose::deformer {
namespace {

// Index of the last key with key.frame <= frame; keys.size() >= 2 and
// keys[0].frame <= frame < keys.back().frame hold here.
template <class Keys>
std::size_t segmentOf(const Keys& keys, double frame) {
  auto it = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const auto& k) { return f < k.frame; });
  return static_cast<std::size_t>(std::distance(keys.begin(), it)) - 1;
}

// Catmull-Rom slope (value per frame) at key i of values v over frames f.
template <class Value, class GetValue, class Keys>
Value autoSlope(const Keys& keys, std::size_t i, GetValue value) {
  const std::size_t n = keys.size();
  const std::size_t lo = i == 0 ? 0 : i - 1;
  const std::size_t hi = i + 1 == n ? n - 1 : i + 1;
  return (value(keys[hi]) - value(keys[lo])) / (keys[hi].frame - keys[lo].frame);
}

// Monotone (Fritsch-Butland, as PCHIP) slope at a key between segments of
// slopes (secants) a and b, frame lengths ha and hb: 0 at a local extremum or
// next to a flat segment, else the weighted harmonic mean of a and b. It lies
// within [0, 3] times either secant, inside Fritsch and Carlson's region where
// the cubic cannot overshoot.
double monotoneSlope(double a, double b, double ha, double hb) {
  if (a * b <= 0) return 0.0;
  const double wa = 2 * hb + ha, wb = hb + 2 * ha;
  return (wa + wb) / (wa / a + wb / b);
}

Eigen::Vector3d monotoneSlope(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ha, double hb) {
  return {monotoneSlope(a.x(), b.x(), ha, hb), monotoneSlope(a.y(), b.y(), ha, hb),
          monotoneSlope(a.z(), b.z(), ha, hb)};
}

// Monotone slope at key i; the end keys take their segment's secant, as
// Catmull-Rom does.
template <class Value, class GetValue, class Keys>
Value clampedSlope(const Keys& keys, std::size_t i, GetValue value) {
  const std::size_t n = keys.size();
  if (i == 0 || i + 1 == n) return autoSlope<Value>(keys, i, value);
  const double ha = keys[i].frame - keys[i - 1].frame, hb = keys[i + 1].frame - keys[i].frame;
  const Value a = (value(keys[i]) - value(keys[i - 1])) / ha;
  const Value b = (value(keys[i + 1]) - value(keys[i])) / hb;
  return monotoneSlope(a, b, ha, hb);
}

template <class Value>
Value hermite(const Value& v0, const Value& m0, const Value& v1, const Value& m1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * v1 + (s3 - s2) * h * m1;
}

// Shared by scalar curves and the vector components of transforms. `value`
// reads a key's value; `slopes` gives a segment's (out of i, in of i+1).
template <class Value, class Keys, class GetValue, class GetSlopes>
Value interpolate(const Keys& keys, scene::Interpolation mode, double frame, GetValue value, GetSlopes bezierSlopes) {
  if (frame <= keys.front().frame || keys.size() == 1) return value(keys.front());
  if (frame >= keys.back().frame) return value(keys.back());
  const std::size_t i = segmentOf(keys, frame);
  const Value v0 = value(keys[i]);
  const Value v1 = value(keys[i + 1]);
  const double h = keys[i + 1].frame - keys[i].frame;
  const double s = (frame - keys[i].frame) / h;
  switch (mode) {
    case scene::Interpolation::Step:
      return v0;
    case scene::Interpolation::Linear:
      return (1 - s) * v0 + s * v1;
    case scene::Interpolation::CatmullRom:
      return hermite<Value>(v0, autoSlope<Value>(keys, i, value), v1, autoSlope<Value>(keys, i + 1, value), h, s);
    case scene::Interpolation::Monotone:
      return hermite<Value>(v0, clampedSlope<Value>(keys, i, value), v1, clampedSlope<Value>(keys, i + 1, value), h, s);
    case scene::Interpolation::Bezier: {
      const auto [m0, m1] = bezierSlopes(i);
      return hermite<Value>(v0, m0, v1, m1, h, s);
    }
  }
  return v0;
}

}  // namespace

double evaluateCurve(const scene::ScalarCurve& curve, double frame) {
  const auto& keys = curve.keys;
  if (keys.empty()) return 0.0;
  auto value = [](const scene::ScalarKey& k) { return k.value; };
  auto slopes = [&](std::size_t i) {
    const double out = keys[i].outSlope ? *keys[i].outSlope : autoSlope<double>(keys, i, value);
    const double in = keys[i + 1].inSlope ? *keys[i + 1].inSlope : autoSlope<double>(keys, i + 1, value);
    return std::pair<double, double>(out, in);
  };
  return interpolate<double>(keys, curve.interpolation, frame, value, slopes);
}

Eigen::Quaterniond toQuaternion(const scene::Rotation& rotation) {
  if (rotation.quaternion) return rotation.quaternion->normalized();
  if (rotation.eulerXyzDegrees) {
    const Eigen::Vector3d r = *rotation.eulerXyzDegrees * (M_PI / 180.0);
    return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
  }
  return Eigen::Quaterniond::Identity();
}

namespace {

// Euler keys turn per angle (each of x, y, z interpolated as a curve, so
// 0 -> 720 degrees turns twice); a track with any quaternion key slerps
// between neighbouring keys along the shortest arc.
bool eulerTrack(const std::vector<scene::TransformKey>& keys) {
  return std::none_of(keys.begin(), keys.end(),
                      [](const scene::TransformKey& k) { return k.rotation.quaternion.has_value(); });
}

Eigen::Quaterniond slerpRotation(const scene::TransformTrack& track, double frame) {
  const auto& keys = track.keys;
  if (frame <= keys.front().frame || keys.size() == 1) return toQuaternion(keys.front().rotation);
  if (frame >= keys.back().frame) return toQuaternion(keys.back().rotation);
  const std::size_t i = segmentOf(keys, frame);
  const Eigen::Quaterniond q0 = toQuaternion(keys[i].rotation);
  if (track.interpolation == scene::Interpolation::Step) return q0;
  const double u = (frame - keys[i].frame) / (keys[i + 1].frame - keys[i].frame);
  return q0.slerp(u, toQuaternion(keys[i + 1].rotation));  // Eigen takes the shortest arc
}

}  // namespace

void checkTransformTrack(const scene::TransformTrack& track) {
  if (track.interpolation == scene::Interpolation::Bezier)
    throw InputError(
        "animation.transform.interpolation: \"bezier\" needs per-key slopes, which transform keys do "
        "not have; use \"monotone\" (what Blender's auto-clamped handles do), \"catmull-rom\", "
        "\"linear\" or \"step\"");
}

Eigen::Affine3d evaluateTransform(const scene::TransformTrack& track, double frame) {
  checkTransformTrack(track);
  const auto& keys = track.keys;
  if (keys.empty()) return Eigen::Affine3d::Identity();
  using V = Eigen::Vector3d;
  auto noSlopes = [](std::size_t) { return std::pair<V, V>(V::Zero(), V::Zero()); };  // never Bezier here
  auto tr = [](const scene::TransformKey& k) -> V { return k.translation; };
  auto sc = [](const scene::TransformKey& k) -> V { return k.scale; };
  const V t = interpolate<V>(keys, track.interpolation, frame, tr, noSlopes);
  const V s = interpolate<V>(keys, track.interpolation, frame, sc, noSlopes);

  Eigen::Quaterniond q;
  if (eulerTrack(keys)) {
    auto angles = [](const scene::TransformKey& k) -> V { return k.rotation.eulerXyzDegrees.value_or(V::Zero()); };
    scene::Rotation r;
    r.eulerXyzDegrees = interpolate<V>(keys, track.interpolation, frame, angles, noSlopes);
    q = toQuaternion(r);
  } else {
    q = slerpRotation(track, frame);
  }
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.translate(t).rotate(q).scale(s);
  return m;
}

}  // namespace squashpose::deformer
