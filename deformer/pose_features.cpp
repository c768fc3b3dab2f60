#include "deformer/pose_features.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "deformer/animation.h"
#include "deformer/per_vertex.h"
#include "deformer/skinning.h"
#include "scene/pose_dimensions.h"
#include "scene/names.h"

namespace squashpose::deformer {
namespace {

Eigen::Vector3d masked(const Eigen::Vector3d& v, const std::array<bool, 3>& m) {
  return {m[0] ? v.x() : 0.0, m[1] ? v.y() : 0.0, m[2] ? v.z() : 0.0};
}

}  // namespace

void differentiate(const Trajectory& x, double fps, Trajectory& velocity, Trajectory& acceleration,
                   scene::VelocityDifference difference) {
  const Eigen::Index n = x.rows();
  velocity.setZero(n, 3);
  acceleration.setZero(n, 3);
  if (n < 2) return;
  const double dt = 1.0 / fps;
  if (n == 2) {
    velocity.row(0) = velocity.row(1) = (x.row(1) - x.row(0)) / dt;
    return;
  }
  for (Eigen::Index t = 1; t + 1 < n; ++t) {
    velocity.row(t) = (x.row(t + 1) - x.row(t - 1)) / (2 * dt);
    acceleration.row(t) = (x.row(t + 1) - 2 * x.row(t) + x.row(t - 1)) / (dt * dt);
  }
  const Eigen::Index e = n - 1;
  velocity.row(0) = (-3 * x.row(0) + 4 * x.row(1) - x.row(2)) / (2 * dt);
  velocity.row(e) = (3 * x.row(e) - 4 * x.row(e - 1) + x.row(e - 2)) / (2 * dt);
  if (n == 3) {
    acceleration.row(0) = acceleration.row(e) = (x.row(0) - 2 * x.row(1) + x.row(2)) / (dt * dt);
  } else {
    acceleration.row(0) = (2 * x.row(0) - 5 * x.row(1) + 4 * x.row(2) - x.row(3)) / (dt * dt);
    acceleration.row(e) = (2 * x.row(e) - 5 * x.row(e - 1) + 4 * x.row(e - 2) - x.row(e - 3)) / (dt * dt);
  }
  if (difference == scene::VelocityDifference::Central) return;
  // One-sided first differences: backward v[t] is forward v[t-1]. The frame with
  // no neighbour on the chosen side takes its one difference.
  const Eigen::Index shift = difference == scene::VelocityDifference::Backward ? 1 : 0;
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index from = std::clamp<Eigen::Index>(t - shift, 0, n - 2);
    velocity.row(t) = (x.row(from + 1) - x.row(from)) / dt;
  }
}

Trajectory trackerTrajectory(const scene::Tracker& tracker, const std::vector<Eigen::Affine3d>& transforms,
                             const scene::Animation& animation, const Points3d& rest, const std::string& where) {
  const int nv = static_cast<int>(rest.rows());
  if (tracker.kind == scene::TrackerKind::Vertex && tracker.vertices.size() != 1)
    throw InputError(where + ": poseSpace.tracker: a vertex tracker needs exactly one vertex, got " +
                     std::to_string(tracker.vertices.size()));
  if (tracker.kind == scene::TrackerKind::Centroid && tracker.vertices.empty())
    throw InputError(where + ": poseSpace.tracker: a centroid tracker needs at least one vertex");
  if (tracker.kind == scene::TrackerKind::Vertex || tracker.kind == scene::TrackerKind::Centroid) {
    for (std::size_t i = 0; i < tracker.vertices.size(); ++i) {
      const int v = tracker.vertices[i];
      if (v < 0 || v >= nv)
        throw InputError(where + ": poseSpace.tracker.vertices[" + std::to_string(i) + "]: vertex " +
                         std::to_string(v) + " out of range (0.." + std::to_string(nv - 1) + ")");
    }
  }
  const int frames = animation.range.count();
  Trajectory x(frames, 3);
  const Trajectory joint =
      tracker.kind == scene::TrackerKind::Joint ? gltfJointPath(animation, tracker.joint, where) : Trajectory();
  for (int t = 0; t < frames; ++t) {
    const Eigen::Affine3d& m = transforms[static_cast<std::size_t>(t)];
    if (tracker.kind == scene::TrackerKind::Joint) {
      x.row(t) = (m * joint.row(t).transpose()).transpose();
      continue;
    }
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    if (tracker.kind != scene::TrackerKind::Origin) {
      const Points3d& base = baseCageAt(animation.perVertex, rest, animation.range.first + t);
      for (int v : tracker.vertices) local += base.row(v).transpose();
      local /= static_cast<double>(tracker.vertices.size());
    }
    x.row(t) = (m * local).transpose();
  }
  return x;
}

