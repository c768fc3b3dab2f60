#pragma once
// Tracker and pose features (docs/design.md §3): the motion attributes a layer's pose
// space is made of, sampled at every frame of the shot. Everything here runs at
// compile time; the rig keeps the resulting per-frame table, so evaluation does
// no finite differencing.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

/// frames by 3: one point per row.
using Trajectory = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// frames by dimensions: one pose per row (row-major so a frame's pose is contiguous).
using PoseTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// First and second time derivatives of x (sampled at fps), in units per second
/// and per second². Interior: central differences (x[t+1]-x[t-1])/2Δt and
/// (x[t+1]-2x[t]+x[t-1])/Δt². Ends: second-order one-sided forms,
/// (∓3x0 ± 4x1 ∓ x2)/2Δt and (2x0-5x1+4x2-x3)/Δt² (the 3-point (x0-2x1+x2)/Δt²
/// with 3 frames). All of these are exact for quadratic trajectories. With 2
/// frames velocity is the one difference and acceleration 0; with 1, both 0.
/// `difference` Backward takes velocity as (x[t]-x[t-1])/Δt and Forward as
/// (x[t+1]-x[t])/Δt, the first (last) frame taking its one difference; the
/// acceleration is the central second difference whatever the velocity's.
void differentiate(const Trajectory& x, double fps, Trajectory& velocity, Trajectory& acceleration,
                   scene::VelocityDifference difference = scene::VelocityDifference::Central);

/// World-space tracker position at each frame of `range` (frames by 3):
/// Origin is M(t)·0; Vertex is M(t)·base(t)[v]; Centroid the mean of its vertices'
/// M(t)·base(t). The tracker follows the *undeformed* animation: the pose drives
/// the deformation, so it must not depend on it. `transforms` has one M per frame;
/// `where` prefixes messages. Throws InputError for vertex indices out of range.
Trajectory trackerTrajectory(const scene::Tracker& tracker, const std::vector<Eigen::Affine3d>& transforms,
                             const scene::Animation& animation, const Points3d& rest, const std::string& where);

/// A layer's pose space sampled over the shot.
struct PoseTrack {
  std::vector<std::string> names;  ///< per dimension: "position.y", "speed", "direction.y", channel name
  PoseTable raw;                   ///< frames by D, scene units (per second, per second²)
  Eigen::VectorXd scales;          ///< D; raw is divided by these
  PoseTable normalised;            ///< frames by D: raw / scales
  std::vector<std::string> warnings;
};

/// Builds the pose table of `spec` over the shot. Feature semantics:
/// - Position / Velocity / Acceleration: one dimension per enabled mask axis;
/// - Speed: |v| of the velocity restricted to the mask's axes (mask Y only = vertical
///   speed), one dimension;
/// - Direction: that restricted velocity divided by its length, one dimension per
///   enabled axis, and 0 where its length is below 1e-9 of its largest value over
///   the shot (at rest there is no direction);
/// - Channel: the channel curve's value at the frame.
/// Velocity (and so speed and direction) is taken by spec.difference.
/// Normalisation: StdDev divides by the population standard deviation over the
/// shot's frames (a constant dimension gets scale 1 and a warning); Instances
/// by the population standard deviation over the poses at `instanceFrames`
/// (the layer's enabled instances; frames outside the shot are left out), and
/// where fewer than two instances or one value at all of them, by StdDev's
/// scale (with a warning when there are two or more); None by 1; Explicit by
/// spec.scales. Throws InputError (prefixed by `where`) for no features, a
/// repeated dimension, a mask with no axis, an unknown channel, or bad
/// explicit scales, before anything is sampled.
PoseTrack computePoseTrack(const scene::PoseSpaceSpec& spec, const std::vector<Eigen::Affine3d>& transforms,
                           const scene::Animation& animation, const Points3d& rest,
                           const std::vector<int>& instanceFrames, const std::string& where);

}  // namespace squashpose::deformer
