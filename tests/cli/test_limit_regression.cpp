// `squashpose limit` as a pipeline's regression check: goldens written and
// compared by the same command; a moved cage vertex, a changed σ and a changed
// crease each caught where they act (neighbourhoods from the cage's topology,
// the instance frames λ = 0 pins, the B-spline basis maximum 4/9); the sample
// sets against `refine --limit`; bad input exiting 2 with nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cage/cage_io.h"
#include "cli_process.h"
#include "support/fifo_reader.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;
using test::runSquashpose;
using test::ScratchFolder;
using test::slurp;

const fs::path kAssets = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets";
const fs::path kShapes = fs::path(SQUASHPOSE_SOURCE_DIR) / "tests" / "data" / "opensubdiv-shapes";

struct Row {
  double x[3], n[3];
};

// The CSV `limit` writes, read here by hand: blocks of x,y,z,nx,ny,nz rows,
// each scene block after its `# frame F` line (frame -1 for a cage).
std::map<int, std::vector<Row>> readLimitCsv(const std::string& text) {
  std::map<int, std::vector<Row>> blocks;
  int frame = -1;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# frame ", 0) == 0) {
      frame = std::stoi(line.substr(8));
      continue;
    }
    if (line == "x,y,z,nx,ny,nz" || line.empty()) continue;
    Row r;
    EXPECT_EQ(
        std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &r.x[0], &r.x[1], &r.x[2], &r.n[0], &r.n[1], &r.n[2]), 6)
        << line;
    blocks[frame].push_back(r);
  }
  return blocks;
}

void expectInputError(const test::CliResult& r) {
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err.rfind("squashpose: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A copy of the ball's scene folder, so a test can edit the scene or cage.
void copyBall(const ScratchFolder& dir) {
  for (const auto& e : fs::directory_iterator(kAssets / "ball"))
    fs::copy_file(e.path(), dir / e.path().filename().string());
}

// The ball's scene with one edit made to its JSON.
void writeBallScene(const ScratchFolder& dir, const std::string& name,
                    const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json scene = nlohmann::json::parse(slurp(kAssets / "ball" / "ball.json"));
  edit(scene);
  test::writeFileForTest(dir / name, scene.dump(1));
}

// Faces whose limit surface depends on vertex v: the faces that share a vertex
// with a face around v (Catmull-Clark's patch of a face reaches its 1-ring).
std::set<int> facesReaching(const cage::Cage& c, const std::set<int>& vertices) {
  std::vector<std::vector<int>> faces;
  for (std::size_t f = 0, at = 0; f < c.faceVertexCounts.size(); at += c.faceVertexCounts[f], ++f)
    faces.emplace_back(c.faceVertexIndices.begin() + static_cast<long>(at),
                       c.faceVertexIndices.begin() + static_cast<long>(at + c.faceVertexCounts[f]));
  std::set<int> ring;  // vertices of the faces around the given vertices
  for (const auto& f : faces)
    for (int v : f)
      if (vertices.count(v)) ring.insert(f.begin(), f.end());
  std::set<int> out;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f])
      if (ring.count(v)) out.insert(static_cast<int>(f));
  return out;
}

// A vertex of the ball whose every reaching face has only valence-4 vertices:
// there the surface is made of regular B-spline patches.
int regularBallVertex(const cage::Cage& c) {
  std::map<int, int> valence;
  for (int v : c.faceVertexIndices) ++valence[v];
  for (int v = 0; v < c.vertexCount(); ++v) {
    bool regular = true;
    const std::set<int> reach = facesReaching(c, {v});
    for (std::size_t f = 0, at = 0; f < c.faceVertexCounts.size(); at += c.faceVertexCounts[f], ++f)
      if (reach.count(static_cast<int>(f)))
        for (int k = 0; k < c.faceVertexCounts[f]; ++k) regular = regular && valence[c.faceVertexIndices[at + k]] == 4;
    if (regular) return v;
  }
  return -1;
}

// The cage file with vertex `v` (0-based) moved by dy.
std::string movedVertex(const std::string& obj, int v, double dy) {
  std::istringstream in(obj);
  std::string out;
  int seen = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0 && seen++ == v) {
      double x, y, z;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
      char text[128];
      std::snprintf(text, sizeof text, "v %.17g %.17g %.17g", x, y + dy, z);
      line = text;
    }
    out += line + "\n";
  }
  return out;
}