namespace {

/// The checks of a pose space that need no sampling: one message each, naming
/// the feature. The tracker's vertices are checked by trackerTrajectory.
void checkPoseSpace(const scene::PoseSpaceSpec& spec, const scene::Animation& animation, const std::string& where) {
  if (spec.features.empty())
    throw InputError(where + ": poseSpace.features: " + std::string(scene::kNoFeaturesMessage));
  // Each dimension once: a repeated one is a duplicate column everywhere it is shown.
  if (const auto repeated = scene::firstRepeatedDimension(spec.features))
    throw InputError(where + ": poseSpace.features[" + std::to_string(repeated->feature) +
                     "]: " + scene::repeatedDimensionMessage(*repeated));
  int dims = 0;
  for (std::size_t fi = 0; fi < spec.features.size(); ++fi) {
    const scene::Feature& f = spec.features[fi];
    const std::string fwhere = where + ": poseSpace.features[" + std::to_string(fi) + "]";
    if (scene::featureTakesMask(f.kind) && !f.mask[0] && !f.mask[1] && !f.mask[2])
      throw InputError(fwhere + ": the " + std::string(scene::featureKindName(f.kind)) + " mask selects no axis");
    if (f.kind == scene::FeatureKind::Channel && !animation.channels.count(f.channel))
      throw InputError(fwhere + ": channel \"" + f.channel + "\" not found in animation.channels");
    dims += scene::featureDimensions(f);
  }
  if (spec.normalisation != scene::Normalisation::Explicit) return;
  if (static_cast<int>(spec.scales.size()) != dims)
    throw InputError(where + ": poseSpace.scales: " + std::to_string(spec.scales.size()) + " scales for " +
                     std::to_string(dims) + " pose dimensions");
  for (std::size_t d = 0; d < spec.scales.size(); ++d) {
    const double s = spec.scales[d];
    if (!(s > 0) || !std::isfinite(s))
      throw InputError(where + ": poseSpace.scales[" + std::to_string(d) + "]: must be a finite number > 0, got " +
                       std::to_string(s));
  }
}

/// The pose dimensions of one feature, one column each, appended to `columns`.
void appendFeatureColumns(const scene::Feature& f, const Trajectory& x, const Trajectory& v, const Trajectory& a,
                          const scene::Animation& animation, std::vector<Eigen::VectorXd>& columns) {
  const Eigen::Index frames = x.rows();
  switch (f.kind) {
    case scene::FeatureKind::Position:
    case scene::FeatureKind::Velocity:
    case scene::FeatureKind::Acceleration: {
      const Trajectory& src = f.kind == scene::FeatureKind::Position   ? x
                              : f.kind == scene::FeatureKind::Velocity ? v
                                                                       : a;
      for (int ax = 0; ax < 3; ++ax)
        if (f.mask[ax]) columns.push_back(src.col(ax));
      return;
    }
    case scene::FeatureKind::Speed:
    case scene::FeatureKind::Direction: {
      Eigen::VectorXd speed(frames);
      for (Eigen::Index t = 0; t < frames; ++t) speed[t] = masked(v.row(t).transpose(), f.mask).norm();
      if (f.kind == scene::FeatureKind::Speed) {
        columns.push_back(speed);
        return;
      }
      const double tiny = 1e-9 * (frames > 0 ? speed.maxCoeff() : 0.0);
      for (int ax = 0; ax < 3; ++ax) {
        if (!f.mask[ax]) continue;
        Eigen::VectorXd d(frames);
        for (Eigen::Index t = 0; t < frames; ++t) d[t] = speed[t] > tiny ? v(t, ax) / speed[t] : 0.0;
        columns.push_back(d);
      }
      return;
    }
    case scene::FeatureKind::Channel: {
      const scene::ScalarCurve& curve = animation.channels.at(f.channel);
      Eigen::VectorXd c(frames);
      for (Eigen::Index t = 0; t < frames; ++t)
        c[t] = evaluateCurve(curve, animation.range.first + static_cast<int>(t));
      columns.push_back(c);
      return;
    }
  }
}

/// The population standard deviation of `values`, and whether it is
/// distinguishable from rounding: at most 1e-12 of the values' magnitude is a
/// constant, whose division would make rounding noise look like distance.
struct Spread {
  double deviation = 0.0;
  bool constant = true;
};
Spread spreadOf(const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() == 0) return {};
  const double mean = values.mean();
  const double sd = std::sqrt((values.array() - mean).square().mean());
  return {sd, !(sd > 1e-12 * std::max(1.0, values.cwiseAbs().maxCoeff()))};
}

