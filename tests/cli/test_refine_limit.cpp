// `squashpose refine` and `squashpose limit` run as a user would: counts and
// values against the library, exit code 2 and nothing written on bad input,
// and --help for every command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <Eigen/Geometry>

#include "cage/cage_io.h"
#include "base/version.h"
#include "subdiv/refiner.h"
#include "cli_process.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;
using test::runSquashpose;
using test::ScratchFolder;
using test::slurp;

const fs::path kCages = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets" / "cages";

std::vector<fs::path> assetCages() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kCages))
    if (e.path().extension() == ".obj") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

struct ObjCounts {
  int v = 0, vn = 0, f = 0;
  std::vector<int> faceSizes;
  bool facesHaveNormals = true;
};

ObjCounts countObj(const std::string& text) {
  ObjCounts c;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) ++c.v;
    if (line.rfind("vn ", 0) == 0) ++c.vn;
    if (line.rfind("f ", 0) == 0) {
      ++c.f;
      std::istringstream words(line.substr(2));
      int n = 0;
      for (std::string w; words >> w; ++n) {
        const auto slash = w.find("//");
        c.facesHaveNormals =
            c.facesHaveNormals && slash != std::string::npos && w.substr(0, slash) == w.substr(slash + 2);
      }
      c.faceSizes.push_back(n);
    }
  }
  return c;
}

void expectInputError(const test::CliResult& r) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Refine, EveryAssetCageAtLevelOneMatchesTheRefiner) {
  ASSERT_FALSE(assetCages().empty());
  ScratchFolder dir("refine_assets");
  for (const fs::path& cagePath : assetCages()) {
    SCOPED_TRACE(cagePath.string());
    const auto r = runSquashpose({"refine", cagePath.string(), "--level", "1", "-o", "out.obj"}, dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cage::Cage c = cage::loadCage(cagePath.string());
    const subdiv::Refiner refiner(c, {.level = 1});
    const ObjCounts counts = countObj(slurp(dir / "out.obj"));
    EXPECT_EQ(counts.v, refiner.outputVertexCount());
    EXPECT_EQ(counts.vn, refiner.outputVertexCount());
    EXPECT_EQ(counts.f * refiner.outputVerticesPerFace(), static_cast<int>(refiner.outputFaceIndices().size()));
    EXPECT_TRUE(counts.facesHaveNormals);
    EXPECT_NE(r.out.find(std::to_string(counts.f) + " faces, " + std::to_string(counts.v) + " vertices"),
              std::string::npos)
        << r.out;
  }
}

/// The rows of the OBJ lines that start with `tag` ("v " or "vn ").
cage::Points3d objRows(const std::string& text, const std::string& tag) {
  std::vector<double> values;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(tag, 0) != 0) continue;
    std::istringstream words(line.substr(tag.size()));
    double x = 0, y = 0, z = 0;
    words >> x >> y >> z;
    values.insert(values.end(), {x, y, z});
  }
  cage::Points3d rows(static_cast<Eigen::Index>(values.size() / 3), 3);
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    for (int k = 0; k < 3; ++k) rows(i, k) = values[static_cast<std::size_t>(3 * i + k)];
  return rows;
}

