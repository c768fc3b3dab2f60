// `squashpose init CAGE`: a starter scene that the rest of the tool accepts as
// it stands, for every bundled cage and every loadable OpenSubdiv regression
// shape; never overwriting a file unless told to; bad input leaves nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bake/test_export_scene.h"
#include "cli_process.h"
#include "scene/scene_io.h"
#include "support/blender_curves.h"
#include "support/regression_shapes.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;
using test::runSquashpose;
using test::ScratchFolder;

const fs::path kSource = SQUASHPOSE_SOURCE_DIR;

// init, then inspect and a bake of the pose CSV and one level-1 OBJ frame:
// the scene must be usable without any edit.
void expectUsableStarter(const fs::path& cage, const ScratchFolder& dir, bool bake) {
  const auto init = runSquashpose({"init", cage.string(), "-o", "shot.json"}, dir.path());
  ASSERT_EQ(init.exitCode, 0) << init.err;
  ASSERT_TRUE(fs::exists(dir / "shot.json"));
  const auto inspect = runSquashpose({"inspect", "shot.json"}, dir.path());
  EXPECT_EQ(inspect.exitCode, 0) << inspect.err;
  if (bake) {
    const auto baked = runSquashpose(
        {"bake", "shot.json", "-o", "out", "--formats", "csv,obj", "--frames", "1:1", "--level", "1"}, dir.path());
    EXPECT_EQ(baked.exitCode, 0) << baked.err;
    EXPECT_TRUE(fs::exists(dir / "out" / "shot.squash-stretch.csv"));
  }
}

TEST(Init, EveryBundledCageGivesASceneInspectAndBakeAccept) {
  for (const char* name : {"ball.obj", "creased_box.obj", "open_cage.obj", "tri_cage.obj"}) {
    SCOPED_TRACE(name);
    ScratchFolder dir("init_assets");
    expectUsableStarter(kSource / "assets" / "cages" / name, dir, true);
  }
}

TEST(Init, EveryLoadableRegressionShapeGivesAnAcceptedScene) {
  int tried = 0, refused = 0;
  for (const test::RegressionShape& shape : test::regressionShapes()) {
    if (!shape.loadable) continue;
    SCOPED_TRACE(shape.name);
    ScratchFolder dir("init_shapes");
    // Baking every shape is the refiner's suite's job; a few kinds here.
    const bool bake = shape.name == "catmark_cube_creases2" || shape.name == "loop_cube" ||
                      shape.name == "bilinear_nonquads0" || shape.name == "catmark_hole_test1";
    // A cage the bake could not refine at the starter's level (2, limit) is
    // refused by init as refine refuses it, with the same error.
    const auto init = runSquashpose({"init", shape.path, "-o", "probe.json"}, dir.path());
    if (init.exitCode != 0) {
      const auto refine =
          runSquashpose({"refine", shape.path, "--level", "2", "--limit", "-o", "probe.obj"}, dir.path());
      EXPECT_EQ(refine.exitCode, 2);
      EXPECT_NE(refine.err.find(init.err), std::string::npos) << init.err << refine.err;
      ++refused;
      continue;
    }
    expectUsableStarter(shape.path, dir, bake);
    ++tried;
  }
  EXPECT_GT(tried, 100);
  EXPECT_LT(refused, 10);  // the non-manifold triangle shapes under Catmull-Clark
}

