#pragma once
// Private to the Session's files: what it caches between frames (the views
// over the whole shot, the ghosts' meshes, the rest volume), each entry keyed
// by the versions it was computed for.
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>

#include "deformer/shot_samples.h"
#include "viewer/core/session.h"

namespace squashpose::viewer {

namespace session_detail {
using Clock = std::chrono::steady_clock;
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace session_detail

struct Session::Caches {
  std::uint64_t pathKey = ~0ull;
  int pathLayer = -1;
  std::vector<Eigen::Vector3d> trackerPath;

  std::uint64_t ghostKey = ~0ull, ghostTopology = ~0ull;
  int ghostLayer = -1;
  struct Mesh {
    Points3f positions, normals;
  };
  std::map<int, Mesh> ghostMeshes;  // by rig instance index
  Points3d ghostCage;

  std::uint64_t plotKey = ~0ull;
  deformer::ShotSamples plot;

  std::uint64_t restVolumeTopology = ~0ull;
  double restVolume = 0.0;

  std::uint64_t curveKey = ~0ull;
  std::unique_ptr<deformer::Rig::Workspace> curveWorkspace;
  Points3d curveCage;
  Points3f curvePositions, curveNormals;
};

}  // namespace squashpose::viewer
