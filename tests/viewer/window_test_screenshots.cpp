// The viewer's --screenshot on every example scene, checked on the image: not
// blank, the object where the camera frames it, the ball squashed at contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>
#include <fstream>

#include "window_support.h"

namespace fs = std::filesystem;

namespace {

const std::string kViewer = SQUASHPOSE_VIEWER_EXE;
const std::string kSource = SQUASHPOSE_SOURCE_DIR;

fs::path tempDir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("squashpose-shots-" + tag + "-" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

window::Image shoot(const std::string& scene, const std::string& extra, const std::string& tag, int* status = nullptr) {
  const fs::path out = tempDir(tag) / (tag + ".png");
  fs::remove(out);
  const int rc = window::run("'" + kViewer + "' '" + scene + "' --screenshot '" + out.string() + "' " + extra +
                             " > /dev/null 2> '" + out.string() + ".log'");
  if (status) *status = rc;
  window::Image im;
  EXPECT_TRUE(window::readPng(out.string(), im)) << "no image; viewer exit " << rc;
  return im;
}

// The object fills a fair part of the view and sits near its centre.
void expectFramed(const window::Image& im, const std::string& what) {
  ASSERT_GT(im.width, 0) << what;
  EXPECT_GT(window::luminanceSpread(im), 8.0) << what << ": blank image";
  const window::SurfaceStats s = window::surfaceStats(im);
  const double fraction = static_cast<double>(s.count) / (static_cast<double>(im.width) * im.height);
  EXPECT_GT(fraction, 0.02) << what << ": hardly any surface visible";
  EXPECT_NEAR(s.cx, im.width / 2.0, im.width * 0.12) << what;
  EXPECT_NEAR(s.cy, im.height / 2.0, im.height * 0.12) << what;
  // Framed, not cropped: the surface stays off the image border.
  EXPECT_GT(s.minX, 0) << what;
  EXPECT_LT(s.maxX, im.width - 1) << what;
  EXPECT_GT(s.minY, 0) << what;
  EXPECT_LT(s.maxY, im.height - 1) << what;
}

}  // namespace

TEST(ViewerWindow, BallIsFramedAndSquashedAtContact) {
  const std::string scene = kSource + "/assets/ball/ball.json";
  const window::Image contact = shoot(scene, "--frame 15 --no-ui --size 640x480", "ball-contact");
  expectFramed(contact, "ball at contact");
  const window::SurfaceStats s = window::surfaceStats(contact);
  EXPECT_GT(s.width(), 1.2 * s.height()) << "the ball should be wider than tall at contact: " << s.width() << "x"
                                         << s.height();

  // High in the air, before the stretch: round.
  const window::Image top = shoot(scene, "--frame 1 --no-ui --size 640x480", "ball-top");
  expectFramed(top, "ball at the top");
  const window::SurfaceStats t = window::surfaceStats(top);
  EXPECT_NEAR(static_cast<double>(t.width()) / t.height(), 1.0, 0.15) << t.width() << "x" << t.height();
}

TEST(ViewerWindow, WalkIsFramed) {
  expectFramed(shoot(kSource + "/assets/walk/walk.json", "--frame 12 --no-ui --size 640x480", "walk"), "walk");
}

TEST(ViewerWindow, PunchIsFramedWithGhosts) {
  expectFramed(shoot(kSource + "/assets/punch/punch.json", "--frame 30 --no-ui --size 640x480 --ghosts", "punch"),
               "punch");
}

TEST(ViewerWindow, MinimalSceneOnTheAssetCage) {
  // A scene written here, on the asset cage, so this test does not depend on the example shots.
  const fs::path dir = tempDir("minimal");
  fs::copy_file(kSource + "/assets/cages/ball.obj", dir / "ball.obj", fs::copy_options::overwrite_existing);
  std::ofstream(dir / "still.json") << R"({"squashpose": 1, "cage": "ball.obj",
    "animation": {"fps": 24, "frames": [1, 10]},
    "layers": [{"name": "l", "pose": {"features": [{"type": "position"}]}, "instances": []}]})";
  expectFramed(shoot((dir / "still.json").string(), "--no-ui --size 500x400", "minimal"), "minimal scene");
}

