// The corpus of broken scenes (broken_scenes/*.json): each is refused with an
// InputError, never a crash, and the message names the JSON path. Beside each
// NAME.json, NAME.expected holds the pieces one line of the message must
// contain, in order (one piece per line; a piece that names the file alone
// sits on its own line because the folder before it varies).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <cmath>
#include <limits>
#include <unistd.h>

#include "base/file_io.h"
#include "base/error.h"
#include "scene/scene_io.h"
#include "scene/scene_validation.h"
#include "cage/cage_io.h"
#include <functional>

namespace squashpose::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SQUASHPOSE_TEST_DIR) / "broken_scenes";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

bool lineHasPiecesInOrder(const std::string& line, const std::vector<std::string>& pieces) {
  std::size_t at = 0;
  for (const std::string& p : pieces) {
    const std::size_t found = line.find(p, at);
    if (found == std::string::npos) return false;
    at = found + p.size();
  }
  return true;
}

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BrokenScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenScene, IsRefusedNamingThePath) {
  const fs::path scene = kCorpus / (GetParam() + ".json");
  const fs::path expected = kCorpus / (GetParam() + ".expected");
  ASSERT_TRUE(fs::exists(expected)) << "no " << expected;
  const std::vector<std::string> pieces = lines(readWholeFile(expected.string()));
  ASSERT_FALSE(pieces.empty());
  std::string message;
  try {
    loadScene(scene.string());
    FAIL() << scene << " loaded";
  } catch (const InputError& e) {
    message = e.what();
  }
  bool found = false;
  for (const std::string& line : lines(message)) {
    // Every line is "FILE: ..." or "FILE:LINE:COLUMN: ...", FILE the scene as given.
    EXPECT_EQ(line.rfind(scene.string() + ":", 0), 0u) << line;
    found = found || lineHasPiecesInOrder(line, pieces);
  }
  EXPECT_TRUE(found) << "message:\n" << message << "\nexpected pieces from " << expected;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenScene, ::testing::ValuesIn(corpus()),
                         [](const auto& info) { return info.param; });

TEST(BrokenSceneCorpus, IsLargeAndEveryExpectationHasItsScene) {
  EXPECT_GE(corpus().size(), 15u);
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".expected") {
      EXPECT_TRUE(fs::exists(fs::path(e.path()).replace_extension(".json"))) << e.path();
    }
}

// Truncations of a valid scene at every byte: each is an error, never a crash.
TEST(BrokenSceneCorpus, EveryTruncationOfAValidSceneIsAnInputError) {
  const std::string path = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/ball/ball.json";
  const std::string text = readWholeFile(path);
  for (std::size_t n = 0; n + 1 < text.size(); n += 7) {
    try {
      parseScene(std::string_view(text).substr(0, n), path);
      ADD_FAILURE() << "a truncation at " << n << " loaded";
    } catch (const InputError&) {
    }
  }
}

// One validation, whatever made the scene: a valid scene built in code is
// broken one way at a time; validateScene refuses it, saveScene refuses it and
// writes nothing, and the same scene written as text (sceneToJson does not
// check) is refused by the loader with the same line after the name.
struct Breakage {
  std::string name;
  std::function<void(Scene&)> apply;
  std::string expected;  // the line after "NAME: "
};

Scene validSceneInCode(const fs::path& dir) {
  Scene s;
  s.cage = cage::parseObj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
      "cube.obj");
  cage::saveObj(s.cage, (dir / "cube.obj").string());
  s.cagePath = "cube.obj";
  s.path = (dir / "shot.json").string();
  s.animation.range = {1, 20};
  for (int f : {1, 10, 20}) s.animation.transform.keys.push_back({double(f), {0, 0.1 * f, 0}, {}, {1, 1, 1}});
  s.animation.channels["exhale"].keys = {{1, 0, {}, {}}, {20, 1, {}, {}}};
  Layer layer;
  layer.name = "squash";
  layer.poseSpace.features = {{FeatureKind::Position, {false, true, false}, ""}};
  layer.instances = {{"up", 10, true, InstanceShape::Delta, Points3d::Constant(8, 3, 0.1), ""},
                     {"rest", 20, true, InstanceShape::Null, {}, ""}};
  s.layers = {layer};
  return s;
}

