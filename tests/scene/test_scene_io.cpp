// Scene files: the bundled examples load, and load → save → load is exact.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>

#include "base/file_io.h"
#include "cage/cage_io.h"
#include "base/error.h"
#include "scene/scene_io.h"
#include "test_scene_io_support.h"

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;
using test::expectSameScene;

const std::string kSource = SQUASHPOSE_SOURCE_DIR;
const std::string kBallCage = kSource + "/assets/cages/ball.obj";

// A fresh folder per test, removed afterwards.
class SceneIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("squashpose_scene_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    fs::create_directories(fs::path(file(name)).parent_path());
    std::ofstream(file(name), std::ios::binary) << text;
  }
  fs::path dir_;
};

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string minimalScene(const std::string& cage, const std::string& extraLayer = "") {
  return R"({"squashpose": 1, "cage": ")" + cage + R"(", "layers": [)" + extraLayer + "]}";
}

TEST(SceneIoExamples, BundledScenesLoadAndRoundTripExactly) {
  for (const char* name : {"ball/ball.json", "walk/walk.json", "punch/punch.json"}) {
    SCOPED_TRACE(name);
    const std::string path = kSource + "/assets/" + name;
    const Scene scene = loadScene(path);
    EXPECT_FALSE(scene.layers.empty());
    const std::string text = sceneToJson(scene);
    const Scene again = parseScene(text, path);
    expectSameScene(scene, again);
    EXPECT_EQ(sceneToJson(again), text);  // save → load → save: the same bytes
  }
}

TEST(SceneIoExamples, ExampleContentsAsWritten) {
  const Scene ball = loadScene(kSource + "/assets/ball/ball.json");
  EXPECT_EQ(ball.animation.range.first, 1);
  EXPECT_EQ(ball.animation.range.last, 96);
  ASSERT_GE(ball.layers.size(), 1u);
  const Layer& squash = ball.layers[0];
  EXPECT_EQ(squash.name, "squash-stretch");
  EXPECT_EQ(squash.poseSpace.features.size(), 3u);
  EXPECT_EQ(squash.poseSpace.features[0].mask, (std::array<bool, 3>{false, true, false}));
  for (const PoseInstance& i : squash.instances)
    if (i.kind == InstanceShape::Sculpt) {
      EXPECT_EQ(i.shape.rows(), ball.cage.vertexCount());
    }

  const Scene walk = loadScene(kSource + "/assets/walk/walk.json");
  EXPECT_EQ(static_cast<int>(walk.animation.perVertex.positions.size()),
            walk.animation.range.last - walk.animation.perVertex.firstFrame + 1);
}

TEST_F(SceneIoTest, DefaultsAndKeyOrderOfTheWriter) {
  const Scene s = parseScene(minimalScene(kBallCage), file("s.json"));
  EXPECT_EQ(s.animation.fps, 24);
  EXPECT_EQ(s.output.level, 2);
  EXPECT_TRUE(s.output.limit);
  EXPECT_FALSE(s.schemeOverride.has_value());
  const std::string text = sceneToJson(s);
  EXPECT_EQ(text,
            "{\n"
            "  \"squashpose\": 1,\n"
            "  \"cage\": \"" +
                kBallCage +
                "\",\n"
                "  \"animation\": {\"fps\": 24, \"frames\": [1, 1]},\n"
                "  \"layers\": [],\n"
                "  \"output\": {\"level\": 2, \"limit\": true, \"formats\": [\"glb\", \"csv\", \"png\"]}\n"
                "}\n");
}

// A file that does not name an interpolation keeps meaning Catmull-Rom; a
// scene built in code (a new scene) is monotone and is saved saying so.
TEST_F(SceneIoTest, InterpolationDefaultsKeepOldFilesAndMakeNewScenesMonotone) {
  const Scene old = parseScene(R"({"squashpose": 1, "cage": ")" + kBallCage + R"(",
      "animation": {"transform": {"keys": [{"frame": 1}]}, "channels": {"c": {"keys": [[1, 0]]}}},
      "layers": []})",
                               file("old.json"));
  EXPECT_EQ(old.animation.transform.interpolation, Interpolation::CatmullRom);
  EXPECT_EQ(old.animation.channels.at("c").interpolation, Interpolation::CatmullRom);
  EXPECT_NE(sceneToJson(old).find("\"transform\": {\n      \"interpolation\": \"catmull-rom\""), std::string::npos);

  Scene fresh = parseScene(minimalScene(kBallCage), file("new.json"));
  fresh.animation.transform = TransformTrack{};
  fresh.animation.transform.keys.push_back({});
  fresh.animation.channels["c"] = ScalarCurve{};
  fresh.animation.channels["c"].keys.push_back({1, 0, std::nullopt, std::nullopt});
  EXPECT_EQ(fresh.animation.transform.interpolation, Interpolation::Monotone);
  const std::string text = sceneToJson(fresh);
  EXPECT_NE(text.find("\"transform\": {\n      \"interpolation\": \"monotone\""), std::string::npos) << text;
  const Scene again = parseScene(text, file("new.json"));
  EXPECT_EQ(again.animation.transform.interpolation, Interpolation::Monotone);
  EXPECT_EQ(again.animation.channels.at("c").interpolation, Interpolation::Monotone);
}

