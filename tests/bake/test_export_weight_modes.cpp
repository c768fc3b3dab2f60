// Each weight mode, baked: the GLB played as a glTF player plays it (base +
// Σ w_i target_i, then T·R·S) gives the OBJ frames the same bake wrote, and
// the CSV's α columns stay in the mode's range. The shot's exact weights leave
// [0, 1], so the modes bake different surfaces; a test of three equal bakes
// would prove nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bake/bake.h"
#include "bake/test_export_glb_reader.h"
#include "bake/test_export_scene.h"
#include "deformer/rig.h"
#include "scene/names.h"

namespace sp = squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;
namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 40;

/// The export shot with wide Gaussians, so that the exact weights overshoot.
Scene wideScene(WeightMode mode) {
  Scene scene = sp::test::makeExportScene(kFrames, true);
  for (Layer& l : scene.layers) {
    l.sigma = 3.0;
    l.weights = mode;
  }
  scene.output.formats = {"obj", "glb", "csv"};
  return scene;
}

fs::path objFrame(const fs::path& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "cube_%04d.obj", frame);
  return dir / name;
}

/// The `alpha:` columns of a pose CSV, row by row.
std::vector<std::vector<double>> csvAlphas(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<int> columns;
  std::istringstream header(line);
  std::string field;
  for (int c = 0; std::getline(header, field, ','); ++c)
    if (field.rfind("alpha:", 0) == 0) columns.push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    for (int c = 0; std::getline(s, field, ','); ++c)
      if (std::find(columns.begin(), columns.end(), c) != columns.end()) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

std::string modeTag(WeightMode mode) { return weightModeName(mode); }

}  // namespace

TEST(BakeWeightModes, TheExactWeightsOfTheShotLeaveZeroOne) {
  const Rig rig = Rig::compile(wideScene(WeightMode::Exact), sp::test::cageOnly());
  EXPECT_LT(rig.diagnostics(0).exactWeightMin, -0.05);
}

TEST(BakeWeightModes, GlbPlaybackIsTheObjFramesInEveryMode) {
  std::vector<std::vector<Eigen::Vector3d>> frameOfMode;  // one OBJ frame per mode, to compare modes
  const int probe = 8;  // between the null at 2..13 and the stretch at 20: exact weights overshoot
  for (WeightMode mode : {WeightMode::Exact, WeightMode::Clamped, WeightMode::Normalised}) {
    SCOPED_TRACE(modeTag(mode));
    const fs::path dir = sp::test::freshDir(std::string("bake-weights-") + modeTag(mode));
    BakeOptions options;
    options.outDir = dir.string();
    bake(wideScene(mode), options);
    const sp::test::LoadedGlb glb = sp::test::loadGlb(sp::test::fileBytes(dir / "cube.glb"));
    ASSERT_EQ(static_cast<int>(glb.times.size()), kFrames);
    for (int f = 1; f <= kFrames; ++f) {
      const sp::test::ObjVertices obj = sp::test::readObjVertices(objFrame(dir, f));
      const std::vector<Eigen::Vector3d> played = sp::test::evaluateGlb(glb, f - 1);
      ASSERT_EQ(played.size(), obj.positions.size());
      double worst = 0;
      for (std::size_t v = 0; v < played.size(); ++v) worst = std::max(worst, (played[v] - obj.positions[v]).norm());
      EXPECT_LT(worst, 1e-5) << "frame " << f;  // float targets against float OBJ positions
      if (f == probe) frameOfMode.push_back(obj.positions);
    }
    for (const char* csv : {"cube.squash-stretch.csv", "cube.wobble.csv"})
      for (const std::vector<double>& row : csvAlphas(dir / csv)) {
        double sum = 0;
        for (double a : row) {
          sum += a;
          if (mode != WeightMode::Exact) {
            EXPECT_GE(a, 0.0) << csv;
            EXPECT_LE(a, 1.0) << csv;
          }
        }
        if (mode == WeightMode::Normalised) {
          EXPECT_LE(sum, 1.0 + 1e-12) << csv;
        }
      }
  }
  ASSERT_EQ(frameOfMode.size(), 3u);
  double exactVsClamped = 0;
  for (std::size_t v = 0; v < frameOfMode[0].size(); ++v)
    exactVsClamped = std::max(exactVsClamped, (frameOfMode[0][v] - frameOfMode[1][v]).norm());
  EXPECT_GT(exactVsClamped, 1e-3) << "the modes baked the same surface at frame " << probe;
}
