#pragma once
// What the bake command tests share: running `squashpose` and capturing its
// output (tests/support/process.h), a small scene written as files (cube cage OBJ, sculpt OBJs, scene
// JSON in the agreed format), and comparing point sets.
#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bake/test_export_scene.h"
#include "support/process.h"

namespace squashpose::test {

using RunResult = ProcessResult;

/// Runs `squashpose ARGS...` with stdout and stderr captured (not a terminal).
inline RunResult runCli(const std::vector<std::string>& args) { return runProgram(SQUASHPOSE_CLI, args); }

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string objOf(const cage::Points3d& points, const cage::Cage& topology) {
  std::string text;
  char line[128];
  for (Eigen::Index v = 0; v < points.rows(); ++v) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", points(v, 0), points(v, 1), points(v, 2));
    text += line;
  }
  std::size_t at = 0;
  for (int n : topology.faceVertexCounts) {
    text += 'f';
    for (int k = 0; k < n; ++k) {
      text += ' ';
      text += std::to_string(topology.faceVertexIndices[at + k] + 1);
    }
    at += n;
    text += '\n';
  }
  return text;
}

struct CubeSceneOptions {
  int frames = 48;
  int level = 2;
  std::string formats = R"(["glb", "obj", "csv", "png"])";
};

inline CubeSceneOptions cubeFrames(int frames) {
  CubeSceneOptions o;
  o.frames = frames;
  return o;
}

/// The export tests' cube shot (see test_export_scene.h) as files in `dir`:
/// cube.obj, two sculpt OBJs and cube.json. Returns the scene path.
inline std::filesystem::path writeCubeScene(const std::filesystem::path& dir, const CubeSceneOptions& o = {}) {
  const cage::Cage cube = exportCube();
  writeText(dir / "cube.obj", objOf(cube.restPositions, cube));
  writeText(dir / "cube_stretch.obj", objOf(exportCubeScaled(0.8, 1.35, 0.8), cube));
  writeText(dir / "cube_squash.obj", objOf(exportCubeScaled(1.3, 0.65, 1.3), cube));
  std::ostringstream keys;
  for (int f = 1; f <= o.frames; ++f) {
    char key[256];
    std::snprintf(key, sizeof key,
                  "%s{\"frame\": %d, \"translate\": [%.17g, %.17g, 0], \"rotate\": [0, %.17g, %.17g], "
                  "\"scale\": [1, %.17g, 1]}",
                  f > 1 ? ",\n        " : "", f, 0.05 * (f - 1), bounceHeight(f), 3.0 * (f - 1),
                  10.0 * std::sin(f * 0.2), 1.0 + 0.1 * std::sin(f * 0.3));
    keys << key;
  }
  // Like makeExportScene, a short shot keeps only the instances inside it.
  std::string instances;
  const std::pair<int, const char*> all[] = {{20, R"({"name": "stretch", "frame": 20, "sculpt": "cube_stretch.obj"})"},
                                             {25, R"({"name": "squash", "frame": 25, "sculpt": "cube_squash.obj"})"},
                                             {13, R"({"name": "rest-high", "frame": 13, "null": true})"}};
  for (const auto& [frame, text] : all)
    if (frame <= o.frames) {
      if (!instances.empty()) instances += ",\n                   ";
      instances += text;
    }
  std::ostringstream json;
  json << R"({
  "squashpose": 1,
  "cage": "cube.obj",
  "scheme": "catmark",
  "animation": {
    "fps": 24,
    "frames": [1, )"
       << o.frames << R"(],
    "transform": {"interpolation": "linear", "keys": [
        )"
       << keys.str() << R"(]}
  },
  "layers": [
    {"name": "squash-stretch", "enabled": true,
     "pose": {"tracker": "origin",
              "features": [{"type": "position", "mask": "y"}, {"type": "speed"}],
              "normalise": "stddev"},
     "sigma": 1.0, "lambda": 0.0, "carrier": "cage",
     "instances": [)"
       << instances << R"(]}
  ],
  "output": {"level": )"
       << o.level << R"(, "limit": true, "formats": )" << o.formats << R"(, "name": "cube"}
}
)";
  writeText(dir / "cube.json", json.str());
  return dir / "cube.json";
}

/// Largest distance from a point of `a` to its nearest point of `b`.
inline double hausdorffOneWay(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double worst = 0;
  for (const Eigen::Vector3d& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& q : b) best = std::min(best, (p - q).squaredNorm());
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}

}  // namespace squashpose::test
