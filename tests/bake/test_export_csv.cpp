// Pose CSV: the header names the rig's pose dimensions and instances, each
// row holds exactly the rig's raw pose, normalised pose and α for its frame,
// and a sub-range gives the same rows as the whole shot.
#include <gtest/gtest.h>

#include <sstream>

#include "bake/export_csv.h"
#include "deformer/shot_samples.h"
#include "deformer/rig.h"
#include "bake/test_export_scene.h"

namespace sp = squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream s(text);
  while (std::getline(s, part, separator)) parts.push_back(part);
  return parts;
}

}  // namespace

TEST(ExportCsv, HeaderAndRowsHoldTheRigsValues) {
  const Scene scene = sp::test::makeExportScene();
  const Rig rig = Rig::compile(scene, sp::test::cageOnly());
  const ShotSamples samples = sampleShot(rig, rig.frames());
  const std::string csv = poseCsvText(samples, 0);
  const std::vector<std::string> lines = split(csv, '\n');
  ASSERT_EQ(static_cast<int>(lines.size()), 1 + rig.frames().count());

  const std::vector<std::string> header = split(lines[0], ',');
  const std::vector<std::string>& dims = rig.poseSpace(0).dimensionNames;
  const int d = static_cast<int>(dims.size()), n = rig.instanceCount(0);
  ASSERT_EQ(static_cast<int>(header.size()), 2 + 2 * d + n);
  EXPECT_EQ(header[0], "frame");
  EXPECT_EQ(header[1], "time");
  EXPECT_EQ(header[2], "raw:" + dims[0]);
  EXPECT_EQ(header[2 + d], "normalised:" + dims[0]);
  EXPECT_EQ(header[2 + 2 * d], "alpha:stretch");

  Eigen::VectorXd alpha(n);
  for (int f = 1; f <= rig.frames().last; ++f) {
    const std::vector<std::string> row = split(lines[f], ',');
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(std::stoi(row[0]), f);
    const Eigen::VectorXd raw = rig.rawPose(0, f), norm = rig.normalisedPose(0, f);
    rig.alphas(0, f, alpha);
    // Shortest round-trip text: parsing gives back the very same double.
    for (int k = 0; k < d; ++k) {
      EXPECT_EQ(std::stod(row[2 + k]), raw[k]);
      EXPECT_EQ(std::stod(row[2 + d + k]), norm[k]);
    }
    for (int i = 0; i < n; ++i) EXPECT_EQ(std::stod(row[2 + 2 * d + i]), alpha[i]);
  }
  // λ = 0 interpolates: each instance's α is 1 at its own frame.
  const std::vector<std::string> atStretch = split(lines[20], ',');
  EXPECT_NEAR(std::stod(atStretch[2 + 2 * d]), 1.0, 1e-9);
}

TEST(ExportCsv, ASubRangeHasTheSameRows) {
  const Scene scene = sp::test::makeExportScene(48, true);
  const Rig rig = Rig::compile(scene, sp::test::cageOnly());
  const ShotSamples whole = sampleShot(rig, rig.frames());
  const ShotSamples part = sampleShot(rig, {17, 31});
  for (int l = 0; l < rig.layerCount(); ++l) {
    const std::vector<std::string> a = split(poseCsvText(whole, l), '\n');
    const std::vector<std::string> b = split(poseCsvText(part, l), '\n');
    ASSERT_EQ(b.size(), 1u + 15u);
    EXPECT_EQ(a[0], b[0]);
    for (int k = 0; k < 15; ++k) EXPECT_EQ(a[17 + k], b[1 + k]) << "layer " << l << " frame " << 17 + k;
  }
}

TEST(ExportCsv, FileNamesAreSafeAndDistinct) {
  ShotSamples samples;
  samples.layers.resize(3);
  samples.layers[0].name = "squash stretch";
  samples.layers[1].name = "a/b";
  samples.layers[2].name = "a b";
  EXPECT_EQ(poseCsvFileName(samples, "ball", 0), "ball.squash_stretch.csv");
  // "a/b" and "a b" would both become a_b: the index is used instead.
  EXPECT_EQ(poseCsvFileName(samples, "ball", 1), "ball.layer1.csv");
  EXPECT_EQ(poseCsvFileName(samples, "ball", 2), "ball.layer2.csv");
}