TEST(Init, TheSceneHoldsTheDocumentedStarterPoseSpace) {
  ScratchFolder dir("init_content");
  fs::copy_file(kSource / "assets" / "cages" / "ball.obj", dir / "ball.obj");
  const auto r = runSquashpose({"init", "ball.obj", "--fps", "30", "--frames", "10:70", "--layer", "jump"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const scene::Scene scene = scene::loadScene((dir / "ball.json").string());
  EXPECT_EQ(scene.cagePath, "ball.obj");  // relative to the scene, so the pair can move
  EXPECT_EQ(scene.animation.fps, 30.0);
  EXPECT_EQ(scene.animation.range.first, 10);
  EXPECT_EQ(scene.animation.range.last, 70);
  ASSERT_EQ(scene.layers.size(), 1u);
  const scene::Layer& layer = scene.layers[0];
  EXPECT_EQ(layer.name, "jump");
  EXPECT_FALSE(layer.sigma.has_value());  // left to the suggestion
  EXPECT_TRUE(layer.instances.empty());
  EXPECT_EQ(layer.poseSpace.tracker.kind, scene::TrackerKind::Origin);
  ASSERT_EQ(layer.poseSpace.features.size(), 3u);
  EXPECT_EQ(layer.poseSpace.features[0].kind, scene::FeatureKind::Velocity);
  EXPECT_EQ(layer.poseSpace.features[0].mask, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(layer.poseSpace.features[1].kind, scene::FeatureKind::Speed);
  EXPECT_EQ(layer.poseSpace.features[1].mask, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(layer.poseSpace.features[2].kind, scene::FeatureKind::Acceleration);
  EXPECT_EQ(layer.poseSpace.features[2].mask, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(layer.poseSpace.difference, scene::VelocityDifference::Central);
  EXPECT_EQ(layer.poseSpace.normalisation, scene::Normalisation::Instances);
  EXPECT_EQ(layer.weights, scene::WeightMode::Normalised);
}

TEST(Init, CageInAnotherFolderIsReferencedRelativeToTheScene) {
  ScratchFolder dir("init_relative");
  fs::create_directories(dir / "cages");
  fs::create_directories(dir / "shots");
  fs::copy_file(kSource / "assets" / "cages" / "ball.obj", dir / "cages" / "ball.obj");
  const auto r = runSquashpose({"init", "cages/ball.obj", "-o", "shots/ball.json"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const scene::Scene scene = scene::loadScene((dir / "shots" / "ball.json").string());
  EXPECT_EQ(scene.cagePath, "../cages/ball.obj");
  EXPECT_EQ(scene.cage.vertexCount(), 386);
}

TEST(Init, RefusesToOverwriteUnlessForced) {
  ScratchFolder dir("init_overwrite");
  fs::copy_file(kSource / "assets" / "cages" / "ball.obj", dir / "ball.obj");
  test::writeFileForTest(dir / "ball.json", "mine");
  const auto refused = runSquashpose({"init", "ball.obj"}, dir.path());
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("ball.json exists; pass --force"), std::string::npos) << refused.err;
  EXPECT_EQ(test::slurp(dir / "ball.json"), "mine");
  const auto forced = runSquashpose({"init", "ball.obj", "--force"}, dir.path());
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_NE(test::slurp(dir / "ball.json"), "mine");
}

TEST(Init, BadInputExits2AndWritesNothing) {
  ScratchFolder dir("init_bad");
  fs::copy_file(kSource / "assets" / "cages" / "ball.obj", dir / "ball.obj");
  test::writeFileForTest(dir / "broken.obj", "v 0 0 0\nf 1 2 3\n");
  test::writeFileForTest(dir / "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 1\n");
  fs::copy_file(dir / "ball.obj", dir / "uni\xff.obj");
  const std::vector<std::vector<std::string>> cases = {
      {"init", "missing.obj"},
      {"init", "broken.obj"},
      {"init", "ball.obj", "--frames", "9:3"},
      {"init", "ball.obj", "--frames", "x"},
      {"init", "ball.obj", "--frames", "1:1000001"},
      {"init", "degenerate.obj"},
      {"init", "uni\xff.obj", "-o", "uni.json"},
      {"init", "ball.obj", "--fps", "0"},
      {"init", "ball.obj", "--fps", "nan"},
      {"init", "ball.obj", "--layer", ""},
      {"init", "ball.obj", "-o", "ball.txt"},
      {"init"},
  };
  for (const auto& args : cases) {
    SCOPED_TRACE(args.back());
    const auto r = runSquashpose(args, dir.path());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"ball.obj", "broken.obj", "degenerate.obj", "uni\xff.obj"}));
  // Refused as inspect refuses the frame count, and as refine refuses the cage.
  EXPECT_NE(runSquashpose({"init", "ball.obj", "--frames", "1:1000001"}, dir.path())
                .err.find("--frames: 1000001 frames, over the limit of 1000000 frames per shot"),
            std::string::npos);
  auto lastLine = [](const std::string& text) {
    const std::size_t from = text.rfind('\n', text.size() - 2);
    return from == std::string::npos ? text : text.substr(from + 1);
  };
  const std::string refineError = runSquashpose({"refine", "degenerate.obj", "-o", "d.obj"}, dir.path()).err;
  const std::string initError = runSquashpose({"init", "degenerate.obj"}, dir.path()).err;
  EXPECT_EQ(initError, lastLine(refineError));
  EXPECT_NE(initError.find("refiner: unsupported topology around face 0"), std::string::npos) << initError;
  EXPECT_NE(runSquashpose({"init", "uni\xff.obj", "-o", "uni.json"}, dir.path()).err.find("is not UTF-8"),
            std::string::npos);
}

// ---------------------------------------------------------------------------
// The first shot from the command line (docs/examples.md): `init` a cube the
// size of the walkthrough's ball, write the walkthrough's keys, three sculpts
// and the null into the scene it wrote, keep everything else, and bake OBJ
// frames at level 0. The default keys are written as the seven keys with
// `monotone` interpolation (flat at every extreme, as Blender's auto-clamped
// handles are, but the first key takes its segment's slope where Blender's is
// flat, so the drop and the poses sculpted on it differ a little); Vector
// contacts, which a transform key cannot hold, as Blender's curve sampled on
// every frame (the figures are then Blender's). The baked cage is judged as the
// Blender test judges the evaluated mesh.
class FirstShotFromTheCommandLine : public ::testing::TestWithParam<bool> {};

constexpr double kBallHalf = 0.25;

// The cube of half size kBallHalf, its vertices scaled by `sx`, `sy` about the
// centre (y about the bottom when `aboutBottom`), as OBJ text.
std::string cubeObj(double sx, double sy, bool aboutBottom) {
  std::string text;
  for (int i = 0; i < 8; ++i) {
    const double x = (i & 1 ? 1 : -1) * kBallHalf * sx;
    double y = (i & 2 ? 1 : -1) * kBallHalf * sy;
    if (aboutBottom) y += kBallHalf * (sy - 1);
    const double z = (i & 4 ? 1 : -1) * kBallHalf * sx;
    char line[96];
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", x, y, z);
    text += line;
  }
  text += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return text;
}

// A volume-kept sculpt of height / width `ratio`.
std::string sculptObj(double ratio, bool aboutBottom) {
  const double s = std::pow(ratio, 2.0 / 3.0);
  return cubeObj(1 / std::sqrt(s), s, aboutBottom);
}

nlohmann::json transformKeys(bool vector) {
  const auto height = test::firstShotHeightKeys(vector);
  const auto forward = test::firstShotForwardKeys();
  std::vector<int> frames;
  if (vector) {
    for (int f = 1; f <= 72; ++f) frames.push_back(f);
  } else {
    for (const test::BezierKey& k : height) frames.push_back(k.frame);
  }
  nlohmann::json keys = nlohmann::json::array();
  for (int f : frames)
    keys.push_back({{"frame", f}, {"translate", {test::bezierCurve(forward, f), test::bezierCurve(height, f), 0.0}}});
  return {{"interpolation", vector ? "linear" : "monotone"}, {"keys", keys}};
}

TEST_P(FirstShotFromTheCommandLine, SquashesOnEveryContactAndNowhereElse) {
  const bool vector = GetParam();
  ScratchFolder dir("init_first_shot");
  std::ofstream(dir / "ball.obj") << cubeObj(1, 1, false);
  std::ofstream(dir / "stretch_before.obj") << sculptObj(1.59, false);
  std::ofstream(dir / "squash.obj") << sculptObj(0.42, true);
  std::ofstream(dir / "stretch_after.obj") << sculptObj(1.48, false);
  const auto init = runSquashpose({"init", "ball.obj", "--frames", "1:72"}, dir.path());
  ASSERT_EQ(init.exitCode, 0) << init.err;
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(dir / "ball.json"));
  scene["animation"]["transform"] = transformKeys(vector);
  scene["layers"][0]["instances"] = {{{"name", "stretch-before"}, {"frame", 12}, {"sculpt", "stretch_before.obj"}},
                                     {{"name", "squash"}, {"frame", 13}, {"sculpt", "squash.obj"}},
                                     {{"name", "stretch-after"}, {"frame", 14}, {"sculpt", "stretch_after.obj"}},
                                     {{"name", "at-rest"}, {"frame", 70}, {"null", true}}};
  std::ofstream(dir / "ball.json") << scene.dump(2);
  const auto baked = runSquashpose({"bake", "ball.json", "-o", "out", "--formats", "obj", "--level", "0"}, dir.path());
  ASSERT_EQ(baked.exitCode, 0) << baked.err;

  std::vector<double> r(73, 0.0);
  for (int f = 1; f <= 72; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "ball_%04d.obj", f);
    const test::ObjVertices obj = test::readObjVertices(dir / "out" / name);
    ASSERT_EQ(obj.positions.size(), 8u) << name;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const Eigen::Vector3d& p : obj.positions)
      for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    r[static_cast<std::size_t>(f)] = (hi[1] - lo[1]) / (hi[0] - lo[0]);
  }
  auto at = [&](int f) { return r[static_cast<std::size_t>(f)]; };
  constexpr double kWritten = 1e-6;  // the OBJ frames' rounding
  EXPECT_NEAR(at(13), 0.42, kWritten);
  EXPECT_LE(at(37), 0.85);
  EXPECT_GE(at(55), at(37));
  EXPECT_LT(at(55), 0.95);
  for (int c : {13, 37, 55}) EXPECT_GE(at(c - 1), 0.95) << "squashed before contact " << c;
  for (int c : {13, 37}) EXPECT_GT(at(c + 1), 1.05) << "not stretched leaving contact " << c;
  for (int a : {25, 46}) EXPECT_NEAR(at(a), 1.0, 0.05) << "apex " << a;
  for (int f = 1; f <= 72; ++f) {
    EXPECT_GE(at(f), 0.42 - kWritten) << f;
    EXPECT_LE(at(f), 1.59 + kWritten) << f;
  }
  std::printf("  %s keys:", vector ? "vector" : "default");
  for (int f : {25, 36, 37, 38, 46, 54, 55}) std::printf(" %d:%.2f", f, at(f));
  std::printf("\n");
}

INSTANTIATE_TEST_SUITE_P(Keyings, FirstShotFromTheCommandLine, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "VectorContacts" : "DefaultBezier"; });

}  // namespace
}  // namespace squashpose