struct Failing {
  std::set<int> faces, frames;
  std::size_t count = 0;
};

Failing failingSamples(const fs::path& report) {
  const nlohmann::json j = nlohmann::json::parse(slurp(report));
  Failing f;
  for (const auto& d : j["differences"]) {
    if (d["within_tolerance"].get<bool>()) continue;
    ++f.count;
    f.faces.insert(d["face"].get<int>());
    if (!d["frame"].is_null()) f.frames.insert(d["frame"].get<int>());
  }
  EXPECT_EQ(j["failures"].get<std::size_t>(), f.count);
  return f;
}

TEST(LimitGolden, WrittenThenComparedHasZeroError) {
  ScratchFolder dir("limit_golden_roundtrip");
  const std::string ball = (kAssets / "cages" / "ball.obj").string();
  const std::string scene = (kAssets / "ball" / "ball.json").string();
  const std::vector<std::vector<std::string>> runs = {
      {ball, "--samples", "grid:3"},
      {ball, "--samples", "random:500:9"},
      {scene, "--samples", "grid:2", "--frames", "10:20"},
      {scene, "--samples", "vertices:1", "--frames", "15:15"},
  };
  for (const auto& args : runs) {
    SCOPED_TRACE(args[0] + " " + args[2]);
    std::vector<std::string> write = {"limit"};
    write.insert(write.end(), args.begin(), args.end());
    std::vector<std::string> compare = write;
    write.insert(write.end(), {"-o", "golden.csv"});
    compare.insert(compare.end(), {"--expect", "golden.csv", "--report", "r.json"});
    const auto w = runSquashpose(write, dir.path());
    ASSERT_EQ(w.exitCode, 0) << w.err;
    const auto c = runSquashpose(compare, dir.path());
    EXPECT_EQ(c.exitCode, 0) << c.out << c.err;
    EXPECT_NE(c.out.find(": all within tolerance"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("worst position error 0 "), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("worst normal error 0 deg"), std::string::npos) << c.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(dir / "r.json"));
    EXPECT_TRUE(j["passed"].get<bool>());
    EXPECT_EQ(j["worst_position"]["position_error"].get<double>(), 0.0);
  }
}

// A tolerance of -0 is 0, and says so; outputs onto a device or a pipe are
// written into it, the device left a device.
TEST(LimitGolden, MinusZeroToleranceAndOutputsOntoDevices) {
  ScratchFolder dir("limit_golden_devices");
  const std::string ball = (kAssets / "cages" / "ball.obj").string();
  ASSERT_EQ(runSquashpose({"limit", ball, "--samples", "grid:1", "-o", "g.csv"}, dir.path()).exitCode, 0);
  const auto zero = runSquashpose(
      {"limit", ball, "--samples", "grid:1", "--expect", "g.csv", "--tolerance", "-0", "--normal-tolerance", "-0"},
      dir.path());
  EXPECT_EQ(zero.exitCode, 0) << zero.err;
  EXPECT_NE(zero.out.find("(position 0 of the bounding box, normal 0 deg)"), std::string::npos) << zero.out;
  EXPECT_EQ(zero.out.find("-0"), std::string::npos) << zero.out;
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  const auto devNull = runSquashpose({"limit", ball, "--samples", "grid:1", "--expect", "g.csv", "-o", "/dev/null",
                                      "--write-samples", "/dev/null", "--report", "/dev/null"},
                                     dir.path());
  EXPECT_EQ(devNull.exitCode, 0) << devNull.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  ASSERT_EQ(::mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  const std::string expected = slurp(dir / "g.csv");
  std::future<std::string> piped = test::readFifo(dir / "pipe.csv", expected.size());
  const auto fifo = runSquashpose({"limit", ball, "--samples", "grid:1", "-o", "pipe.csv"}, dir.path());
  EXPECT_EQ(fifo.exitCode, 0) << fifo.err;
  EXPECT_EQ(piped.get(), expected);
  EXPECT_TRUE(fs::is_fifo(dir / "pipe.csv"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"g.csv", "pipe.csv"}));
  // /dev/stdout prints, before what the command says about it.
  const auto printed = runSquashpose({"limit", ball, "--samples", "grid:1", "-o", "/dev/stdout"}, dir.path());
  EXPECT_EQ(printed.exitCode, 0) << printed.err;
  EXPECT_EQ(printed.out.substr(0, expected.size()), expected);
  EXPECT_EQ(printed.out.substr(expected.size()), "limit: wrote /dev/stdout: 384 samples\n");
  const auto refined = runSquashpose({"refine", ball, "-o", "/dev/null"}, dir.path());
  EXPECT_EQ(refined.exitCode, 0) << refined.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST(LimitGolden, OneFilePerFrameRoundTrip) {
  ScratchFolder dir("limit_golden_per_frame");
  const std::string scene = (kAssets / "ball" / "ball.json").string();
  const auto w =
      runSquashpose({"limit", scene, "--frames", "14:16", "--samples", "grid:1", "-o", "g/ball_%04d.csv"}, dir.path());
  ASSERT_EQ(w.exitCode, 0) << w.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"g", "g/ball_0014.csv", "g/ball_0015.csv", "g/ball_0016.csv"}));
  // Each file is the plain form of its frame's block.
  const auto blocks = runSquashpose({"limit", scene, "--frames", "15:15", "--samples", "grid:1"}, dir.path());
  EXPECT_EQ("# frame 15\n" + slurp(dir / "g/ball_0015.csv"), blocks.out);
  const auto c = runSquashpose(
      {"limit", scene, "--frames", "14:16", "--samples", "grid:1", "--expect", "g/ball_%04d.csv"}, dir.path());
  EXPECT_EQ(c.exitCode, 0) << c.out << c.err;
}

