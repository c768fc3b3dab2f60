#include "deformer/pose_features.h"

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

void differentiate(const Trajectory& x, double fps, Trajectory& velocity,
                   Trajectory& acceleration) {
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
    acceleration.row(0) =
        (2 * x.row(0) - 5 * x.row(1) + 4 * x.row(2) - x.row(3)) / (dt * dt);
    acceleration.row(e) =
        (2 * x.row(e) - 5 * x.row(e - 1) + 4 * x.row(e - 2) - x.row(e - 3)) / (dt * dt);
  }
}

Trajectory trackerTrajectory(const scene::Tracker& tracker, const std::vector<Eigen::Affine3d>& transforms,
                             const scene::Animation& animation, const Points3d& rest,
                             const std::string& where) {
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
        throw InputError(where + ": poseSpace.tracker.vertices[" + std::to_string(i) +
                         "]: vertex " + std::to_string(v) + " out of range (0.." +
                         std::to_string(nv - 1) + ")");
    }
  }
  const int frames = animation.range.count();
  Trajectory x(frames, 3);
  const Trajectory joint = tracker.kind == scene::TrackerKind::Joint
                               ? gltfJointPath(animation, tracker.joint, where)
                               : Trajectory();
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

PoseTrack computePoseTrack(const scene::PoseSpaceSpec& spec, const std::vector<Eigen::Affine3d>& transforms,
                           const scene::Animation& animation, const Points3d& rest,
                           const std::string& where) {
  if (spec.features.empty())
    throw InputError(where + ": poseSpace.features: at least one feature is needed");
  const int frames = animation.range.count();
  const Trajectory x = trackerTrajectory(spec.tracker, transforms, animation, rest, where);
  Trajectory v, a;
  differentiate(x, animation.fps, v, a);

  PoseTrack track;
  std::vector<Eigen::VectorXd> columns;
  // Each dimension once: a repeated one is a duplicate column everywhere it is shown.
  if (const auto repeated = scene::firstRepeatedDimension(spec.features))
    throw InputError(where + ": poseSpace.features[" + std::to_string(repeated->feature) +
                     "]: " + scene::repeatedDimensionMessage(*repeated));
  for (std::size_t fi = 0; fi < spec.features.size(); ++fi) {
    const scene::Feature& f = spec.features[fi];
    const std::string fwhere = where + ": poseSpace.features[" + std::to_string(fi) + "]";
    if (scene::featureTakesMask(f.kind) && !f.mask[0] && !f.mask[1] && !f.mask[2])
      throw InputError(fwhere + ": the " + std::string(scene::featureKindName(f.kind)) +
                       " mask selects no axis");
    const std::vector<std::string> names = scene::featureDimensionNames(f);
    track.names.insert(track.names.end(), names.begin(), names.end());
    switch (f.kind) {
      case scene::FeatureKind::Position:
      case scene::FeatureKind::Velocity:
      case scene::FeatureKind::Acceleration: {
        const Trajectory& src = f.kind == scene::FeatureKind::Position ? x
                                : f.kind == scene::FeatureKind::Velocity ? v : a;
        for (int ax = 0; ax < 3; ++ax) {
          if (!f.mask[ax]) continue;
          columns.push_back(src.col(ax));
        }
        break;
      }
      case scene::FeatureKind::Speed:
      case scene::FeatureKind::Direction: {
        Eigen::VectorXd speed(frames);
        for (int t = 0; t < frames; ++t) speed[t] = masked(v.row(t).transpose(), f.mask).norm();
        if (f.kind == scene::FeatureKind::Speed) {
          columns.push_back(speed);
          break;
        }
        const double tiny = 1e-9 * (frames > 0 ? speed.maxCoeff() : 0.0);
        for (int ax = 0; ax < 3; ++ax) {
          if (!f.mask[ax]) continue;
          Eigen::VectorXd d(frames);
          for (int t = 0; t < frames; ++t) d[t] = speed[t] > tiny ? v(t, ax) / speed[t] : 0.0;
          columns.push_back(d);
        }
        break;
      }
      case scene::FeatureKind::Channel: {
        auto it = animation.channels.find(f.channel);
        if (it == animation.channels.end())
          throw InputError(fwhere + ": channel \"" + f.channel + "\" not found in animation.channels");
        Eigen::VectorXd c(frames);
        for (int t = 0; t < frames; ++t) c[t] = evaluateCurve(it->second, animation.range.first + t);
        columns.push_back(c);
        break;
      }
    }
  }

  const Eigen::Index dims = static_cast<Eigen::Index>(columns.size());
  track.raw.resize(frames, dims);
  for (Eigen::Index d = 0; d < dims; ++d) track.raw.col(d) = columns[static_cast<std::size_t>(d)];
  if (!track.raw.allFinite())
    throw InputError(where + ": the pose contains NaN or infinity (check the animation's keys)");

  track.scales = Eigen::VectorXd::Ones(dims);
  switch (spec.normalisation) {
    case scene::Normalisation::None:
      break;
    case scene::Normalisation::Explicit:
      if (static_cast<Eigen::Index>(spec.scales.size()) != dims)
        throw InputError(where + ": poseSpace.scales: " + std::to_string(spec.scales.size()) +
                         " scales for " + std::to_string(dims) + " pose dimensions");
      for (Eigen::Index d = 0; d < dims; ++d) {
        const double s = spec.scales[static_cast<std::size_t>(d)];
        if (!(s > 0) || !std::isfinite(s))
          throw InputError(where + ": poseSpace.scales[" + std::to_string(d) +
                           "]: must be a finite number > 0, got " + std::to_string(s));
        track.scales[d] = s;
      }
      break;
    case scene::Normalisation::StdDev:
      for (Eigen::Index d = 0; d < dims; ++d) {
        const auto col = track.raw.col(d);
        const double mean = col.mean();
        const double sd = std::sqrt((col.array() - mean).square().mean());
        // A constant dimension carries no information; dividing by ~0 would make
        // rounding noise look like distance.
        if (sd > 1e-12 * std::max(1.0, col.cwiseAbs().maxCoeff())) {
          track.scales[d] = sd;
        } else {
          track.warnings.push_back(where + ": pose dimension \"" +
                                   track.names[static_cast<std::size_t>(d)] +
                                   "\" is constant over the shot; its scale is 1");
        }
      }
      break;
  }
  track.normalised = track.raw * track.scales.cwiseInverse().asDiagonal();
  return track;
}

}  // namespace squashpose::deformer
