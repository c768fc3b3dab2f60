#pragma once
// Evaluation of authored animation: scalar curves (custom channels, and the
// components of translation and scale) and object transforms. Frames are
// doubles so a curve can be sampled between frames; the rig samples whole frames.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

/// Value of `curve` at `frame`. Before the first key / after the last the end
/// value holds (no extrapolation, so a channel never runs away off its keys).
/// No keys: 0. Per mode:
/// - Step: the value of the last key at or before `frame`;
/// - Linear: straight line between the bracketing keys;
/// - CatmullRom: cubic Hermite through the keys with slopes
///   (v[i+1]-v[i-1]) / (f[i+1]-f[i-1]), one-sided at the end keys;
/// - Bezier: cubic Hermite with each key's in/out slope (value per frame),
///   the Catmull-Rom slope where a slope is absent. A Bézier segment with
///   control values v0, v0+out0·h/3, v1-in1·h/3, v1 over h frames is exactly this.
/// - Monotone: cubic Hermite with Fritsch-Butland slopes (0 at a key that is a
///   local extremum or next to a flat segment, else the weighted harmonic mean
///   of the neighbouring secants; the end keys' one-sided secant), so the curve
///   never leaves the range of the two keys it runs between (docs/design.md §3.1).
double evaluateCurve(const scene::ScalarCurve& curve, double frame);

/// The authored rotation as a unit quaternion. Euler XYZ degrees mean rotate
/// about X first, then Y, then Z (R = Rz·Ry·Rx, Blender's "XYZ Euler").
/// A quaternion wins if both are present; neither is the identity.
Eigen::Quaterniond toQuaternion(const scene::Rotation& rotation);

/// Throws InputError if the track asks for Bezier, which needs per-key slopes
/// transform keys do not have.
void checkTransformTrack(const scene::TransformTrack& track);

/// M(frame) = T·R·S. Translation and scale follow the track's interpolation
/// per component. Rotation: when no key is a quaternion, each Euler angle
/// (x, y, z; a key without rotation is 0, 0, 0) follows the track's
/// interpolation and R = Rz·Ry·Rx of the result, so 0° -> 720° turns twice;
/// otherwise rotation slerps (shortest arc) between the bracketing keys, or
/// holds for Step. No keys: identity. Throws as checkTransformTrack.
Eigen::Affine3d evaluateTransform(const scene::TransformTrack& track, double frame);

}  // namespace squashpose::deformer