namespace squashpose {
namespace {

// A glTF character: the welded mesh, the clip over the frames it spans, the
// hips as tracker; inspect and a bake accept it as it stands.
TEST(Init, AGltfCharacterGivesItsClipsSceneAndBadNamesAreRefused) {
  ScratchFolder dir("init_gltf");
  const fs::path fox = kSource / "tests" / "data" / "gltf-samples" / "Fox" / "Fox.gltf";
  const auto init = runSquashpose({"init", fox.string(), "--clip", "Walk", "-o", "fox.json"}, dir.path());
  ASSERT_EQ(init.exitCode, 0) << init.err;
  EXPECT_NE(init.out.find("290 cage vertices, frames 1..18"), std::string::npos) << init.out;  // 0.708 s at 24 fps
  const scene::Scene scene = scene::loadScene((dir / "fox.json").string());
  EXPECT_EQ(scene.animation.gltf.mesh, "fox1");
  EXPECT_EQ(scene.animation.gltf.clip, "Walk");
  EXPECT_EQ(scene.layers[0].poseSpace.tracker.kind, scene::TrackerKind::Joint);
  EXPECT_EQ(scene.layers[0].poseSpace.tracker.joint, "b_Hip_01");
  const auto inspect = runSquashpose({"inspect", "fox.json"}, dir.path());
  EXPECT_EQ(inspect.exitCode, 0) << inspect.err;
  EXPECT_NE(inspect.out.find("joint b_Hip_01"), std::string::npos) << inspect.out;
  const auto baked = runSquashpose(
      {"bake", "fox.json", "-o", "out", "--formats", "csv,obj", "--frames", "1:2", "--level", "1"}, dir.path());
  EXPECT_EQ(baked.exitCode, 0) << baked.err;
  // The same scene on the Run, and a clip the file does not have.
  const auto run = runSquashpose({"bake", "fox.json", "--clip", "Run", "-o", "run", "--formats", "csv"}, dir.path());
  EXPECT_EQ(run.exitCode, 0) << run.err;
  const std::string csv = test::slurp(dir / "run" / "fox.squash-stretch.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 29) << csv.substr(0, 300);  // header + 1..29 (1.158 s)
  // The fox's bind-space squashes go into the GLB that keeps the rig; a
  // lattice layer's object-space shapes cannot ride the skin: refused, nothing written.
  const fs::path fox2 = kSource / "assets" / "fox" / "fox.json";
  const auto glb = runSquashpose({"bake", fox2.string(), "--formats", "glb", "-o", "glb"}, dir.path());
  EXPECT_EQ(glb.exitCode, 0) << glb.err;
  EXPECT_TRUE(fs::exists(dir / "glb" / "fox.glb"));
  std::string lattice = test::slurp(fox2);
  lattice.replace(lattice.find("\"layers\": ["), 11,
                  R"("layers": [{"name": "box", "pose": {"features": [{"type": "position", "mask": "y"}]},
                    "carrier": {"lattice": {"points": [2, 2, 2]}},
                    "instances": [{"name": "up", "frame": 3, "deltas": [[0, 1, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0],
                                   [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]}]},)");
  test::writeFileForTest(dir / "lattice.json", lattice);
  fs::copy_file(kSource / "assets" / "fox" / "Fox.gltf", dir / "Fox.gltf");
  const auto refusedGlb = runSquashpose({"bake", "lattice.json", "--formats", "glb", "-o", "lattice"}, dir.path());
  EXPECT_EQ(refusedGlb.exitCode, 2);
  EXPECT_EQ(refusedGlb.err.rfind("squashpose: error: formats: glb: layers[0] is a lattice layer", 0), 0u)
      << refusedGlb.err;
  EXPECT_FALSE(fs::exists(dir / "lattice"));
  const auto trot = runSquashpose({"bake", "fox.json", "--clip", "Trot", "-o", "trot"}, dir.path());
  EXPECT_EQ(trot.exitCode, 2);
  EXPECT_EQ(trot.err.rfind("squashpose: error: --clip Trot: ", 0), 0u) << trot.err;
  EXPECT_FALSE(fs::exists(dir / "trot"));

  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--clip", "Trot"}, std::vector<std::string>{"--mesh", "cat"}}) {
    std::vector<std::string> args = {"init", fox.string(), "-o", "bad.json"};
    args.insert(args.end(), bad.begin(), bad.end());
    const auto refused = runSquashpose(args, dir.path());
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_EQ(refused.err.rfind("squashpose: error: " + fox.string() + ": ", 0), 0u) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_FALSE(fs::exists(dir / "bad.json"));
  }
}

}  // namespace
}  // namespace squashpose
