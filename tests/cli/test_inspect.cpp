// `squashpose inspect`: the bundled scenes, and the warnings it exists to give.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_process.h"
#include "scene/scene_io.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;
using test::runSquashpose;
using test::ScratchFolder;

const fs::path kSource = SQUASHPOSE_SOURCE_DIR;

TEST(Inspect, BundledScenesShowEveryLayerAndEnabledInstance) {
  ScratchFolder dir("inspect_examples");
  for (const char* name : {"ball/ball.json", "walk/walk.json", "punch/punch.json"}) {
    SCOPED_TRACE(name);
    const std::string path = (kSource / "assets" / name).string();
    const auto r = runSquashpose({"inspect", path}, dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const scene::Scene scene = scene::loadScene(path);
    for (size_t l = 0; l < scene.layers.size(); ++l) {
      EXPECT_NE(r.out.find("layer " + std::to_string(l) + " \"" + scene.layers[l].name + "\""), std::string::npos);
      for (const auto& i : scene.layers[l].instances) EXPECT_NE(r.out.find(i.name), std::string::npos) << i.name;
    }
    for (const char* part :
         {"pose space:", "scale ", "raw [", "normalised [", "condition estimate of (Phi + lambda I): ", "suggested ",
          "weights: ", ", over the shot ", "comes back", "warnings"})
      EXPECT_NE(r.out.find(part), std::string::npos) << part;
  }
  EXPECT_TRUE(dir.entries().empty());  // inspect writes nothing
}

// A ball dropping along y at constant speed, with instances chosen to trip
// each warning.
std::string droppingBall(const std::string& cage, const std::string& sigma, const std::string& instances) {
  return R"({"squashpose": 1, "cage": ")" + cage + R"(",
    "animation": {"fps": 24, "frames": [1, 48], "transform": {"interpolation": "linear",
       "keys": [{"frame": 1, "translate": [0, 2, 0]}, {"frame": 48, "translate": [0, 0, 0]}]}},
    "layers": [{"name": "drop", "pose": {"features": [{"type": "position", "mask": "y"}],
                                          "normalise": "none"},
                )" +
         sigma + R"( "instances": [)" + instances + "]}]}";
}

TEST(Inspect, CountsDimensionsInTheSingularForOne) {
  ScratchFolder dir("inspect_plural");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  test::writeFileForTest(dir / "one.json", droppingBall(cage, "", R"({"name": "a", "frame": 10, "null": true})"));
  const auto r = runSquashpose({"inspect", "one.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("pose space: 1 dimension, "), std::string::npos) << r.out;
  const auto ball = runSquashpose({"inspect", (kSource / "assets/ball/ball.json").string()}, dir.path());
  ASSERT_EQ(ball.exitCode, 0) << ball.err;
  EXPECT_NE(ball.out.find(" dimensions, "), std::string::npos) << ball.out;
  EXPECT_EQ(ball.out.find(" 1 dimensions"), std::string::npos) << ball.out;
}

TEST(Inspect, WarnsAboutCloseInstancesFarSigmaAndFramesOutsideTheShot) {
  ScratchFolder dir("inspect_warnings");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  test::writeFileForTest(dir / "close.json", droppingBall(cage, R"("sigma": 1, "lambda": 0.01,)",
                                                          R"({"name": "a", "frame": 10, "null": true},
                      {"name": "b", "frame": 11, "null": true},
                      {"name": "c", "frame": 40, "null": true})"));
  auto r = runSquashpose({"inspect", "close.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("instances \"a\" (frame 10) and \"b\" (frame 11) are "), std::string::npos) << r.out;

  test::writeFileForTest(dir / "far.json", droppingBall(cage, R"("sigma": 1000,)",
                                                        R"({"name": "a", "frame": 5, "null": true},
                      {"name": "b", "frame": 40, "null": true})"));
  r = runSquashpose({"inspect", "far.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("is far from the suggested"), std::string::npos) << r.out;

  test::writeFileForTest(dir / "outside.json", droppingBall(cage, "",
                                                            R"({"name": "a", "frame": 5, "null": true},
                      {"name": "late", "frame": 60, "null": true},
                      {"name": "b", "frame": 40, "null": true})"));
  r = runSquashpose({"inspect", "outside.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("instance \"late\" is at frame 60, outside the animation (1..48)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(suggested, none given)"), std::string::npos) << r.out;
}

// Two pairs of instances at the same velocity on two linear segments (their
// poses differ by rounding at most), σ left to the suggestion: refused naming
// both pairs; with λ > 0 accepted, and both pairs are reported.
TEST(Inspect, EveryRoundingLevelPairIsReported) {
  ScratchFolder dir("inspect_rounding");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  auto scene = [&](const std::string& lambda) {
    return R"({"squashpose": 1, "cage": ")" + cage + R"(",
      "animation": {"fps": 24, "frames": [1, 41], "transform": {"interpolation": "linear",
         "keys": [{"frame": 1, "translate": [0, 0, 0]}, {"frame": 21, "translate": [0, 2, 0]},
                  {"frame": 41, "translate": [0, 8, 0]}]}},
      "layers": [{"name": "run", "pose": {"features": [{"type": "velocity", "mask": "y"}]},)" +
           lambda + R"( "instances": [
        {"name": "slow-a", "frame": 4, "null": true}, {"name": "slow-b", "frame": 6, "null": true},
        {"name": "fast-a", "frame": 24, "null": true}, {"name": "fast-b", "frame": 27, "null": true}]}]})";
  };
  test::writeFileForTest(dir / "exact.json", scene(""));
  auto r = runSquashpose({"inspect", "exact.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 2);
  for (const char* pair : {"instances[0] \"slow-a\" (frame 4) and instances[1] \"slow-b\" (frame 6)",
                           "instances[2] \"fast-a\" (frame 24) and instances[3] \"fast-b\" (frame 27)"})
    EXPECT_NE(r.err.find(pair), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  test::writeFileForTest(dir / "regularised.json", scene(R"("lambda": 1e-6,)"));
  r = runSquashpose({"inspect", "regularised.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* pair : {"instances \"slow-a\" (frame 4) and \"slow-b\" (frame 6) are ",
                           "instances \"fast-a\" (frame 24) and \"fast-b\" (frame 27) are "})
    EXPECT_NE(r.out.find(pair), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("sigma: 0 "), std::string::npos) << r.out;
}

// A disabled layer is not compiled, so an instance outside the shot there is
// reported without claiming that compile and bake refuse it; and bake shows
// the same warnings inspect does, naming the layer.
TEST(Inspect, OutOfShotInADisabledLayerAndBakeShowTheSameWarnings) {
  ScratchFolder dir("inspect_disabled_layer");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  std::string text = droppingBall(cage, R"("sigma": 1, "lambda": 0.01,)",
                                  R"({"name": "a", "frame": 10, "null": true},
                                     {"name": "b", "frame": 11, "null": true},
                                     {"name": "c", "frame": 40, "null": true})");
  text.insert(text.rfind(']'), R"(, {"name": "off", "enabled": false,
      "pose": {"features": [{"type": "speed"}]},
      "instances": [{"name": "z", "frame": 99, "null": true}]})");
  test::writeFileForTest(dir / "scene.json", text);
  const auto r = runSquashpose({"inspect", "scene.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("    - instance \"z\" is at frame 99, outside the animation (1..48)\n"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("refuse"), std::string::npos) << r.out;

  const auto baked = runSquashpose({"bake", "scene.json", "-o", "out", "--formats", "csv"}, dir.path());
  ASSERT_EQ(baked.exitCode, 0) << baked.err;
  EXPECT_NE(baked.err.find("squashpose: warning: layers[0] \"drop\": instances \"a\" (frame 10) and "
                           "\"b\" (frame 11) are 0.04255 apart, under 0.1 sigma"),
            std::string::npos)
      << baked.err;
  EXPECT_NE(baked.err.find("squashpose: warning: layers[1] \"off\": instance \"z\" is at frame 99, "
                           "outside the animation (1..48)\n"),
            std::string::npos)
      << baked.err;
}

TEST(Inspect, ReportsTheWeightRangeAndWarnsWhenExactWeightsLeaveZeroOne) {
  ScratchFolder dir("inspect_weights");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  // Two nulls near the top of a drop: beyond the second, the first one's
  // exact weight goes negative (φ to the first fades faster than to the second).
  const std::string instances = R"({"name": "a", "frame": 5, "null": true},
                                   {"name": "b", "frame": 15, "null": true})";
  test::writeFileForTest(dir / "exact.json", droppingBall(cage, R"("sigma": 0.5,)", instances));
  auto r = runSquashpose({"inspect", "exact.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("weights: exact, over the shot -"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("below 0 a sculpt is applied inverted"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("set \"weights\": \"normalised\" (or \"clamped\")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exact weights reach -"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" at frames "), std::string::npos) << "the overshoot names its frames\n" << r.out;

  test::writeFileForTest(dir / "clamped.json", droppingBall(cage, R"("sigma": 0.5, "weights": "clamped",)", instances));
  r = runSquashpose({"inspect", "clamped.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("weights: clamped, over the shot 0 .. 1 (solved -"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("exact weights reach"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warnings: none"), std::string::npos) << r.out;

  test::writeFileForTest(dir / "none.json", droppingBall(cage, "", ""));
  r = runSquashpose({"inspect", "none.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("weights: exact (no enabled instances)"), std::string::npos) << r.out;
}

TEST(Inspect, BadSceneExitsTwoNamingTheJsonPath) {
  ScratchFolder dir("inspect_bad");
  const std::string cage = (kSource / "assets/cages/ball.obj").string();
  test::writeFileForTest(dir / "bad.json",
                         droppingBall(cage, R"("sigma": -1,)", R"({"name": "a", "frame": "5", "null": true})"));
  const auto r = runSquashpose({"inspect", "bad.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err,
            "squashpose: error: bad.json: layers[0].sigma: must be > 0, got -1 (omit it to use the "
            "suggested σ)\n"
            "squashpose: error: bad.json: layers[0].instances[0].frame: expected an integer, got "
            "\"5\"\n");
  EXPECT_TRUE(r.out.empty());
  const auto missing = runSquashpose({"inspect", "nope.json"}, dir.path());
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(missing.err, "squashpose: error: nope.json: scene file not found\n");
}

}  // namespace
}  // namespace squashpose