// Level 0 is the cage itself, read back from the cage file, with normals from
// its faces (the normalised sum of their area vectors), limit or not; every
// level 0..6 writes what the library computes.
TEST(Refine, EveryLevelWithAndWithoutTheLimitMatchesTheLibrary) {
  ScratchFolder dir("refine_levels");
  const std::string cagePath = (kCages / "creased_box.obj").string();
  const cage::Cage c = cage::loadCage(cagePath);
  cage::Points3d faceNormals = cage::Points3d::Zero(c.vertexCount(), 3);
  std::size_t first = 0;
  for (int n : c.faceVertexCounts) {
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d a = c.restPositions.row(c.faceVertexIndices[first + k]).transpose();
      const Eigen::Vector3d b = c.restPositions.row(c.faceVertexIndices[first + (k + 1) % n]).transpose();
      area += a.cross(b);
    }
    for (int k = 0; k < n; ++k) faceNormals.row(c.faceVertexIndices[first + k]) += area.transpose();
    first += static_cast<std::size_t>(n);
  }
  faceNormals.rowwise().normalize();
  for (int level = 0; level <= 6; ++level)
    for (bool limit : {false, true}) {
      SCOPED_TRACE("level " + std::to_string(level) + (limit ? " --limit" : ""));
      std::vector<std::string> args = {"refine", cagePath, "--level", std::to_string(level), "-o", "out.obj"};
      if (limit) args.push_back("--limit");
      const auto r = runSquashpose(args, dir.path());
      ASSERT_EQ(r.exitCode, 0) << r.err;
      const std::string text = slurp(dir / "out.obj");
      const cage::Points3d v = objRows(text, "v "), vn = objRows(text, "vn ");
      const subdiv::Refiner refiner(c, {.level = level, .limit = limit});
      ASSERT_EQ(v.rows(), refiner.outputVertexCount());
      ASSERT_EQ(vn.rows(), refiner.outputVertexCount());
      cage::Points3f p(v.rows(), 3), n(v.rows(), 3);
      refiner.evaluate(c.restPositions, p, n);
      EXPECT_LT((v - p.cast<double>()).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LT((vn - n.cast<double>()).cwiseAbs().maxCoeff(), 1e-6);
      if (level == 0 && !limit) {
        EXPECT_LT((v - c.restPositions).cwiseAbs().maxCoeff(), 1e-6);
        EXPECT_LT((vn - faceNormals).cwiseAbs().maxCoeff(), 1e-5);
      }
    }
}

TEST(Refine, DefaultOutputNameInTheCurrentFolder) {
  ScratchFolder dir("refine_default");
  const auto r = runSquashpose({"refine", (kCages / "ball.obj").string(), "--level", "0"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"ball_L0.obj"});
  const cage::Cage c = cage::loadCage((kCages / "ball.obj").string());
  EXPECT_EQ(countObj(slurp(dir / "ball_L0.obj")).v, c.vertexCount());  // level 0: the cage itself
}