TEST(LimitGolden, AMovedCageVertexFailsExactlyWhereItReachesAndByFourNinths) {
  ScratchFolder dir("limit_golden_moved_vertex");
  const fs::path ballPath = kAssets / "cages" / "ball.obj";
  const cage::Cage c = cage::loadCage(ballPath.string());
  const int v = regularBallVertex(c);
  ASSERT_GE(v, 0);
  const double dy = 0.01;
  test::writeFileForTest(dir / "moved.obj", movedVertex(slurp(ballPath), v, dy));
  ASSERT_EQ(runSquashpose({"limit", ballPath.string(), "--samples", "grid:3", "-o", "grid.csv"}, dir.path()).exitCode,
            0);
  const auto r = runSquashpose({"limit", "moved.obj", "--samples", "grid:3", "--expect", "grid.csv", "--tolerance",
                                "1e-12", "--relative-to", "absolute", "--report", "r.json"},
                               dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("beyond tolerance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beyond: sample "), std::string::npos) << r.out;
  const Failing failing = failingSamples(dir / "r.json");
  const std::set<int> reach = facesReaching(c, {v});
  EXPECT_EQ(reach.size(), 16u);  // a regular vertex reaches a 4 × 4 block of faces
  EXPECT_EQ(failing.faces, reach);
  EXPECT_EQ(failing.count, 16u * 9u);

  // At the vertex itself the surface moves by the largest value of the bicubic
  // B-spline basis, (2/3)² = 4/9 of the move: a tolerance just above passes.
  ASSERT_EQ(runSquashpose({"limit", ballPath.string(), "--samples", "vertices:2", "-o", "v.csv"}, dir.path()).exitCode,
            0);
  auto compare = [&](double factor) {
    return runSquashpose(
        {"limit", "moved.obj", "--samples", "vertices:2", "--expect", "v.csv", "--relative-to", "absolute",
         "--tolerance", std::to_string(4.0 / 9.0 * dy * factor), "--normal-tolerance", "180"},
        dir.path());
  };
  const auto above = compare(1.0001);
  EXPECT_EQ(above.exitCode, 0) << above.out << above.err;
  const auto below = compare(0.9999);
  EXPECT_EQ(below.exitCode, 1) << below.out << below.err;
  EXPECT_NE(below.out.find(": 1 beyond tolerance"), std::string::npos) << below.out;
}

