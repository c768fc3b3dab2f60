// The library-level bake: checks before writing, byte-identical repeats,
// sub-ranges that match the whole bake, the OBJ frames against the rig.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/error.h"
#include "bake/bake.h"
#include "deformer/rig.h"
#include "bake/test_export_scene.h"
#include "support/scratch_dir.h"

namespace sp = squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;
namespace fs = std::filesystem;

namespace {

BakeOptions optionsFor(const fs::path& dir) {
  BakeOptions o;
  o.outDir = dir.string();
  return o;
}

}  // namespace

TEST(Bake, WritesEveryFormatWithTheDocumentedNames) {
  const fs::path dir = sp::test::freshDir("bake-names");
  const Scene scene = sp::test::makeExportScene(12, true);
  int calls = 0;
  BakeOptions options = optionsFor(dir);
  options.progress = [&](const BakeProgress& p) {
    ++calls;
    EXPECT_LE(p.done, p.total);
    EXPECT_EQ(p.framesTotal, 12);
  };
  const BakeResult result = bake(scene, options);
  EXPECT_EQ(result.frames, 12);
  EXPECT_EQ(result.files.size(), 12u + 1u + 2u + 1u);
  std::vector<std::string> expected;
  for (int f = 1; f <= 12; ++f)
    expected.push_back("cube_" + std::string(f < 10 ? "000" : "00") + std::to_string(f) + ".obj");
  expected.push_back("cube.glb");
  expected.push_back("cube.png");
  expected.push_back("cube.squash-stretch.csv");
  expected.push_back("cube.wobble.csv");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(sp::test::listDir(dir), expected);
  EXPECT_GE(calls, 12);
  std::uint64_t bytes = 0;
  for (const std::string& f : result.files) bytes += fs::file_size(f);
  EXPECT_EQ(bytes, result.bytes);
}

TEST(Bake, ObjFramesAreTheRigsWorldSpaceSurface) {
  const fs::path dir = sp::test::freshDir("bake-obj");
  const Scene scene = sp::test::makeExportScene(24);
  BakeOptions options = optionsFor(dir);
  options.formats = std::vector<std::string>{"obj"};
  bake(scene, options);
  const Rig rig = Rig::compile(scene);
  auto ws = rig.makeWorkspace();
  const int n = rig.refiner().outputVertexCount();
  Points3f positions(n, 3), normals(n, 3);
  for (int f : {1, 13, 24}) {
    rig.evaluate(f, *ws, positions, normals);
    char name[32];
    std::snprintf(name, sizeof name, "cube_%04d.obj", f);
    const sp::test::ObjVertices obj = sp::test::readObjVertices(dir / name);
    ASSERT_EQ(static_cast<int>(obj.positions.size()), n);
    ASSERT_EQ(static_cast<int>(obj.normals.size()), n);
    for (int v = 0; v < n; ++v) {
      // Shortest round-trip floats: the values are read back exactly.
      EXPECT_EQ(static_cast<float>(obj.positions[v].x()), positions(v, 0));
      EXPECT_EQ(static_cast<float>(obj.normals[v].z()), normals(v, 2));
    }
  }
}

TEST(Bake, SameSceneSameBytesWhateverTheThreads) {
  const fs::path a = sp::test::freshDir("bake-det-a"), b = sp::test::freshDir("bake-det-b");
  const Scene scene = sp::test::makeExportScene(20, true);
  BakeOptions oa = optionsFor(a), ob = optionsFor(b);
  oa.threads = 1;
  ob.threads = 2;
  bake(scene, oa);
  bake(scene, ob);
  const std::vector<std::string> files = sp::test::listDir(a);
  ASSERT_EQ(files, sp::test::listDir(b));
  for (const std::string& f : files) EXPECT_EQ(sp::test::fileBytes(a / f), sp::test::fileBytes(b / f)) << f;
}

TEST(Bake, SplitRangesGiveTheWholeBakesFrames) {
  const fs::path whole = sp::test::freshDir("bake-split-whole"), first = sp::test::freshDir("bake-split-1"),
                 second = sp::test::freshDir("bake-split-2");
  const Scene scene = sp::test::makeExportScene(30);
  BakeOptions o = optionsFor(whole);
  o.formats = std::vector<std::string>{"obj", "csv"};
  bake(scene, o);
  o.outDir = first.string();
  o.frames = FrameRange{1, 14};
  bake(scene, o);
  o.outDir = second.string();
  o.frames = FrameRange{15, 30};
  bake(scene, o);
  for (int f = 1; f <= 30; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "cube_%04d.obj", f);
    EXPECT_EQ(sp::test::fileBytes(whole / name), sp::test::fileBytes((f <= 14 ? first : second) / name)) << name;
  }
  const std::string all = sp::test::fileBytes(whole / "cube.squash-stretch.csv");
  const std::string one = sp::test::fileBytes(first / "cube.squash-stretch.csv");
  const std::string two = sp::test::fileBytes(second / "cube.squash-stretch.csv");
  const std::string header = all.substr(0, all.find('\n') + 1);
  EXPECT_EQ(one + two.substr(header.size()), all);
}

