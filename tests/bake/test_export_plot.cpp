// Pose plot: a valid PNG, one panel per layer, deterministic, with the curves
// and instance markers drawn in their colours.
#include <gtest/gtest.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <set>

#include "bake/export_plot.h"
#include "bake/export_plot_canvas.h"
#include "deformer/shot_samples.h"
#include "deformer/rig.h"
#include "bake/test_export_scene.h"

namespace sp = squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  Rgb at(int x, int y) const {
    const unsigned char* p = &rgb[(std::size_t(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

Image decode(const std::string& png) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                              static_cast<int>(png.size()), &image.width, &image.height, &channels, 3);
  if (data) {
    image.rgb.assign(data, data + std::size_t(image.width) * image.height * 3);
    stbi_image_free(data);
  }
  return image;
}

int countColour(const Image& image, Rgb colour) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == colour;
  return n;
}

}  // namespace

TEST(ExportPlot, OnePanelPerLayerWithCurvesAndMarkers) {
  const Scene scene = sp::test::makeExportScene(48, true);
  const Rig rig = Rig::compile(scene, sp::test::cageOnly());
  const ShotSamples samples = sampleShot(rig, rig.frames());
  PlotOptions options;
  options.title = "cube";
  const std::string png = posePlotPng(samples, options);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const Image image = decode(png);
  ASSERT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 34 + 2 * 460);
  // Curves in the first two palette colours, markers in the third (the null).
  EXPECT_GT(countColour(image, {31, 119, 180}), 500);
  EXPECT_GT(countColour(image, {255, 127, 14}), 500);
  EXPECT_GT(countColour(image, {44, 160, 44}), 50);
  // Mostly background: an animator reads it, it is not a wall of ink.
  EXPECT_GT(countColour(image, {255, 255, 255}), image.width * image.height / 2);
  EXPECT_EQ(png, posePlotPng(samples, options));
}

TEST(ExportPlot, CopesWithASingleFrameAndNoInstances) {
  Scene scene = sp::test::makeExportScene(1);
  scene.layers[0].instances.clear();
  const Rig rig = Rig::compile(scene, sp::test::cageOnly());
  const Image image = decode(posePlotPng(sampleShot(rig, rig.frames())));
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 460);
}

TEST(ExportPlotCanvas, DrawsAndClips) {
  Canvas c(20, 10, {0, 0, 0});
  c.line(-5, 5, 30, 5, {255, 0, 0}, 1);
  c.disc(0, 0, 3, {0, 255, 0});
  c.text(2, 2, "1", {0, 0, 255});
  EXPECT_EQ(c.pixels()[(5 * 20 + 19) * 3], 255);  // the line reaches the right edge
  EXPECT_EQ(c.pixels()[1], 255);                  // the disc covers the corner
  EXPECT_EQ(Canvas::textWidth("12", 2), 22);
}

namespace {

// One layer, one dimension, one instance called `name`, over 10 frames.
ShotSamples oneInstanceNamed(const std::string& name) {
  ShotSamples s;
  s.frames = s.shot = {1, 10};
  s.transforms.assign(10, Eigen::Affine3d::Identity());
  LayerSamples layer;
  layer.name = "layer";
  layer.dimensionNames = {"speed"};
  layer.instanceNames = {name};
  layer.instanceFrames = {5};
  layer.raw = layer.normalised = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  layer.alphas = Eigen::MatrixXd::Constant(10, 1, 0.5);
  s.layers.push_back(layer);
  return s;
}

}  // namespace

// The legend makes room for long instance names ("left-follow-through @20")
// instead of cutting them, so the charts give up width rather than the names.
TEST(ExportPlot, LongInstanceNamesAreNotCut) {
  // Two names that differ only in their 36th letter: a cut legend draws them alike.
  std::string first(40, 'a'), second(40, 'a');
  second[35] = 'b';
  EXPECT_NE(posePlotPng(oneInstanceNamed(first)), posePlotPng(oneInstanceNamed(second)));
}
