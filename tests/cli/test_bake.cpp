// `squashpose bake` as a user runs it: files written, byte-identical
// repeats, frame-range splits, an interrupted bake, bad scenes (exit 2, no
// files), --quiet, and every baked GLB through the Khronos validator.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli/test_bake_support.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

// Runs the validator on `file`; returns its exit code (2: not installed).
int validate(const fs::path& file, std::string& report) {
  const std::string script = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/tools/validate_gltf.js";
  const fs::path out = file.string() + ".validator.txt";
  const std::string command = "node " + sp::test::shellQuote(script) + " " + sp::test::shellQuote(file.string()) +
                              " > " + sp::test::shellQuote(out.string()) + " 2>&1";
  const int code = sp::test::runShell(command);
  report = sp::test::fileBytes(out);
  fs::remove(out);
  return code;
}

bool haveValidator(std::string& why) {
  if (sp::test::runShell("node --version > /dev/null 2>&1") != 0) {
    why = "node is not installed";
    return false;
  }
  const fs::path package = fs::path(SQUASHPOSE_SOURCE_DIR) / ".deps/node_modules/gltf-validator";
  if (!fs::exists(package) && sp::test::runShell("node -e \"require('gltf-validator')\" > /dev/null 2>&1") != 0) {
    why = "the gltf-validator package is not installed (scripts/bootstrap installs it into .deps/)";
    return false;
  }
  return true;
}

}  // namespace