TEST(Bake, BadOptionsAndScenesWriteNothing) {
  const fs::path dir = sp::test::freshDir("bake-bad") / "out";
  auto expectRefused = [&](const Scene& scene, BakeOptions options, const std::string& words) {
    options.outDir = dir.string();
    try {
      bake(scene, options);
      ADD_FAILURE() << "accepted; expected an error with '" << words << "'";
    } catch (const sp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir)) << "files were written for: " << words;
  };
  const Scene good = sp::test::makeExportScene(30);
  BakeOptions o;
  o.formats = std::vector<std::string>{"gltf"};
  expectRefused(good, o, "unknown format 'gltf'");
  o = {};
  o.frames = FrameRange{5, 40};
  expectRefused(good, o, "outside the shot");
  o = {};
  o.level = 9;
  expectRefused(good, o, "expected 0..6");
  o = {};
  o.name = "../escape";
  expectRefused(good, o, "without folders");

  Scene bad = good;
  bad.layers[0].instances[1].shape = Points3d::Zero(5, 3);  // wrong size
  expectRefused(bad, {}, "");
  bad = good;
  bad.layers[0].instances[1].frame = bad.layers[0].instances[0].frame;  // same pose twice
  bad.layers[0].instances[1].name = "twin";
  expectRefused(bad, {}, "twin");
  bad = good;
  bad.layers[0].sigma = -1.0;
  expectRefused(bad, {}, "");
}

TEST(Bake, ParsesFrameRangesAndFormats) {
  EXPECT_EQ(parseFrameRange("1:50").first, 1);
  EXPECT_EQ(parseFrameRange("1:50").last, 50);
  EXPECT_EQ(parseFrameRange("7").last, 7);
  EXPECT_EQ(parseFrameRange("-3:-1").first, -3);
  EXPECT_THROW(parseFrameRange("50:1"), sp::InputError);
  EXPECT_THROW(parseFrameRange("1:"), sp::InputError);
  EXPECT_THROW(parseFrameRange("a:b"), sp::InputError);
  EXPECT_EQ(parseFormats("glb,obj,glb"), (std::vector<std::string>{"glb", "obj"}));
  EXPECT_THROW(parseFormats("glb,,obj"), sp::InputError);
  EXPECT_THROW(parseFormats("fbx"), sp::InputError);
}

// The bake's frames follow the one rule for frames outside the shot
// (docs/design.md 3.8): the shot's own ends bake, one frame beyond either end
// is refused before anything is written.
TEST(Bake, FramesAtTheShotsEdges) {
  const fs::path dir = sp::test::scratchDir("bake-edges");
  const sp::scene::Scene scene = sp::test::makeExportScene(30);
  BakeOptions options;
  options.outDir = dir.string();
  options.formats = std::vector<std::string>{"csv"};
  for (const auto& [first, last] : {std::pair{1, 1}, {30, 30}, {1, 30}}) {
    options.frames = sp::scene::FrameRange{first, last};
    EXPECT_EQ(bake(scene, options).frames, last - first + 1) << first << ":" << last;
  }
  fs::remove_all(dir);
  for (const auto& [first, last] : {std::pair{0, 30}, {1, 31}, {0, 0}, {31, 31}}) {
    options.frames = sp::scene::FrameRange{first, last};
    EXPECT_THROW(bake(scene, options), sp::InputError) << first << ":" << last;
    EXPECT_FALSE(fs::exists(dir)) << first << ":" << last;
  }
  // A one-frame shot: its frame is both ends.
  sp::scene::Scene oneFrame = scene;
  oneFrame.animation.range = {1, 1};
  oneFrame.animation.transform.keys.resize(1);
  oneFrame.layers[0].instances.clear();
  PoseInstance still;
  still.name = "still";
  still.frame = 1;
  still.kind = InstanceShape::Null;
  oneFrame.layers[0].instances.push_back(still);
  options.frames.reset();
  EXPECT_EQ(bake(oneFrame, options).frames, 1);
  fs::remove_all(dir);
  options.frames = sp::scene::FrameRange{1, 2};
  EXPECT_THROW(bake(oneFrame, options), sp::InputError);
  EXPECT_FALSE(fs::exists(dir));
}

// The library speaks of frame ranges and formats, never of the command line's
// flags (the CLI names those: tests/cli/test_bake.cpp).
TEST(Bake, ErrorsAreInTheLibrarysWords) {
  auto message = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const sp::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message([] { parseFrameRange("50:1"); }), "frame range 50:1: the first frame is after the last");
  EXPECT_EQ(message([] { parseFrameRange("a:b"); }), "frame range: expected A:B with integer frames, got 'a:b'");
  EXPECT_EQ(message([] { parseFormats("glb,,obj"); }), "formats 'glb,,obj': empty format name");
  EXPECT_EQ(message([] { parseFormats("fbx"); }), "formats: unknown format 'fbx' (expected glb, obj, csv or png)");
  const sp::scene::Scene scene = sp::test::makeExportScene(12);
  BakeOptions options;
  options.frames = sp::scene::FrameRange{10, 99};
  EXPECT_EQ(message([&] { bake(scene, options); }), "frame range 10:99: outside the shot's frames 1:12");
  options.frames.reset();
  options.formats = std::vector<std::string>{};
  EXPECT_EQ(message([&] { bake(scene, options); }), "formats: nothing to bake (give some of glb, obj, csv, png)");
}
