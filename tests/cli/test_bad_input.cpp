// Bad input from outside, through the command as a user runs it: malformed
// cage files, numbers beyond a double, huge frame ranges, refinements over the
// memory limit. Each exits 2 with one `squashpose: error:` line and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/test_bake_support.h"

namespace sp = squashpose;
namespace fs = std::filesystem;

namespace {

void expectOneErrorLine(const sp::test::RunResult& r, const std::string& piece) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(piece), std::string::npos) << r.err;
}

TEST(BadInput, MalformedCagesExitTwoForEveryCommandThatReadsOne) {
  const fs::path dir = sp::test::freshDir("cli-bad-cages");
  struct File {
    const char* name;
    std::string bytes, piece;
  };
  const File files[] = {
      // A mangled header keyword and a negative count; face before vertex with stray tokens.
      {"mangled.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\npropurty float z\n"
                      "element face -1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
       "mangled.ply:6: unknown header keyword 'propurty'"},
      {"stray.ply", "ply\nformat binary_little_endian 1.0\nelement face 1 t\nelement vertex 3\nend_header\n\x01\x02",
       "stray.ply:3: expected 'element NAME COUNT'"},
      {"negative.off", "OFF\n-4 -1 0\n", "negative.off:2: negative vertex count -4"},
      {"huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n", "huge.off:2: the header declares 2000000000 vertices"},
  };
  for (const File& f : files) {
    sp::test::writeText(dir / f.name, f.bytes);
    expectOneErrorLine(sp::test::runCli({"refine", (dir / f.name).string(), "-o", (dir / "out.obj").string()}), f.piece);
    sp::test::writeText(dir / "s.csv", "0,0.5,0.5\n");
    expectOneErrorLine(sp::test::runCli({"limit", (dir / f.name).string(), "--samples", (dir / "s.csv").string()}), f.piece);
    sp::test::writeText(dir / "scene.json", std::string("{\"squashpose\": 1, \"cage\": \"") + f.name + "\"}");
    expectOneErrorLine(sp::test::runCli({"inspect", (dir / "scene.json").string()}), f.piece);
    expectOneErrorLine(sp::test::runCli({"bake", (dir / "scene.json").string(), "-o", (dir / "out").string()}), f.piece);
    EXPECT_FALSE(fs::exists(dir / "out.obj"));
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST(BadInput, NumbersBeyondADoubleAndHugeFrameRanges) {
  const fs::path dir = sp::test::freshDir("cli-bad-numbers");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const std::string json = sp::test::fileBytes(scene);
  auto withEdit = [&](const std::string& from, const std::string& to) {
    std::string s = json;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  sp::test::writeText(dir / "overflow.json", "{\"squashpose\": 1e400}");
  expectOneErrorLine(sp::test::runCli({"inspect", (dir / "overflow.json").string()}),
                     "overflow.json:1:16: number 1e400 is out of range");
  sp::test::writeText(dir / "frames.json", withEdit("\"frames\": [1, 6]", "\"frames\": [-1000000000, 1000000000]"));
  expectOneErrorLine(sp::test::runCli({"inspect", (dir / "frames.json").string()}),
                     "over the limit of 1000000 frames per shot");
  expectOneErrorLine(sp::test::runCli({"bake", (dir / "frames.json").string(), "-o", (dir / "out").string()}),
                     "over the limit of 1000000 frames per shot");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, AHugeSculptIsRefusedFromItsSizeBeforeItIsRead) {
  const fs::path dir = sp::test::freshDir("cli-bad-sculpt");
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(30));
  // 3 GB of nothing (sparse: no disk used), where an 8-point sculpt belongs.
  fs::resize_file(dir / "cube_squash.obj", std::uintmax_t{3} << 30);
  expectOneErrorLine(sp::test::runCli({"inspect", scene.string()}),
                     "cube_squash.obj: 3.22 GB, more than such a file can plausibly hold (at most 1.05 MB)");
  fs::resize_file(dir / "cube_squash.obj", std::uintmax_t{1} << 30);
  expectOneErrorLine(sp::test::runCli({"bake", scene.string(), "-o", (dir / "out").string()}),
                     "cube_squash.obj: 1.07 GB, more than such a file can plausibly hold");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, ARefinementOverTheMemoryLimitIsRefusedUpFrontAndInspectSaysTheEstimate) {
  const fs::path dir = sp::test::freshDir("cli-bad-memory");
  const std::string ball = std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/cages/ball.obj";
  expectOneErrorLine(sp::test::runCli({"refine", ball, "--level", "6", "--max-memory", "100M", "-o",
                                       (dir / "out.obj").string()}),
                     "refining 384 faces to level 6 needs an estimated ");
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
  const fs::path scene = sp::test::writeCubeScene(dir, sp::test::cubeFrames(6));
  const sp::test::RunResult r = sp::test::runCli({"inspect", scene.string(), "--max-memory", "4G"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\nmemory: a bake at level "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" (limit 4.00 GB)\n"), std::string::npos) << r.out;
}

}  // namespace