TEST(ViewerWindow, FullWindowWithPanelsAndSideBySide) {
  const window::Image im = shoot(kSource + "/assets/ball/ball.json", "--frame 15 --side-by-side --size 1280x800", "ui");
  ASSERT_EQ(im.width, 1280);
  ASSERT_EQ(im.height, 800);
  EXPECT_GT(window::luminanceSpread(im), 8.0);
  // Both halves of the viewport (right of the sidebar, above the plot) show the ball.
  long left = 0, right = 0;
  for (int y = 30; y < 540; ++y)
    for (int x = 380; x < 1280; ++x)
      if (window::isSurface(im.at(x, y))) (x < 830 ? left : right)++;
  EXPECT_GT(left, 2000);
  EXPECT_GT(right, 2000);
}

TEST(ViewerWindow, BrokenSceneShowsTheErrorInTheWindow) {
  const fs::path dir = tempDir("broken");
  std::ofstream(dir / "broken.json") << "{\"squashpose\": 1, \"cage\": ";
  int status = 0;
  const window::Image im = shoot((dir / "broken.json").string(), "--size 800x600", "broken", &status);
  EXPECT_EQ(status, 2);  // the capture is made, and says the scene failed
  EXPECT_GT(window::luminanceSpread(im), 3.0);
  // The message is drawn in red in the viewport.
  long red = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const unsigned char* p = im.at(x, y);
      if (p[0] > 200 && p[1] < 150 && p[2] < 150) ++red;
    }
  EXPECT_GT(red, 30);
}

// The pose plot and the timeline under it share one x scale: the current
// frame's cursor (blue) is at the same column in both.
TEST(ViewerWindow, PlotAndTimelineShareTheFrameAxis) {
  for (const int frame : {1, 31, 96}) {
    const window::Image im =
        shoot(kSource + "/assets/ball/ball.json", "--frame " + std::to_string(frame) + " --size 1280x800",
              "axis-" + std::to_string(frame));
    ASSERT_EQ(im.height, 800);
    // The bottom panel is 250 pixels: the plot, then the timeline's row under it.
    // The cursor is a vertical bar: the column with the most cursor-blue pixels.
    auto cursorColumn = [&](int y0, int y1) {
      std::vector<int> count(static_cast<std::size_t>(im.width), 0);
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < im.width; ++x) {
          const unsigned char* p = im.at(x, y);
          if (std::abs(p[0] - 90) < 25 && std::abs(p[1] - 160) < 25 && p[2] > 230) ++count[static_cast<std::size_t>(x)];
        }
      const auto best = std::max_element(count.begin(), count.end());
      return *best > (y1 - y0) / 2 ? static_cast<double>(best - count.begin()) : -1.0;
    };
    const double plot = cursorColumn(800 - 250 + 10, 800 - 70), timeline = cursorColumn(800 - 56, 800 - 30);
    ASSERT_GT(plot, 0) << "frame " << frame << ": no plot cursor";
    ASSERT_GT(timeline, 0) << "frame " << frame << ": no timeline cursor";
    EXPECT_NEAR(plot, timeline, 1.5) << "frame " << frame;
  }
}

// Options are refused before a window opens, with the flag's own message and
// exit code 2; numbers go through the project's one grammar, so a value that
// does not fit an int, a float where an integer is meant or trailing text is
// refused, never truncated.
TEST(ViewerWindow, BadArgumentsExitTwoNamingTheFlag) {
  const std::pair<const char*, const char*> cases[] = {{"--frame 99999999999", "--frame needs an integer"},
                                                       {"--frame 1e3", "--frame needs an integer"},
                                                       {"--frame 12x", "--frame needs an integer"},
                                                       {"--size 1280x800x2", "--size needs WxH"},
                                                       {"--size 1280x", "--size needs WxH"},
                                                       {"--size 0x800", "--size needs WxH"},
                                                       {"--size +1280x+800junk", "--size needs WxH"},
                                                       {"--level 6", "--level needs 0..5"},
                                                       {"--samples -1", "--samples needs 0..16"},
                                                       {"--levle 2", "unknown option --levle"}};
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const std::string command = "'" + kViewer + "' " + args;
    EXPECT_EQ(window::run(command + " > /dev/null 2>&1"), 2);
    EXPECT_NE(window::capture(command + " 2>&1").find(message), std::string::npos);
  }
}