TEST(LimitGolden, AChangedSigmaFailsOffTheInstanceFramesOnly) {
  ScratchFolder dir("limit_golden_sigma");
  copyBall(dir);
  writeBallScene(dir, "wider.json", [](nlohmann::json& s) { s["layers"][0]["sigma"] = 1.5; });
  ASSERT_EQ(runSquashpose({"limit", "ball.json", "--samples", "grid:1", "-o", "g.csv"}, dir.path()).exitCode, 0);
  const auto r = runSquashpose(
      {"limit", "wider.json", "--samples", "grid:1", "--expect", "g.csv", "--report", "r.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  const Failing failing = failingSamples(dir / "r.json");
  EXPECT_FALSE(failing.frames.empty());
  // λ = 0 interpolates exactly: at the layer's instance frames α picks that
  // instance whatever σ is, so those frames do not move.
  for (int frame : {14, 15, 16, 96}) EXPECT_EQ(failing.frames.count(frame), 0u) << frame;
  EXPECT_NE(r.out.find("over 96 frames"), std::string::npos) << r.out;
}

TEST(LimitGolden, AChangedCreaseSharpnessFailsAroundTheCrease) {
  ScratchFolder dir("limit_golden_crease");
  const fs::path boxPath = kAssets / "cages" / "creased_box.obj";
  const cage::Cage c = cage::loadCage(boxPath.string());
  ASSERT_FALSE(c.creases.empty());
  const cage::EdgeCrease crease = c.creases.front();
  std::string obj = slurp(boxPath);
  const std::string tag = "t crease 2/1/0 " + std::to_string(crease.v0) + " " + std::to_string(crease.v1) + " 10";
  const auto at = obj.find(tag);
  ASSERT_NE(at, std::string::npos) << tag;
  obj.replace(at, tag.size(), tag.substr(0, tag.size() - 2) + "2");
  test::writeFileForTest(dir / "softer.obj", obj);
  // Sharpness 2 keeps the crease sharp for two levels, so the surface rounds
  // within a quarter of a face of the edge: grid:3's points at 1/6 see it
  // (grid:2's at 1/4 lie where the rounding ends, and do not move).
  ASSERT_EQ(runSquashpose({"limit", boxPath.string(), "--samples", "grid:3", "-o", "g.csv"}, dir.path()).exitCode, 0);
  const auto r = runSquashpose(
      {"limit", "softer.obj", "--samples", "grid:3", "--expect", "g.csv", "--report", "r.json"}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  const Failing failing = failingSamples(dir / "r.json");
  const std::set<int> reach = facesReaching(c, {crease.v0, crease.v1});
  for (int f : failing.faces) EXPECT_EQ(reach.count(f), 1u) << "face " << f << " is far from the crease";
  // The faces along the edge itself move.
  for (std::size_t f = 0, at2 = 0; f < c.faceVertexCounts.size(); at2 += c.faceVertexCounts[f], ++f) {
    std::set<int> vs(c.faceVertexIndices.begin() + static_cast<long>(at2),
                     c.faceVertexIndices.begin() + static_cast<long>(at2 + c.faceVertexCounts[f]));
    if (vs.count(crease.v0) && vs.count(crease.v1)) {
      EXPECT_EQ(failing.faces.count(static_cast<int>(f)), 1u) << f;
    }
  }
}

// The OBJ `refine` writes: positions, and which vertices faces use.
struct RefinedObj {
  std::vector<std::array<double, 3>> v;
  std::set<int> used;
};

RefinedObj readRefinedObj(const std::string& text) {
  RefinedObj o;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) {
      std::array<double, 3> p{};
      std::sscanf(line.c_str(), "v %lf %lf %lf", &p[0], &p[1], &p[2]);
      o.v.push_back(p);
    } else if (line.rfind("f ", 0) == 0) {
      std::istringstream words(line.substr(2));
      for (std::string w; words >> w;) o.used.insert(std::stoi(w) - 1);
    }
  }
  return o;
}

TEST(LimitSamples, VerticesAreThePointsRefineLimitWrites) {
  ScratchFolder dir("limit_vertices");
  const std::vector<std::pair<fs::path, std::string>> cages = {
      {kAssets / "cages" / "ball.obj", "catmark"},      {kAssets / "cages" / "creased_box.obj", "catmark"},
      {kAssets / "cages" / "open_cage.obj", "catmark"}, {kAssets / "cages" / "tri_cage.obj", "loop"},
      {kShapes / "catmark_nonquads.obj", "catmark"},    {kShapes / "catmark_hole_test1.obj", "catmark"},
      {kShapes / "catmark_edgenone.obj", "catmark"},    {kShapes / "bilinear_nonquads0.obj", "bilinear"}};
  for (const auto& [cagePath, scheme] : cages) {
    for (int level : {0, 1, 3}) {
      SCOPED_TRACE(cagePath.filename().string() + " level " + std::to_string(level));
      const std::string L = std::to_string(level);
      ASSERT_EQ(runSquashpose({"refine", cagePath.string(), "--scheme", scheme, "--limit", "--level", L, "-o", "r.obj"},
                              dir.path())
                    .exitCode,
                0);
      const auto lim = runSquashpose(
          {"limit", cagePath.string(), "--scheme", scheme, "--samples", "vertices:" + L, "-o", "l.csv"}, dir.path());
      ASSERT_EQ(lim.exitCode, 0) << lim.err;
      const RefinedObj refined = readRefinedObj(slurp(dir / "r.obj"));
      const std::vector<Row> rows = readLimitCsv(slurp(dir / "l.csv"))[-1];
      // Refine also writes the vertices no face uses (around holes); the
      // samples are the others, in the same order.
      ASSERT_EQ(rows.size(), refined.used.size());
      double size = 0;
      for (const auto& p : refined.v) size = std::max({size, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
      std::size_t k = 0;
      for (int v : refined.used) {
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(rows[k].x[c], refined.v[static_cast<std::size_t>(v)][c], 2e-6 * size) << "vertex " << v;
        ++k;
      }
    }
  }
}

TEST(LimitSamples, GeneratedSetsAreDeterministicAndWritten) {
  ScratchFolder dir("limit_sets_deterministic");
  const std::string cagePath = (kShapes / "catmark_nonquads.obj").string();
  for (const std::string set : {"grid:3", "random:200:42", "vertices:2"}) {
    SCOPED_TRACE(set);
    ASSERT_EQ(
        runSquashpose({"limit", cagePath, "--samples", set, "--write-samples", "a.csv", "-o", "a_out.csv"}, dir.path())
            .exitCode,
        0);
    ASSERT_EQ(
        runSquashpose({"limit", cagePath, "--samples", set, "--write-samples", "b.csv", "-o", "b_out.csv"}, dir.path())
            .exitCode,
        0);
    EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
    EXPECT_EQ(slurp(dir / "a_out.csv"), slurp(dir / "b_out.csv"));
    // The written samples, given back as a file, evaluate to the same values.
    const auto again = runSquashpose({"limit", cagePath, "--samples", "a.csv"}, dir.path());
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(again.out, slurp(dir / "a_out.csv"));
    EXPECT_EQ(slurp(dir / "a.csv").rfind("face,u,v\n", 0), 0u);
  }
  const auto other =
      runSquashpose({"limit", cagePath, "--samples", "random:200:43", "--write-samples", "c.csv"}, dir.path());
  ASSERT_EQ(other.exitCode, 0);
  EXPECT_NE(slurp(dir / "c.csv"), slurp(dir / "a.csv"));
}

TEST(LimitSamples, OneSampleIsCountedAsOne) {
  ScratchFolder dir("limit_one_sample");
  const std::string ball = (kAssets / "cages" / "ball.obj").string();
  const auto one = runSquashpose({"limit", ball, "--samples", "random:1:7", "-o", "one.csv"}, dir.path());
  EXPECT_EQ(one.exitCode, 0) << one.err;
  EXPECT_EQ(one.out, "limit: wrote one.csv: 1 sample\n");
}

TEST(LimitSamples, HolesAreLeftOutOfGeneratedSetsAndRefusedInFiles) {
  ScratchFolder dir("limit_holes");
  const std::string holed = (kShapes / "catmark_hole_test1.obj").string();
  const cage::Cage c = cage::loadCage(holed);
  ASSERT_FALSE(c.holes.empty());
  const auto grid = runSquashpose({"limit", holed, "--samples", "grid:2", "--write-samples", "s.csv"}, dir.path());
  ASSERT_EQ(grid.exitCode, 0) << grid.err;
  std::istringstream in(slurp(dir / "s.csv"));
  std::string line;
  std::getline(in, line);
  std::set<int> faces;
  while (std::getline(in, line)) faces.insert(std::stoi(line));
  for (int h : c.holes) EXPECT_EQ(faces.count(h), 0u);
  EXPECT_EQ(faces.size(), static_cast<std::size_t>(c.faceCount()) - c.holes.size());
  test::writeFileForTest(dir / "h.csv", "face,u,v\n0,0.5,0.5\n" + std::to_string(c.holes[0]) + ",0.5,0.5\n");
  const auto r = runSquashpose({"limit", holed, "--samples", "h.csv", "-o", "out.csv"}, dir.path());
  expectInputError(r);
  EXPECT_NE(r.err.find("h.csv:3: face " + std::to_string(c.holes[0]) + " has no limit surface (hole)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

TEST(LimitScene, BadInputExitsTwoAndWritesNothing) {
  ScratchFolder dir("limit_scene_errors");
  const std::string scene = (kAssets / "ball" / "ball.json").string();
  const std::string ball = (kAssets / "cages" / "ball.obj").string();
  ASSERT_EQ(runSquashpose({"limit", ball, "--samples", "grid:1", "-o", "cage_golden.csv"}, dir.path()).exitCode, 0);
  ASSERT_EQ(
      runSquashpose({"limit", scene, "--frames", "1:2", "--samples", "grid:1", "-o", "g.csv"}, dir.path()).exitCode, 0);
  test::writeFileForTest(dir / "empty.csv", "");
  test::writeFileForTest(dir / "header.csv", "face,u,v\n\n");
  const std::vector<std::string> before = dir.entries();
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"limit", scene, "--samples", "grid:1", "--frames", "0:3"}, "outside the shot's frames 1:96"},
      {{"limit", scene, "--samples", "grid:1", "--frames", "5:3"}, "the first frame is after the last"},
      {{"limit", scene, "--samples", "grid:1", "--frames", "a:b"}, "--frames"},
      {{"limit", scene, "--samples", "grid:1", "--scheme", "loop"}, "--scheme is for a cage"},
      {{"limit", ball, "--samples", "grid:1", "--frames", "1:2"}, "--frames is for a scene"},
      {{"limit", ball, "--samples", "grid:0"}, "samples 'grid:0'"},
      {{"limit", ball, "--samples", "random:0:1"}, "samples 'random:0:1'"},
      {{"limit", ball, "--samples", "vertices:7"}, "samples 'vertices:7'"},
      {{"limit", ball, "--samples", "grid:1", "--tolerance", "1e-3"}, "--tolerance needs --expect"},
      {{"limit", ball, "--samples", "grid:1", "--report", "r.json"}, "--report needs --expect"},
      {{"limit", ball, "--samples", "grid:1", "--expect", "cage_golden.csv", "--tolerance", "-1", "--report", "r.json"},
       "--tolerance: expected a number >= 0"},
      {{"limit", ball, "--samples", "grid:1", "--expect", "cage_golden.csv", "--relative-to", "box"}, "bbox|absolute"},
      {{"limit", ball, "--samples", "grid:1", "--expect", "cage_golden.csv", "--normal-tolerance", "360"},
       "--normal-tolerance: expected an angle in degrees, 0..180, got '360'"},
      {{"limit", ball, "--samples", "grid:1", "--expect", "cage_golden.csv", "--normal-tolerance", "nan"},
       "--normal-tolerance: expected an angle in degrees, 0..180, got 'nan'"},
      {{"limit", ball, "--samples", "grid:1", "--expect", "cage_golden.csv", "--tolerance", "0x1p-3"},
       "--tolerance: expected a number >= 0, got '0x1p-3'"},
      {{"limit", ball, "--samples", "empty.csv", "--expect", "cage_golden.csv"}, "empty.csv: no samples"},
      {{"limit", ball, "--samples", "header.csv", "--expect", "cage_golden.csv"}, "header.csv: no samples"},
      {{"limit", ball, "--samples", "random:5000000:1", "--max-memory", "100M"},
       "samples random:5000000:1 (5000000 samples) needs an estimated 1.88 GB of memory, over the limit of 100 MB"},
      {{"limit", ball, "--samples", "grid:114", "--max-memory", "100M"},
       "samples grid:114 (4990464 samples) needs an estimated"},
      {{"limit", scene, "--samples", "grid:20", "--frames", "1:96", "--max-memory", "100M"},
       "the limit at 153600 samples over 96 frames needs an estimated"},
      {{"limit", ball, "--samples", "grid:2", "--expect", "cage_golden.csv", "--report", "r.json"},
       "cage_golden.csv: the golden has 384 rows, but the samples grid:2 are 1536"},
      {{"limit", scene, "--frames", "1:3", "--samples", "grid:1", "--expect", "g.csv", "-o", "new.csv"},
       "g.csv: 2 frame block(s), but 3 frame(s) are compared"},
      {{"limit", scene, "--frames", "1:2", "--samples", "grid:1", "--expect", "cage_golden.csv"},
       "cage_golden.csv: holds a cage's values where a scene's frames are compared"},
      {{"limit", scene, "--frames", "1:2", "--samples", "grid:1", "--expect", "missing_%04d.csv"}, "missing_0001.csv"},
      {{"limit", ball, "--samples", "grid:1", "-o", "per_frame_%04d.csv"}, "a file per frame is for a scene's frames"},
      {{"limit", scene, "--samples", "grid:1", "--frames", "1:1", "-o", "bad_%s.csv"}, "one frame field"},
  };
  for (const auto& [args, expected] : bad) {
    SCOPED_TRACE(expected);
    const auto r = runSquashpose(args, dir.path());
    expectInputError(r);
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  EXPECT_EQ(dir.entries(), before);
}

TEST(LimitScene, AnInstanceFrameIsTheLimitSurfaceOfItsSculpt) {
  ScratchFolder dir("limit_scene_instances");
  copyBall(dir);
  // One layer with λ = 0: at an instance's frame the weights pick that
  // instance alone, so the deformed cage is the sculpt, moved by the object's
  // translation at that frame (a key of the scene: 14, 15, 16 and 96).
  writeBallScene(dir, "one_layer.json", [](nlohmann::json& s) { s["layers"].erase(1); });
  const std::map<int, std::pair<std::string, std::array<double, 3>>> instances = {
      {14, {"ball_stretch_before.obj", {0.65, 0.479922, 0}}},
      {15, {"ball_squash.obj", {0.7, 0.25, 0}}},
      {16, {"ball_stretch_after.obj", {0.7375, 0.394766, 0}}},
      {96, {"ball.obj", {1.995947, 0.25, 0}}},  // the null instance: the rest cage
  };
  for (const auto& [frame, instance] : instances) {
    SCOPED_TRACE(frame);
    const std::string f = std::to_string(frame);
    const auto shot =
        runSquashpose({"limit", "one_layer.json", "--frames", f + ":" + f, "--samples", "grid:3"}, dir.path());
    ASSERT_EQ(shot.exitCode, 0) << shot.err;
    const auto sculpt = runSquashpose({"limit", instance.first, "--samples", "grid:3"}, dir.path());
    ASSERT_EQ(sculpt.exitCode, 0) << sculpt.err;
    const std::vector<Row> deformed = readLimitCsv(shot.out)[frame];
    const std::vector<Row> expected = readLimitCsv(sculpt.out)[-1];
    ASSERT_EQ(deformed.size(), expected.size());
    ASSERT_EQ(deformed.size(), 384u * 9u);
    double worst = 0, worstNormal = 0;
    for (std::size_t i = 0; i < deformed.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(deformed[i].x[c] - (expected[i].x[c] + instance.second[c])));
        worstNormal = std::max(worstNormal, std::abs(deformed[i].n[c] - expected[i].n[c]));
      }
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worstNormal, 1e-12);
  }
}

TEST(LimitScene, FramesAreTheSurfaceTheBakeWrites) {
  ScratchFolder dir("limit_scene_bake");
  const std::string scene = (kAssets / "ball" / "ball.json").string();
  ASSERT_EQ(runSquashpose({"bake", scene, "--formats", "obj", "--level", "1", "--limit", "--frames", "18:19", "-o",
                           "bake", "--quiet"},
                          dir.path())
                .exitCode,
            0);
  const auto lim = runSquashpose({"limit", scene, "--frames", "18:19", "--samples", "vertices:1"}, dir.path());
  ASSERT_EQ(lim.exitCode, 0) << lim.err;
  const auto blocks = readLimitCsv(lim.out);
  ASSERT_EQ(blocks.size(), 2u);
  for (int frame : {18, 19}) {
    SCOPED_TRACE(frame);
    const RefinedObj baked = readRefinedObj(slurp(dir / ("bake/ball_00" + std::to_string(frame) + ".obj")));
    const std::vector<Row>& rows = blocks.at(frame);
    ASSERT_EQ(rows.size(), baked.v.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(rows[i].x[c], baked.v[i][c], 1e-5) << i;  // float OBJ of a unit ball
  }
}

}  // namespace
}  // namespace squashpose
