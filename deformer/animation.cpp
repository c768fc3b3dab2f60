#include "deformer/animation.h"

#include <algorithm>
#include <cmath>

namespace squashpose::deformer {
namespace {

// Index of the last key with key.frame <= frame; keys.size() >= 2 and
// keys[0].frame <= frame < keys.back().frame hold here.
template <class Keys>
std::size_t segmentOf(const Keys& keys, double frame) {
  auto it = std::upper_bound(keys.begin(), keys.end(), frame,
                             [](double f, const auto& k) { return f < k.frame; });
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

template <class Value>
Value hermite(const Value& v0, const Value& m0, const Value& v1, const Value& m1, double h,
              double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * v1 +
         (s3 - s2) * h * m1;
}

// Shared by scalar curves and the vector components of transforms. `value`
// reads a key's value; `slopes` gives a segment's (out of i, in of i+1).
template <class Value, class Keys, class GetValue, class GetSlopes>
Value interpolate(const Keys& keys, scene::Interpolation mode, double frame, GetValue value,
                  GetSlopes bezierSlopes) {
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
      return hermite<Value>(v0, autoSlope<Value>(keys, i, value), v1,
                            autoSlope<Value>(keys, i + 1, value), h, s);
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
    const double in =
        keys[i + 1].inSlope ? *keys[i + 1].inSlope : autoSlope<double>(keys, i + 1, value);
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

Eigen::Affine3d evaluateTransform(const scene::TransformTrack& track, double frame) {
  const auto& keys = track.keys;
  if (keys.empty()) return Eigen::Affine3d::Identity();
  using V = Eigen::Vector3d;
  // Bezier has no per-key tangents on transforms: auto (Catmull-Rom) slopes.
  auto vecSlopes = [&](auto value) {
    return [&keys, value](std::size_t i) {
      return std::pair<V, V>(autoSlope<V>(keys, i, value), autoSlope<V>(keys, i + 1, value));
    };
  };
  auto tr = [](const scene::TransformKey& k) -> V { return k.translation; };
  auto sc = [](const scene::TransformKey& k) -> V { return k.scale; };
  const V t = interpolate<V>(keys, track.interpolation, frame, tr, vecSlopes(tr));
  const V s = interpolate<V>(keys, track.interpolation, frame, sc, vecSlopes(sc));

  Eigen::Quaterniond q;
  if (frame <= keys.front().frame || keys.size() == 1) {
    q = toQuaternion(keys.front().rotation);
  } else if (frame >= keys.back().frame) {
    q = toQuaternion(keys.back().rotation);
  } else {
    const std::size_t i = segmentOf(keys, frame);
    const Eigen::Quaterniond q0 = toQuaternion(keys[i].rotation);
    const double u = (frame - keys[i].frame) / (keys[i + 1].frame - keys[i].frame);
    q = track.interpolation == scene::Interpolation::Step
            ? q0
            : q0.slerp(u, toQuaternion(keys[i + 1].rotation));  // Eigen takes the shortest arc
  }
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.translate(t).rotate(q).scale(s);
  return m;
}

}  // namespace squashpose::deformer