TEST(BakeCommand, WritesTheFilesAndOneSummaryLine) {
  const fs::path dir = sp::test::freshDir("cli-bake-basic");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(12));
  const sp::test::RunResult r = sp::test::runCli({"bake", scene.string(), "-o", (dir / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<std::string> files = sp::test::listDir(dir / "out");
  EXPECT_EQ(files.size(), 12u + 3u);  // 12 OBJ frames, GLB, CSV (one layer), PNG
  EXPECT_TRUE(fs::exists(dir / "out" / "cube.glb"));
  EXPECT_TRUE(fs::exists(dir / "out" / "cube_0012.obj"));
  EXPECT_TRUE(fs::exists(dir / "out" / "cube.squash-stretch.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "cube.png"));
  // Not a terminal: no progress bar, one summary line.
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("15 files"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("12 frames"), std::string::npos) << r.out;
}

TEST(BakeCommand, ASingleFrameIsOneFrameInTheSummary) {
  const fs::path dir = sp::test::freshDir("cli-bake-one-frame");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(12));
  const sp::test::RunResult r =
      sp::test::runCli({"bake", scene.string(), "--frames", "3:3", "-o", (dir / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(" for 1 frame in "), std::string::npos) << r.out;
}

TEST(BakeCommand, QuietPrintsNothingAndOptionsOverrideTheScene) {
  const fs::path dir = sp::test::freshDir("cli-bake-quiet");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(12));
  const sp::test::RunResult r =
      sp::test::runCli({"bake", scene.string(), "-o", (dir / "out").string(), "--formats", "obj", "--frames", "3:5",
                        "--level", "1", "--no-limit", "--name", "small", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(sp::test::listDir(dir / "out"),
            (std::vector<std::string>{"small_0003.obj", "small_0004.obj", "small_0005.obj"}));
  // Level 1 of a cube: 26 vertices, 24 quads.
  const sp::test::ObjVertices obj = sp::test::readObjVertices(dir / "out" / "small_0004.obj");
  EXPECT_EQ(obj.positions.size(), 26u);
  EXPECT_EQ(obj.faces, 24);
}

TEST(BakeCommand, ShowsAProgressBarOnATerminal) {
  if (sp::test::runShell("command -v script > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "util-linux script is not installed";
  const fs::path dir = sp::test::freshDir("cli-bake-progress");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(24));
  // script(1) gives the command a pseudo-terminal and copies what it shows.
  const std::string inner = sp::test::shellQuote(SQUASHPOSE_CLI) + " bake " + sp::test::shellQuote(scene.string()) +
                            " -o " + sp::test::shellQuote((dir / "out").string());
  const std::string command = "script -qec " + sp::test::shellQuote(inner) + " /dev/null > " +
                              sp::test::shellQuote((dir / "tty.txt").string()) + " 2>&1 < /dev/null";
  ASSERT_EQ(sp::test::runShell(command), 0);
  const std::string shown = sp::test::fileBytes(dir / "tty.txt");
  EXPECT_NE(shown.find("obj ["), std::string::npos) << shown;
  EXPECT_NE(shown.find("/24 frames"), std::string::npos) << shown;
  EXPECT_NE(shown.find("left"), std::string::npos) << shown;
  EXPECT_NE(shown.find("bake: 27 files"), std::string::npos) << shown;
}

TEST(BakeCommand, HelpDescribesTheOptions) {
  const fs::path dir = sp::test::freshDir("cli-bake-help");
  const sp::test::RunResult r = sp::test::runCli({"bake", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  for (const char* word : {"--frames", "--formats", "--level", "--limit", "--quiet", "-o"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

TEST(BakeCommand, SameSceneSameBytes) {
  const fs::path dir = sp::test::freshDir("cli-bake-determinism");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(24));
  ASSERT_EQ(sp::test::runCli({"bake", scene.string(), "-o", (dir / "a").string(), "--threads", "1"}).exitCode, 0);
  ASSERT_EQ(sp::test::runCli({"bake", scene.string(), "-o", (dir / "b").string(), "--threads", "2"}).exitCode, 0);
  const std::vector<std::string> files = sp::test::listDir(dir / "a");
  ASSERT_EQ(files, sp::test::listDir(dir / "b"));
  ASSERT_EQ(files.size(), 24u + 3u);
  for (const std::string& f : files)
    EXPECT_EQ(sp::test::fileBytes(dir / "a" / f), sp::test::fileBytes(dir / "b" / f)) << f;
}

TEST(BakeCommand, SplitFrameRangesGiveTheSameFramesAndRows) {
  const fs::path dir = sp::test::freshDir("cli-bake-split");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(40));
  const std::vector<std::string> formats = {"--formats", "obj,csv"};
  auto bakeTo = [&](const std::string& out, const std::string& frames) {
    std::vector<std::string> args = {"bake", scene.string(), "-o", (dir / out).string(), "--formats", "obj,csv"};
    if (!frames.empty()) args.insert(args.end(), {"--frames", frames});
    return sp::test::runCli(args).exitCode;
  };
  ASSERT_EQ(bakeTo("whole", ""), 0);
  ASSERT_EQ(bakeTo("first", "1:17"), 0);
  ASSERT_EQ(bakeTo("second", "18:40"), 0);
  for (int f = 1; f <= 40; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "cube_%04d.obj", f);
    EXPECT_EQ(sp::test::fileBytes(dir / "whole" / name),
              sp::test::fileBytes(dir / (f <= 17 ? "first" : "second") / name))
        << name;
  }
  const std::string all = sp::test::fileBytes(dir / "whole" / "cube.squash-stretch.csv");
  const std::string one = sp::test::fileBytes(dir / "first" / "cube.squash-stretch.csv");
  const std::string two = sp::test::fileBytes(dir / "second" / "cube.squash-stretch.csv");
  EXPECT_EQ(one + two.substr(two.find('\n') + 1), all);
}

// The bake's staging folder inside `out` (NAME.staging.<pid>), or empty.
fs::path stagingFolder(const fs::path& out) {
  for (const std::string& name : sp::test::listDir(out))
    if (name.find(".staging.") != std::string::npos) return out / name;
  return {};
}

TEST(BakeCommand, AKilledBakeLeavesNothingUnderAFinalNameAndTheNextBakeCleansUp) {
  const fs::path dir = sp::test::freshDir("cli-bake-killed");
  // Level 5 OBJ frames of a long shot: seconds of work, killed part-way.
  sp::test::CubeSceneOptions o;
  o.frames = 400;
  o.level = 5;
  o.formats = R"(["obj", "glb", "csv", "png"])";
  const fs::path scene = sp::test::writeCubeScene(dir, o);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  sp::test::writeText(out / "keep.txt", "the user's own file\n");
  // Killed at a different point each time: after 1, 4 and 9 staged frames.
  for (const std::size_t staged : {1u, 4u, 9u}) {
    sp::test::ChildProcess bake;
    ASSERT_TRUE(bake.start({SQUASHPOSE_CLI, "bake", scene.string(), "-o", out.string(), "--quiet"},
                           sp::test::ChildProcess::Output::Discard));
    const pid_t child = bake.pid();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      const fs::path staging = stagingFolder(out);
      if (!staging.empty() && sp::test::listDir(staging).size() >= staged) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(bake.kill()) << "the bake finished before it could be killed; make the scene longer";
    // Nothing under a final name: only the user's file and the dead bake's staging folder.
    const std::vector<std::string> left = sp::test::listDir(out);
    ASSERT_EQ(left.size(), 2u);
    EXPECT_EQ(left[0], "cube.staging." + std::to_string(child));
    EXPECT_EQ(left[1], "keep.txt");
  }
  // The next bake removes the dead bake's staging folder and succeeds.
  ASSERT_EQ(sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--formats", "csv,png", "--quiet"}).exitCode,
            0);
  const std::vector<std::string> after = sp::test::listDir(out);
  for (const std::string& name : after) {
    EXPECT_EQ(name.find(".staging."), std::string::npos) << name;
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
  }
  EXPECT_NE(std::find(after.begin(), after.end(), "keep.txt"), after.end());
  EXPECT_NE(std::find(after.begin(), after.end(), "cube.png"), after.end());
}

TEST(BakeCommand, BadScenesAndArgumentsExitTwoAndWriteNothing) {
  const fs::path dir = sp::test::freshDir("cli-bake-bad");
  const fs::path good = sp::test::writeCubeScene(dir, sp::test::cubeFrames(30));
  const std::string goodJson = sp::test::fileBytes(good);
  struct Case {
    std::string what, json;
    std::vector<std::string> args;
    std::string message = "";  ///< the whole error line, when the case checks it
  };
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = goodJson;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  sp::test::writeText(dir / "short_sculpt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::vector<Case> cases = {
      {"JSON syntax", goodJson.substr(0, goodJson.size() / 2), {}},
      {"missing cage", edited("\"cube.obj\"", "\"nowhere.obj\""), {}},
      {"sculpt of the wrong size", edited("cube_squash.obj", "short_sculpt.obj"), {}},
      {"two instances at one pose", edited("\"frame\": 25, \"sculpt\"", "\"frame\": 20, \"sculpt\""), {}},
      {"negative sigma", edited("\"sigma\": 1.0", "\"sigma\": -1.0"), {}},
      {"unknown format in the scene", edited("\"png\"]", "\"fbx\"]"), {}},
      // The library says "frame range" and "formats"; the command names its flags.
      {"frames outside the shot",
       goodJson,
       {"--frames", "10:99"},
       "squashpose: error: --frames 10:99: outside the shot's frames 1:30\n"},
      {"reversed frames",
       goodJson,
       {"--frames", "10:5"},
       "squashpose: error: --frames 10:5: the first frame is after the last\n"},
      {"bad level", goodJson, {"--level", "9"}},
      {"unknown format",
       goodJson,
       {"--formats", "glb,fbx"},
       "squashpose: error: --formats: unknown format 'fbx' (expected glb, obj, csv or png)\n"},
      {"unknown option", goodJson, {"--levle", "2"}},
  };
  for (const Case& c : cases) {
    const fs::path scene = dir / "bad.json";
    sp::test::writeText(scene, c.json);
    const fs::path out = dir / "out";
    std::vector<std::string> args = {"bake", scene.string(), "-o", out.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const sp::test::RunResult r = sp::test::runCli(args);
    EXPECT_EQ(r.exitCode, 2) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << c.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n') >= 1, true) << c.what;
    if (!c.message.empty()) {
      EXPECT_EQ(r.err, c.message) << c.what;
    }
    EXPECT_FALSE(fs::exists(out)) << c.what << ": wrote " << sp::test::listDir(out).size() << " files";
  }
  const sp::test::RunResult missing =
      sp::test::runCli({"bake", (dir / "absent.json").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("absent.json"), std::string::npos) << missing.err;
}

TEST(BakeCommand, EveryBakedGlbPassesTheKhronosValidator) {
  std::string why;
  if (!haveValidator(why)) GTEST_SKIP() << why;
  const fs::path dir = sp::test::freshDir("cli-bake-validator");
  std::vector<std::pair<std::string, fs::path>> scenes = {
      {"cube", sp::test::writeCubeScene(dir, sp::test::cubeFrames(48))}};
  for (const char* example : {"ball", "walk", "punch"}) {
    const fs::path path = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets" / example / (std::string(example) + ".json");
    if (fs::exists(path)) scenes.emplace_back(example, path);
  }
  for (const auto& [name, scene] : scenes) {
    const fs::path out = dir / name;
    const sp::test::RunResult r =
        sp::test::runCli({"bake", scene.string(), "-o", out.string(), "--formats", "glb", "--name", name, "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    std::string report;
    EXPECT_EQ(validate(out / (name + ".glb"), report), 0) << report;
    EXPECT_NE(report.find(" 0 errors"), std::string::npos) << report;
  }
  // A glTF character's GLB, which keeps the rig: at the scene's level 2 on
  // the limit surface (three JOINTS/WEIGHTS sets), on another clip, at level 0,
  // and a rig with matrix nodes (RiggedSimple); not even a warning.
  const fs::path fox = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets" / "fox" / "fox.json";
  const fs::path rigged = fs::path(SQUASHPOSE_SOURCE_DIR) / "tests/data/gltf-samples/RiggedSimple/RiggedSimple.gltf";
  ASSERT_EQ(sp::test::runCli({"init", rigged.string(), "-o", (dir / "rigged.json").string()}).exitCode, 0);
  const std::vector<std::pair<std::string, std::vector<std::string>>> characters = {
      {"fox", {fox.string()}},
      {"fox-run", {fox.string(), "--clip", "Run", "--level", "0"}},
      {"rigged", {(dir / "rigged.json").string(), "--level", "1"}}};
  for (const auto& [name, scene] : characters) {
    std::vector<std::string> args = {"bake", "-o",     (dir / name).string(), "--formats", "glb", "--name",
                                     name,   "--quiet"};
    args.insert(args.begin() + 1, scene.begin(), scene.end());
    const sp::test::RunResult r = sp::test::runCli(args);
    ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    std::string report;
    EXPECT_EQ(validate(dir / name / (name + ".glb"), report), 0) << report;
    EXPECT_NE(report.find(" 0 errors, 0 warnings"), std::string::npos) << report;
  }
}