/// The instance poses' rows of `raw`: one per frame of `instanceFrames` inside the shot.
Eigen::MatrixXd instanceRows(const PoseTable& raw, const scene::FrameRange& range,
                             const std::vector<int>& instanceFrames) {
  std::vector<Eigen::Index> rows;
  for (int f : instanceFrames)
    if (f >= range.first && f <= range.last) rows.push_back(f - range.first);
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), raw.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = raw.row(rows[i]);
  return out;
}

/// Each dimension's scale s_d under the spec's normalisation (docs/design.md §3.3).
void scaleDimensions(const scene::PoseSpaceSpec& spec, const scene::FrameRange& range,
                     const std::vector<int>& instanceFrames, const std::string& where, PoseTrack& track) {
  const Eigen::Index dims = track.raw.cols();
  track.scales = Eigen::VectorXd::Ones(dims);
  if (spec.normalisation == scene::Normalisation::None) return;
  if (spec.normalisation == scene::Normalisation::Explicit) {
    for (Eigen::Index d = 0; d < dims; ++d) track.scales[d] = spec.scales[static_cast<std::size_t>(d)];
    return;
  }
  const Eigen::MatrixXd instances = spec.normalisation == scene::Normalisation::Instances
                                        ? instanceRows(track.raw, range, instanceFrames)
                                        : Eigen::MatrixXd();
  for (Eigen::Index d = 0; d < dims; ++d) {
    const std::string& name = track.names[static_cast<std::size_t>(d)];
    if (instances.rows() >= 2) {
      const Spread overInstances = spreadOf(instances.col(d));
      if (!overInstances.constant) {
        track.scales[d] = overInstances.deviation;
        continue;
      }
      track.warnings.push_back(where + ": pose dimension \"" + name +
                               "\" is the same at every instance; it is scaled by its spread over the shot");
    }
    const Spread overShot = spreadOf(track.raw.col(d));
    if (!overShot.constant)
      track.scales[d] = overShot.deviation;
    else
      track.warnings.push_back(where + ": pose dimension \"" + name + "\" is constant over the shot; its scale is 1");
  }
}

}  // namespace

PoseTrack computePoseTrack(const scene::PoseSpaceSpec& spec, const std::vector<Eigen::Affine3d>& transforms,
                           const scene::Animation& animation, const Points3d& rest,
                           const std::vector<int>& instanceFrames, const std::string& where) {
  checkPoseSpace(spec, animation, where);
  const Trajectory x = trackerTrajectory(spec.tracker, transforms, animation, rest, where);
  Trajectory v, a;
  differentiate(x, animation.fps, v, a, spec.difference);

  PoseTrack track;
  std::vector<Eigen::VectorXd> columns;
  for (const scene::Feature& f : spec.features) {
    const std::vector<std::string> names = scene::featureDimensionNames(f);
    track.names.insert(track.names.end(), names.begin(), names.end());
    appendFeatureColumns(f, x, v, a, animation, columns);
  }
  track.raw.resize(x.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t d = 0; d < columns.size(); ++d) track.raw.col(static_cast<Eigen::Index>(d)) = columns[d];
  if (!track.raw.allFinite())
    throw InputError(where + ": the pose contains NaN or infinity (check the animation's keys)");
  scaleDimensions(spec, animation.range, instanceFrames, where, track);
  track.normalised = track.raw * track.scales.cwiseInverse().asDiagonal();
  return track;
}

}  // namespace squashpose::deformer