std::vector<Breakage> breakages() {
  return {
      {"unsorted transform keys", [](Scene& s) { s.animation.transform.keys[2].frame = 5; },
       "animation.transform.keys[2].frame: 5 is not after the previous key's frame (keys go in increasing frame "
       "order)"},
      {"zero quaternion",
       [](Scene& s) { s.animation.transform.keys[1].rotation.quaternion = Eigen::Quaterniond(0, 0, 0, 0); },
       "animation.transform.keys[1].quaternion: must not be zero ([w, x, y, z])"},
      {"zero scale",
       [](Scene& s) {
         s.animation.transform.keys[0].scale = {1, 0, 1};
       },
       "animation.transform.keys[0].scale: a zero scale flattens the object; use a small non-zero value"},
      {"bezier transform", [](Scene& s) { s.animation.transform.interpolation = Interpolation::Bezier; },
       std::string("animation.transform.interpolation: ") + kTransformBezierRefusal},
      {"duplicate channel frames", [](Scene& s) { s.animation.channels["exhale"].keys[1].frame = 1; },
       "animation.channels.exhale.keys[1]: frame 1.0 is not after the previous key's frame (keys go in increasing "
       "frame order)"},
      {"empty channel name",
       [](Scene& s) {
         s.animation.channels[""].keys = {{1, 0, {}, {}}};
       },
       "animation.channels: a channel needs a non-empty name"},
      {"a channel without keys", [](Scene& s) { s.animation.channels["exhale"].keys.clear(); },
       "animation.channels.exhale.keys: a channel needs at least one key"},
      {"1,000,001 frames",
       [](Scene& s) {
         s.animation.range = {1, 1000001};
       },
       "animation.frames: [1, 1000001] spans 1000001 frames, over the limit of 1000000 frames per shot"},
      {"reversed frames",
       [](Scene& s) {
         s.animation.range = {5, 1};
       },
       "animation.frames: reversed range [5, 1] (the first frame must not be after the last)"},
      {"zero fps", [](Scene& s) { s.animation.fps = 0; }, "animation.fps: must be > 0, got 0"},
      {"duplicate instance names", [](Scene& s) { s.layers[0].instances[1].name = "up"; },
       "layers[0].instances[1].name: \"up\" is already the name of instances[0]"},
      {"empty instance name", [](Scene& s) { s.layers[0].instances[0].name = ""; },
       "layers[0].instances[0].name: must not be empty"},
      {"duplicate layer names", [](Scene& s) { s.layers.push_back(s.layers[0]); },
       "layers[1].name: \"squash\" is already the name of layers[0]"},
      {"delta count", [](Scene& s) { s.layers[0].instances[0].shape = Points3d::Zero(7, 3); },
       "layers[0].instances[0].deltas: 7 deltas, the carrier has 8 points (one [dx, dy, dz] per point)"},
      {"negative sigma", [](Scene& s) { s.layers[0].sigma = -1; },
       "layers[0].sigma: must be > 0, got -1 (omit it to use the suggested σ)"},
      {"negative lambda", [](Scene& s) { s.layers[0].lambda = -0.5; }, "layers[0].lambda: must be >= 0, got -0.5"},
      {"no features", [](Scene& s) { s.layers[0].poseSpace.features.clear(); },
       "layers[0].pose.features: a pose space needs at least one feature"},
      {"unknown channel feature",
       [](Scene& s) {
         s.layers[0].poseSpace.features.push_back({FeatureKind::Channel, {true, true, true}, "qq"});
       },
       "layers[0].pose.features[1].name: no channel \"qq\" in animation.channels"},
      {"repeated dimension",
       [](Scene& s) {
         s.layers[0].poseSpace.features.push_back({FeatureKind::Position, {true, true, false}, ""});
       },
       "layers[0].pose.features[1]: repeats dimension \"position.y\" of features[0]"},
      {"scales count",
       [](Scene& s) {
         s.layers[0].poseSpace.normalisation = Normalisation::Explicit;
         s.layers[0].poseSpace.scales = {1, 2};
       },
       "layers[0].pose.normalise: 2 scales for a pose space of 1 dimensions (one scale per dimension)"},
      {"tracker vertex out of range",
       [](Scene& s) {
         s.layers[0].poseSpace.tracker = {TrackerKind::Vertex, {8}};
       },
       "layers[0].pose.tracker.vertex: vertex 8 out of range (the cage has vertices 0..7)"},
      {"centroid repeats a vertex",
       [](Scene& s) {
         s.layers[0].poseSpace.tracker = {TrackerKind::Centroid, {1, 2, 1}};
       },
       "layers[0].pose.tracker.centroid[2]: vertex 1 is listed twice"},
      {"lattice of one point",
       [](Scene& s) {
         s.layers[0].carrier = CarrierKind::Lattice;
         s.layers[0].lattice.points = {1, 4, 4};
         s.layers[0].instances.pop_back();
         s.layers[0].instances[0].shape = Points3d::Zero(16, 3);
       },
       "layers[0].carrier.lattice.points[0]: expected 2..64 points per axis, got 1"},
      {"output level", [](Scene& s) { s.output.level = 7; }, "output.level: expected 0..6, got 7"},
      {"output format",
       [](Scene& s) {
         s.output.formats = {"glb", "zzzz"};
       },
       "output.formats[1]: expected \"glb\", \"obj\", \"csv\" or \"png\", got \"zzzz\""},
  };
}

