// Tutorial 5: guard a scene's frames in your own test suite.
//
// Write the golden once, with the command line (the same evaluation):
//
//   squashpose limit assets/ball/ball.json --frames 1:24 --samples grid:3 -o ball_golden.csv
//
// Then this GoogleTest fails, naming the frames and samples that moved, when a
// change to the cage, the rig, the scene or squashpose moves the limit surface.
//
//   tutorial_5_regression_test assets/ball/ball.json ball_golden.csv
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "regression/check.h"
#include "regression/comparison_summary.h"

namespace {
std::string scenePath, goldenPath;  // from the command line, after GoogleTest's own flags
}

TEST(BallRegression, FramesOneToTwentyFourMatchTheGolden) {
  namespace reg = squashpose::regression;
  reg::ShotCheck check;
  check.input = scenePath;
  check.frames = squashpose::scene::FrameRange{1, 24};
  check.samples = "grid:3";  // as written; vertices:L, random:K:SEED or a file work too
  check.golden = goldenPath;
  check.tolerance.position = 1e-6;  // of each frame's bounding box: above float rounding
  const reg::Comparison result = reg::checkAgainstGolden(check);
  EXPECT_TRUE(result.passed()) << reg::comparisonSummary(result);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 3) {
    std::cerr << "usage: tutorial_5_regression_test SCENE.json GOLDEN.csv\n";
    return 2;
  }
  scenePath = argv[1];
  goldenPath = argv[2];
  return RUN_ALL_TESTS();
}