TEST(Refine, TriangulateLimitAndSchemes) {
  ScratchFolder dir("refine_options");
  auto r = runSquashpose({"refine", (kCages / "ball.obj").string(), "--triangulate", "--limit", "-o", "sub/tri.obj"},
                         dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const ObjCounts tri = countObj(slurp(dir / "sub/tri.obj"));
  EXPECT_TRUE(std::all_of(tri.faceSizes.begin(), tri.faceSizes.end(), [](int n) { return n == 3; }));
  r = runSquashpose({"refine", (kCages / "tri_cage.obj").string(), "--scheme", "loop", "-o", "loop.obj"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Loop on a quad cage is bad input, named by file and line.
  r = runSquashpose({"refine", (kCages / "ball.obj").string(), "--scheme", "loop", "-o", "bad.obj"}, dir.path());
  expectInputError(r);
  EXPECT_NE(r.err.find("ball.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.obj"));
}

TEST(Refine, SameInputSameBytes) {
  ScratchFolder dir("refine_determinism");
  const std::string cagePath = (kCages / "creased_box.obj").string();
  ASSERT_EQ(runSquashpose({"refine", cagePath, "-o", "a.obj", "--limit"}, dir.path()).exitCode, 0);
  ASSERT_EQ(runSquashpose({"refine", cagePath, "-o", "b.obj", "--limit"}, dir.path()).exitCode, 0);
  EXPECT_EQ(slurp(dir / "a.obj"), slurp(dir / "b.obj"));
}

TEST(Refine, BadInputExitsTwoAndWritesNothing) {
  ScratchFolder dir("refine_errors");
  const std::string ball = (kCages / "ball.obj").string();
  test::writeFileForTest(dir / "keep.obj", "previous contents\n");
  const std::vector<std::vector<std::string>> bad = {
      {"refine", "missing.obj"},
      {"refine", ball, "--level", "7", "-o", "keep.obj"},
      {"refine", ball, "--level", "two"},
      {"refine", ball, "--levle", "2"},
      {"refine", ball, "--scheme", "catmul"},
      {"refine", ball, "--limit=yes"},
      {"refine"},
      {"refine", ball, "extra.obj"},
      {"refine", ball, "-o"},
  };
  for (const auto& args : bad) {
    SCOPED_TRACE(args.size() > 2 ? args[2] : args.back());
    expectInputError(runSquashpose(args, dir.path()));
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.obj"});
  EXPECT_EQ(slurp(dir / "keep.obj"), "previous contents\n");
  const auto hint = runSquashpose({"refine", ball, "--levle", "2"}, dir.path());
  EXPECT_EQ(hint.err, "squashpose: error: refine: unknown option --levle (did you mean --level?)\n");
}

std::vector<double> parseCsvNumbers(const std::string& text, int* rows) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,nx,ny,nz");
  *rows = 0;
  while (std::getline(in, line)) {
    ++*rows;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) out.push_back(std::strtod(f.c_str(), nullptr));
  }
  return out;
}

TEST(Limit, MatchesTheRefinerExactly) {
  ScratchFolder dir("limit_values");
  const std::string ball = (kCages / "ball.obj").string();
  const cage::Cage c = cage::loadCage(ball);
  std::string csv = "face,u,v\n";
  std::vector<subdiv::SurfaceSample> samples;
  for (int f = 0; f < c.faceCount(); f += 37)
    for (double u : {0.0, 0.3, 1.0}) {
      samples.push_back({f, u, 1.0 - u * 0.5});
      csv += std::to_string(f) + "," + std::to_string(u) + "," + std::to_string(1.0 - u * 0.5) + "\n";
    }
  test::writeFileForTest(dir / "s.csv", csv);
  const auto r = runSquashpose({"limit", ball, "--samples", "s.csv"}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int rows = 0;
  const std::vector<double> values = parseCsvNumbers(r.out, &rows);
  ASSERT_EQ(rows, static_cast<int>(samples.size()));

  // The CSV's u,v are the decimal text, so evaluate what was written.
  std::vector<subdiv::SurfaceSample> written;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    subdiv::SurfaceSample s;
    std::sscanf(line.c_str(), "%d,%lf,%lf", &s.face, &s.u, &s.v);
    written.push_back(s);
  }
  const subdiv::Refiner refiner(c, {.level = 0, .limit = true});
  cage::Points3d p(static_cast<Eigen::Index>(written.size()), 3), n(p.rows(), 3);
  refiner.evaluateLimitAt(c.restPositions, written, p, n);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(values[static_cast<size_t>(i * 6 + k)], p(i, k));  // %.17g reads back exactly
      EXPECT_EQ(values[static_cast<size_t>(i * 6 + 3 + k)], n(i, k));
    }

  const auto toFile = runSquashpose({"limit", ball, "--samples", "s.csv", "-o", "o/out.csv"}, dir.path());
  ASSERT_EQ(toFile.exitCode, 0) << toFile.err;
  EXPECT_EQ(slurp(dir / "o/out.csv"), r.out);
}

TEST(Limit, HeaderIsOptionalAndBlankLinesAreSkipped) {
  ScratchFolder dir("limit_header");
  const std::string ball = (kCages / "ball.obj").string();
  test::writeFileForTest(dir / "a.csv", "face,u,v\n3,0.5,0.5\n");
  test::writeFileForTest(dir / "b.csv", "\n 3 , 0.5 ,0.5\r\n\n");
  const auto a = runSquashpose({"limit", ball, "--samples", "a.csv"}, dir.path());
  const auto b = runSquashpose({"limit", ball, "--samples", "b.csv"}, dir.path());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(Limit, BadSamplesNameTheFileAndLine) {
  ScratchFolder dir("limit_errors");
  const std::string ball = (kCages / "ball.obj").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0,0.5,0.5\n1,0.5\n", "s.csv:2: expected 3 fields face,u,v, got 2"},
      {"0,0.5,0.5\nx,0.5,0.5\n", "s.csv:2: face: expected a 0-based face index, got 'x'"},
      {"0,0.5,0.5\n\n0,0.5,abc\n", "s.csv:3: v: expected a finite number, got 'abc'"},
      {"0,0.5,nan\n", "s.csv:1: v: expected a finite number, got 'nan'"},
      {"+0,+0.5,.5\n0,0x1,0.5\n", "s.csv:2: u: expected a finite number, got '0x1'"},
      {"0,0.5,0.5\n-1,0.5,0.5\n", "s.csv:2: face: expected a 0-based face index, got '-1'"},
      {"384,0.5,0.5\n", "s.csv:1: face 384 out of range (the cage has faces 0..383)"},
      {"1,0.5,0.5\n2,1.5,0.5\n", "s.csv:2: "},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(expected);
    test::writeFileForTest(dir / "s.csv", text);
    const auto r = runSquashpose({"limit", ball, "--samples", "s.csv", "-o", "out.csv"}, dir.path());
    expectInputError(r);
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.csv"));
  }
  expectInputError(runSquashpose({"limit", ball}, dir.path()));  // no --samples
  expectInputError(runSquashpose({"limit", ball, "--samples", "nope.csv"}, dir.path()));
}

std::vector<std::string> listedCommands() {
  ScratchFolder dir("help_list");
  const auto r = runSquashpose({"--help"}, dir.path());
  EXPECT_EQ(r.exitCode, 0);
  std::vector<std::string> names;
  std::istringstream in(r.out);
  bool inList = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "commands:") {
      inList = true;
      continue;
    }
    if (inList && line.empty()) break;
    if (inList) names.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return names;
}