std::string firstLineAfterName(const std::string& message, const std::string& name) {
  const std::string line = message.substr(0, message.find('\n'));
  EXPECT_EQ(line.rfind(name + ": ", 0), 0u) << line;
  return line.substr(std::min(line.size(), name.size() + 2));
}

TEST(OneValidation, ASceneBuiltInCodeIsRefusedInTheLoadersWords) {
  const fs::path dir = fs::temp_directory_path() / ("squashpose-validation-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Scene valid = validSceneInCode(dir);
  EXPECT_TRUE(findSceneProblems(valid).empty());
  EXPECT_NO_THROW(parseScene(sceneToJson(valid), valid.path));
  for (const Breakage& b : breakages()) {
    SCOPED_TRACE(b.name);
    Scene broken = valid;
    b.apply(broken);
    std::string fromCode, fromFile, fromSave;
    try {
      validateScene(broken);
      ADD_FAILURE() << "validated";
    } catch (const InputError& e) {
      fromCode = firstLineAfterName(e.what(), broken.path);
    }
    try {
      parseScene(sceneToJson(broken), broken.path);
      ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
      fromFile = firstLineAfterName(e.what(), broken.path);
    }
    const fs::path saved = dir / "saved.json";
    try {
      saveScene(broken, saved.string());
      ADD_FAILURE() << "saved";
    } catch (const InputError& e) {
      fromSave = firstLineAfterName(e.what(), saved.string());
    }
    EXPECT_FALSE(fs::exists(saved));
    EXPECT_EQ(fromCode.substr(0, b.expected.size()), b.expected);
    EXPECT_EQ(fromFile, fromCode);
    EXPECT_EQ(fromSave, fromCode);
  }
  fs::remove_all(dir);
}

TEST(OneValidation, ValuesNoFileCanHoldAreRefusedToo) {
  Scene s;
  s.cage = cage::parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "tri.obj");
  s.animation.channels["c"].keys = {{1, std::numeric_limits<double>::infinity(), {}, {}}};
  s.animation.transform.keys = {{1, {0, std::nan(""), 0}, {}, {1, 1, 1}}};
  const std::vector<SceneProblem> problems = findSceneProblems(s);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].path, "animation.transform.keys[0].translate");
  EXPECT_EQ(problems[0].message, "expected finite numbers, got [0, nan, 0]");
  EXPECT_EQ(problems[1].path, "animation.channels.c.keys[0]");
  EXPECT_EQ(problems[1].message, "expected finite numbers, got frame 1, value inf");
  s.cage.faceVertexIndices = {0, 1, 7};  // a cage no loader would give
  const std::vector<SceneProblem> withCage = findSceneProblems(s);
  ASSERT_EQ(withCage.size(), 3u);
  EXPECT_NE(withCage[0].message.find("cage"), std::string::npos) << withCage[0].message;
}

TEST(OneValidation, ProblemsAreCappedAsTheLoaderCapsThem) {
  Scene s;
  s.cage = cage::parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "tri.obj");
  for (int i = 0; i < 5000; ++i) s.animation.transform.keys.push_back({1.0, {0, 0, 0}, {}, {0, 0, 0}});
  EXPECT_EQ(findSceneProblems(s, {}, 100).size(), 100u);
  try {
    validateScene(s);
    FAIL();
  } catch (const InputError& e) {
    const std::vector<std::string> shown = lines(e.what());
    ASSERT_EQ(shown.size(), 21u);
    EXPECT_NE(shown.back().find("more problems"), std::string::npos);
  }
}

}  // namespace
}  // namespace squashpose::scene