TEST_F(SceneIoTest, EveryOptionRoundTrips) {
  fs::copy_file(kBallCage, file("cage.obj"));
  const cage::Cage c = cage::loadCage(file("cage.obj"));
  std::string deltas;
  for (int i = 0; i < 4 * 3 * 2; ++i) deltas += std::string(i ? ", " : "") + "[0.1, -0.25, 1e-07]";
  const std::string text = R"({
    "squashpose": 1, "cage": "cage.obj", "scheme": "bilinear",
    "animation": {"fps": 30, "frames": [3, 40],
      "transform": {"interpolation": "step", "keys": [
        {"frame": 1, "translate": [0, 2, 0], "rotate": [10, 20.5, 0], "scale": [1, 2, 1]},
        {"frame": 9.5, "translate": [0, 0.5, 0], "quaternion": [0.5, 0.5, 0.5, 0.5]}]},
      "channels": {
        "exhale": {"interpolation": "bezier",
                   "keys": [[1, 0.0], {"frame": 20, "value": 1.0, "in": 0.5, "out": -0.125}]},
        "wave": {"keys": [[1, 3]]}}},
    "layers": [
      {"name": "a", "enabled": false,
       "pose": {"tracker": {"vertex": 12},
                "features": [{"type": "position", "mask": "zx"}, {"type": "velocity"},
                             {"type": "acceleration", "mask": "y"}, {"type": "speed"},
                             {"type": "direction", "mask": "xy"},
                             {"type": "channel", "name": "exhale"}],
                "normalise": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
       "sigma": 0.75, "lambda": 1e-6, "weights": "clamped",
       "instances": [{"name": "n", "frame": 1, "null": true, "enabled": false}]},
      {"name": "b", "pose": {"tracker": {"centroid": [1, 2, 3]}, "features": [{"type": "speed"}],
                             "normalise": "none"},
       "weights": "normalised",
       "carrier": {"lattice": {"points": [4, 3, 2], "padding": 0.25}},
       "instances": [{"name": "d", "frame": 7, "deltas": [)" +
                           deltas + R"(]}]}],
    "output": {"level": 3, "viewportLevel": 1, "limit": false, "formats": ["obj"], "name": "shot"}})";
  const Scene s = parseScene(text, file("s.json"));
  EXPECT_EQ(s.cage.scheme, cage::Scheme::Bilinear);
  EXPECT_EQ(s.layers[0].poseSpace.features[0].mask, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(s.layers[1].instances[0].shape.rows(), 24);
  EXPECT_EQ(s.layers[1].instances[0].shape(3, 2), 1e-07);
  EXPECT_EQ(s.animation.channels.at("exhale").keys[1].outSlope, -0.125);
  EXPECT_EQ(s.output.level, 3);
  EXPECT_EQ(s.output.viewportLevel, 1);
  EXPECT_EQ(s.layers[0].weights, WeightMode::Clamped);
  EXPECT_EQ(s.layers[1].weights, WeightMode::Normalised);
  const std::string saved = sceneToJson(s);
  EXPECT_NE(saved.find("\"level\": 3, \"viewportLevel\": 1,"), std::string::npos) << saved;
  const Scene again = parseScene(saved, file("s.json"));
  expectSameScene(s, again);
  EXPECT_EQ(sceneToJson(again), saved);
}

TEST_F(SceneIoTest, SaveIsAtomicAndKeepsSculptFilesUnlessEdited) {
  fs::copy_file(kBallCage, file("ball.obj"));
  cage::Cage c = cage::loadCage(file("ball.obj"));
  cage::Cage sculpt = c;
  sculpt.restPositions *= 1.5;
  cage::saveObj(sculpt, file("big.obj"));
  write("s.json", minimalScene("ball.obj", R"({"name": "L", "pose": {"features": [{"type": "speed"}]},
      "instances": [{"name": "big", "frame": 1, "sculpt": "big.obj"}]})"));
  Scene s = loadScene(file("s.json"));
  const std::string before = readWholeFile(file("big.obj"));
  const auto stamp = fs::last_write_time(file("big.obj"));

  saveScene(s, file("s.json"));
  EXPECT_EQ(readWholeFile(file("big.obj")), before);
  EXPECT_EQ(fs::last_write_time(file("big.obj")), stamp);  // unchanged shape: file untouched
  const std::string saved = readWholeFile(file("s.json"));
  expectSameScene(s, loadScene(file("s.json")));

  s.layers[0].instances[0].shape(0, 1) += 0.5;  // an edit in memory
  saveScene(s, file("s.json"));
  EXPECT_NE(readWholeFile(file("big.obj")), before);
  EXPECT_EQ(readWholeFile(file("s.json")), saved);  // the scene still says "big.obj"
  const Scene reloaded = loadScene(file("s.json"));
  expectSameScene(s, reloaded);
  // The rewritten sculpt keeps the cage's faces, so any modeller opens it.
  EXPECT_EQ(cage::loadCage(file("big.obj")).faceVertexIndices, c.faceVertexIndices);
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(SceneIoTest, NewSculptWithoutFileIsWrittenBesideTheScene) {
  fs::copy_file(kBallCage, file("ball.obj"));
  write("shot.json", minimalScene("ball.obj", R"({"name": "squash stretch",
      "pose": {"features": [{"type": "speed"}]}, "instances": []})"));
  Scene s = loadScene(file("shot.json"));
  PoseInstance inst;
  inst.name = "new/one";
  inst.frame = 4;
  inst.kind = InstanceShape::Sculpt;
  inst.shape = s.cage.restPositions;
  inst.shape(5, 0) = 9.0;
  s.layers[0].instances.push_back(inst);
  EXPECT_EQ(defaultSculptFile(s, 0, 0), "shot.squash_stretch.new_one.obj");
  saveScene(s, file("shot.json"));
  ASSERT_TRUE(fs::exists(file("shot.squash_stretch.new_one.obj")));
  const Scene reloaded = loadScene(file("shot.json"));
  EXPECT_EQ(reloaded.layers[0].instances[0].sculptFile, "shot.squash_stretch.new_one.obj");
  expectSameScene(s, reloaded, /*samePaths=*/false);
  const std::string once = readWholeFile(file("shot.json"));
  saveScene(reloaded, file("shot.json"));
  EXPECT_EQ(readWholeFile(file("shot.json")), once);
}

TEST_F(SceneIoTest, LatticeSculptIsBarePoints) {
  fs::copy_file(kBallCage, file("ball.obj"));
  std::string points = "# lattice\n";
  for (int i = 0; i < 8; ++i) points += "v " + std::to_string(i) + " 0.5 -1\n";
  write("lat.obj", points);
  write("s.json", minimalScene("ball.obj", R"({"name": "L", "pose": {"features": [{"type": "speed"}]},
      "carrier": {"lattice": {"points": [2, 2, 2], "basis": "bernstein"}},
      "instances": [{"name": "l", "frame": 1, "sculpt": "lat.obj"}]})"));
  Scene s = loadScene(file("s.json"));
  ASSERT_EQ(s.layers[0].instances[0].shape.rows(), 8);
  EXPECT_EQ(s.layers[0].instances[0].shape(7, 0), 7.0);
  s.layers[0].instances[0].shape(7, 0) = 0.1;
  saveScene(s, file("s.json"));
  EXPECT_EQ(readWholeFile(file("lat.obj")).find("\nf "), std::string::npos);
  expectSameScene(s, loadScene(file("s.json")));
}

TEST_F(SceneIoTest, SaveAsIntoAnotherFolderRebasesRelativePaths) {
  fs::create_directories(file("a"));
  fs::copy_file(kBallCage, file("a/ball.obj"));
  write("a/s.json", minimalScene("ball.obj"));
  const Scene s = loadScene(file("a/s.json"));
  saveScene(s, file("b/deeper/s.json"));
  const Scene moved = loadScene(file("b/deeper/s.json"));
  EXPECT_EQ(moved.cagePath, "../../a/ball.obj");
  expectSameScene(s, moved, /*samePaths=*/false);
}

TEST_F(SceneIoTest, SyntaxErrorsGiveLineAndColumn) {
  const std::string text = "{\n  \"squashpose\": 1,\n  \"cage\": \"x.obj\"\n  \"layers\": []\n}\n";
  const std::string message = messageOf([&] { parseScene(text, "bad.json"); });
  // The position is where the parser gave up: just past the unexpected token.
  EXPECT_EQ(message.rfind("bad.json:4:10: JSON syntax error while parsing object - unexpected string literal", 0), 0u)
      << message;
}

TEST_F(SceneIoTest, ReportsEveryProblemOnItsOwnLine) {
  const std::string text = R"({"squashpose": 1, "cage": ")" + kBallCage + R"(",
    "animation": {"fps": 0, "frame": [1, 2]},
    "output": {"level": 9}})";
  const std::string message = messageOf([&] { parseScene(text, "s.json"); });
  EXPECT_NE(message.find("s.json: animation.fps: must be > 0, got 0"), std::string::npos) << message;
  EXPECT_NE(message.find("s.json: animation.frame: unknown key (did you mean \"frames\"?)"), std::string::npos)
      << message;
  EXPECT_NE(message.find("s.json: output.level: expected 0..6, got 9"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 2) << message;
}

TEST_F(SceneIoTest, MissingSceneFileNamesIt) {
  EXPECT_EQ(messageOf([&] { loadScene(file("nope.json")); }), file("nope.json") + ": scene file not found");
}

TEST_F(SceneIoTest, DuplicateKeysAreRefused) {
  const std::string text = R"({"squashpose": 1, "cage": "c.obj",
    "layers": [{"name": "a", "sigma": 1, "sigma": 2}]})";
  EXPECT_EQ(messageOf([&] { parseScene(text, "s.json"); }),
            "s.json: layers[0].sigma: duplicate key (a JSON object may give each key once)");
}

}  // namespace
}  // namespace squashpose::scene