TEST(Help, EveryCommandAnswersHelp) {
  const std::vector<std::string> names = listedCommands();
  for (const char* expected : {"inspect", "limit", "refine"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  ScratchFolder dir("help_each");
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const auto viaFlag = runSquashpose({name, "--help"}, dir.path());
    EXPECT_EQ(viaFlag.exitCode, 0) << viaFlag.err;
    EXPECT_EQ(viaFlag.out.rfind("usage: squashpose " + name, 0), 0u) << viaFlag.out;
    const auto viaHelp = runSquashpose({"help", name}, dir.path());
    EXPECT_EQ(viaHelp.exitCode, 0);
    EXPECT_EQ(viaHelp.out, viaFlag.out);
  }
  EXPECT_TRUE(dir.entries().empty());
}

// SQUASHPOSE_SIMD asks for a lower build of the refinement's kernels: one it
// names is followed without a word and gives the same bytes; a name that is
// no build is warned of on stderr, and the command still runs with the best.
TEST(KernelBuild, SquashposeSimdIsFollowedOrWarnedOf) {
  ScratchFolder dir("kernel_build");
  const std::string cage = (kCages / "ball.obj").string();
  const std::vector<std::string> args = {"refine", cage, "--level", "3", "--limit", "-o", "out.obj"};
  ::unsetenv("SQUASHPOSE_SIMD");
  const auto usual = runSquashpose(args, dir.path());
  ASSERT_EQ(usual.exitCode, 0) << usual.err;
  EXPECT_EQ(usual.err, "");
  const std::string usualObj = slurp(dir / "out.obj");
  struct Case {
    const char* value;
    std::string warning;
  };
  const std::string best = subdiv::kernelBuild();  // this process did not set the variable
  const Case cases[] = {
      {"baseline", ""},
      {"", ""},
      {"avx3", "squashpose: warning: SQUASHPOSE_SIMD=avx3 names no kernel build (baseline, avx2, avx512); using " +
                   best + "\n"},
      {"AVX2", "squashpose: warning: SQUASHPOSE_SIMD=AVX2 names no kernel build (baseline, avx2, avx512); using " +
                   best + "\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string("SQUASHPOSE_SIMD=") + c.value);
    ::setenv("SQUASHPOSE_SIMD", c.value, 1);
    fs::remove(dir / "out.obj");
    const auto r = runSquashpose(args, dir.path());
    ::unsetenv("SQUASHPOSE_SIMD");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, c.warning);
    EXPECT_EQ(slurp(dir / "out.obj"), usualObj);
  }
}

TEST(Help, VersionUnknownCommandAndNoArguments) {
  ScratchFolder dir("help_misc");
  const auto version = runSquashpose({"--version"}, dir.path());
  EXPECT_EQ(version.exitCode, 0);
  // The commit after the version is checked against git in tests/install/check_version.cmake.
  EXPECT_EQ(version.out.rfind(std::string("squashpose ") + squashpose::kVersion, 0), 0u) << version.out;
  EXPECT_EQ(std::count(version.out.begin(), version.out.end(), '\n'), 1) << version.out;
  const auto unknown = runSquashpose({"refin"}, dir.path());
  expectInputError(unknown);
  EXPECT_EQ(unknown.err, "squashpose: error: unknown command 'refin' (did you mean refine?)\n");
  expectInputError(runSquashpose({"help", "nothing"}, dir.path()));
  const auto none = runSquashpose({}, dir.path());
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("usage: squashpose COMMAND"), std::string::npos);
}

}  // namespace
}  // namespace squashpose
