// Skinning against an independent route: Blender's own glTF importer
// (armature, skin, shape keys, node animation) evaluated at every frame of a
// clip equals the Rig's undeformed cage to 1e-5 of the frame's bounding box,
// for the Khronos samples' clips and for a file built here with CUBICSPLINE
// joints and morph weights under a scaled, rotated parent node. Blender keeps
// the file's split vertices, so the two are compared as point sets (every
// vertex of each within the tolerance of the other's nearest). Skips when
// Blender is not installed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <climits>
#include <map>
#include <unistd.h>

#include "cli/test_bake_support.h"
#include "deformer/rig.h"
#include "support/gltf_builder.h"

namespace sp = squashpose;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const fs::path kSamples = fs::path(SQUASHPOSE_SOURCE_DIR) / "tests" / "data" / "gltf-samples";

/// A fresh folder for one test, removed afterwards.
class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : path_(fs::temp_directory_path() / ("squashpose_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

bool haveBlender() { return sp::test::runShell("command -v blender > /dev/null 2>&1") == 0; }

using Frames = std::map<int, std::vector<Eigen::Vector3d>>;

Frames blenderFrames(const fs::path& file, const std::string& clip, sp::scene::FrameRange range,
                     const fs::path& scratch) {
  const fs::path csv = scratch / ("frames_" + clip + ".csv");
  const fs::path log = scratch / ("frames_" + clip + ".log");
  const std::string script = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/tools/blender_gltf_frames.py";
  const std::string command = "blender -b --factory-startup --python-exit-code 1 --python " +
                              sp::test::shellQuote(script) + " -- " + sp::test::shellQuote(file.string()) + " " +
                              sp::test::shellQuote(clip) + " 24 " + std::to_string(range.first) + ":" +
                              std::to_string(range.last) + " " + sp::test::shellQuote(csv.string()) + " > " +
                              sp::test::shellQuote(log.string()) + " 2>&1";
  EXPECT_EQ(sp::test::runShell(command), 0) << sp::test::fileBytes(log);
  Frames frames;
  std::ifstream in(csv);
  std::string line;
  int frame = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# frame=", 0) == 0) {
      frame = std::stoi(line.substr(8));
      continue;
    }
    Eigen::Vector3d v;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &v.x(), &v.y(), &v.z()) == 3) frames[frame].push_back(v);
  }
  return frames;
}

double nearest(const Eigen::Vector3d& p, const sp::cage::Points3d& set) {
  return (set.rowwise() - p.transpose()).rowwise().norm().minCoeff();
}

/// The largest distance, relative to the frame's bounding-box diagonal, from
/// any point of either set to the other set, over every frame of the clip.
double worstRelativeDistance(const fs::path& file, const std::string& clip, sp::scene::FrameRange range,
                             const fs::path& scratch) {
  sp::scene::Scene s;
  auto character = std::make_shared<sp::cage::GltfCharacter>(sp::cage::loadGltf(file.string()));
  s.cage = character->cage;
  s.animation.gltf.clip = clip;
  s.animation.gltf.character = character;
  s.animation.range = range;
  s.animation.fps = 24;
  sp::deformer::RigOptions options;
  options.buildRefiner = false;
  const sp::deformer::Rig rig = sp::deformer::Rig::compile(s, options);
  const Frames blender = blenderFrames(file, clip, range, scratch);
  EXPECT_EQ(static_cast<int>(blender.size()), range.count());
  double worst = 0;
  sp::cage::Points3d cage(s.cage.vertexCount(), 3);
  for (const auto& [frame, points] : blender) {
    rig.evaluateUndeformedCage(frame, cage);
    EXPECT_EQ(points.size(), character->cageVertexOfFileVertex.size());
    const double diagonal = (cage.colwise().maxCoeff() - cage.colwise().minCoeff()).norm();
    sp::cage::Points3d theirs(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i) theirs.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    for (const Eigen::Vector3d& p : points) worst = std::max(worst, nearest(p, cage) / diagonal);
    for (Eigen::Index v = 0; v < cage.rows(); ++v)
      worst = std::max(worst, nearest(cage.row(v).transpose(), theirs) / diagonal);
  }
  return worst;
}

/// A box column (3 rings of 4 vertices) skinned to two joints, with one morph
/// target, under a scaled, rotated parent node; CUBICSPLINE joint rotation and
/// translation, CUBICSPLINE morph weights, keys at 0, 0.5 and 1 s (frames
/// between keys are sampled too).
sp::test::GltfBuilder cubicColumn() {
  sp::test::GltfBuilder b;
  std::vector<float> p;
  for (int r = 0; r < 3; ++r)
    for (auto [x, z] : {std::pair{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}})
      p.insert(p.end(), {x, static_cast<float>(r), z});
  std::vector<std::uint16_t> t;
  auto quad = [&](int a, int b2, int c, int d) {
    t.insert(t.end(), {std::uint16_t(a), std::uint16_t(b2), std::uint16_t(c), std::uint16_t(a), std::uint16_t(c),
                       std::uint16_t(d)});
  };
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < 4; ++i) quad(4 * r + i, 4 * r + (i + 1) % 4, 4 * (r + 1) + (i + 1) % 4, 4 * (r + 1) + i);
  quad(3, 2, 1, 0);
  quad(8, 9, 10, 11);
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 4; ++i) {
      joints.insert(joints.end(), {0, 1, 0, 0});
      const float w1 = r == 0 ? 0.0f : r == 1 ? 0.5f : 1.0f;
      weights.insert(weights.end(), {1 - w1, w1, 0, 0});
    }
  std::vector<float> morph(36, 0.0f);
  for (int i = 8; i < 12; ++i) morph[3 * i] = p[3 * i] * 0.6f;  // the top ring widens in x
  const int position = b.floats(p, "VEC3");
  const int indices = b.ushorts(t, "SCALAR");
  const int j = b.ubytes(joints, "VEC4");
  const int w = b.floats(weights, "VEC4");
  const int target = b.floats(morph, "VEC3");
  b.doc["meshes"] = Json::array(
      {{{"name", "column"},
        {"weights", {0.0}},
        {"primitives", Json::array({{{"attributes", {{"POSITION", position}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}},
                                     {"indices", indices},
                                     {"targets", Json::array({{{"POSITION", target}}})}}})}}});
  // Parent: translated, rotated 30° about x, scaled (1.5, 0.8, 1.2); joints at y = 0 and y = 1 below it.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitX()));
  const Eigen::Affine3d parent =
      Eigen::Translation3d(0.3, -0.2, 0.5) * tilt * Eigen::Scaling(Eigen::Vector3d(1.5, 0.8, 1.2));
  const Eigen::Affine3d joint0 = parent;
  const Eigen::Affine3d joint1 = parent * Eigen::Translation3d(0, 1, 0);
  std::vector<float> ibm;
  for (const Eigen::Affine3d& m : {joint0, joint1}) {
    const Eigen::Matrix4d inverse = m.matrix().inverse();
    for (int c = 0; c < 16; ++c) ibm.push_back(static_cast<float>(inverse(c % 4, c / 4)));
  }
  b.doc["nodes"] = Json::array({{{"name", "column"}, {"mesh", 0}, {"skin", 0}},
                                {{"name", "rig"},
                                 {"children", {2}},
                                 {"translation", {0.3, -0.2, 0.5}},
                                 {"rotation", {tilt.x(), tilt.y(), tilt.z(), tilt.w()}},
                                 {"scale", {1.5, 0.8, 1.2}}},
                                {{"name", "lower"}, {"children", {3}}},
                                {{"name", "upper"}, {"translation", {0, 1, 0}}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  b.doc["scene"] = 0;
  b.doc["skins"] = Json::array({{{"joints", {2, 3}}, {"inverseBindMatrices", b.floats(ibm, "MAT4")}}});
  const int times = b.floats({0, 0.5f, 1}, "SCALAR");
  const double s = std::sin(M_PI / 8), c = std::cos(M_PI / 8);
  // Per key: in-tangent, value, out-tangent.
  const int rotation =
      b.floats({0,        0,        0, 0, 0,    0,     0, 1, 0,     0, 0.8f, 0, 0, 0, 0.3f, -0.1f, 0, 0,
                float(s), float(c), 0, 0, 0.3f, -0.1f, 0, 0, -0.5f, 0, 0,    0, 0, 1, 0,    0,     0, 0},
               "VEC4");
  const int translation = b.floats(
      {0, 0, 0, 0, 0, 0, 0.4f, 0.6f, 0, 0, 0, 0, 0.1f, 0.3f, 0, -0.5f, 0, 0.2f, 0.3f, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
  const int morphWeights = b.floats({0, 0, 1.5f, 0, 1, -2, 0, 0, 0}, "SCALAR");
  b.doc["animations"] = Json::array(
      {{{"name", "bend"},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 3}, {"path", "rotation"}}}},
                                  {{"sampler", 1}, {"target", {{"node", 2}, {"path", "translation"}}}},
                                  {{"sampler", 2}, {"target", {{"node", 0}, {"path", "weights"}}}}})},
        {"samplers", Json::array({{{"input", times}, {"output", rotation}, {"interpolation", "CUBICSPLINE"}},
                                  {{"input", times}, {"output", translation}, {"interpolation", "CUBICSPLINE"}},
                                  {{"input", times}, {"output", morphWeights}, {"interpolation", "CUBICSPLINE"}}})}}});
  return b;
}

TEST(GltfBlender, TheSamplesClipsSkinAsBlendersImporterSkinsThem) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed";
  Scratch scratch("gltf_blender_samples");
  const double rigged =
      worstRelativeDistance(kSamples / "RiggedSimple" / "RiggedSimple.gltf", "0", {1, 51}, scratch.path());
  EXPECT_LT(rigged, 1e-5);
  for (const auto& [clip, frames] : {std::pair{"Survey", 83}, {"Walk", 18}, {"Run", 29}}) {
    const double fox = worstRelativeDistance(kSamples / "Fox" / "Fox.gltf", clip, {1, frames}, scratch.path());
    EXPECT_LT(fox, 1e-5) << clip;
    std::printf("Fox %s: largest distance to Blender %.3g of the bounding box\n", clip, fox);
  }
  std::printf("RiggedSimple: largest distance to Blender %.3g of the bounding box\n", rigged);
}

TEST(GltfBlender, CubicSplineJointsAndMorphWeightsUnderAScaledRotatedParent) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed";
  Scratch scratch("gltf_blender_cubic");
  const fs::path file = scratch.path() / "column.gltf";
  sp::test::GltfBuilder::write(file.string(), cubicColumn().gltfText());
  const double worst = worstRelativeDistance(file, "bend", {1, 25}, scratch.path());
  EXPECT_LT(worst, 1e-5);
  std::printf("CUBICSPLINE column: largest distance to Blender %.3g of the bounding box\n", worst);
}

/// The vertices of an OBJ frame squashpose baked, in file order.
std::vector<Eigen::Vector3d> objVertices(const fs::path& file) {
  std::vector<Eigen::Vector3d> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    Eigen::Vector3d v;
    if (std::sscanf(line.c_str(), "v %lf %lf %lf", &v.x(), &v.y(), &v.z()) == 3) out.push_back(v);
  }
  return out;
}

/// How far Blender's import of a rigged GLB is from the OBJ frames of the
/// same bake: per frame, each vertex against the OBJ's same vertex, relative
/// to the frame's bounding-box diagonal.
struct Agreement {
  double worst = 0.0;   ///< over every vertex of every frame
  double median = 0.0;  ///< of every vertex of every frame
  int frames = 0;
};

/// Bakes `scene` to GLB and OBJ with `flags` (level, limit, clip) into
/// scratch/`name`, imports the GLB into Blender (armature, skin, shape keys)
/// and measures it against the OBJ frames at every baked frame.
Agreement rigAgainstObj(const fs::path& scene, const std::string& clip, std::vector<std::string> flags,
                        const std::string& name, const fs::path& scratch) {
  const fs::path out = scratch / name;
  std::vector<std::string> args = {"bake", scene.string(), "--formats",  "glb,obj", "--name",
                                   "shot", "-o",           out.string(), "--quiet"};
  args.insert(args.end(), flags.begin(), flags.end());
  const auto bake = sp::test::runCli(args);
  EXPECT_EQ(bake.exitCode, 0) << bake.err;
  int first = INT_MAX, last = INT_MIN;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".obj") {
      const int frame = std::stoi(entry.path().stem().string().substr(5));
      first = std::min(first, frame);
      last = std::max(last, frame);
    }
  const Frames blender = blenderFrames(out / "shot.glb", clip, {first, last}, scratch);
  Agreement a;
  std::vector<double> all;
  for (const auto& [frame, points] : blender) {
    char file[32];
    std::snprintf(file, sizeof file, "shot_%04d.obj", frame);
    const std::vector<Eigen::Vector3d> obj = objVertices(out / file);
    EXPECT_EQ(points.size(), obj.size()) << frame;
    if (points.size() != obj.size() || obj.empty()) continue;
    Eigen::Vector3d lo = obj[0], hi = obj[0];
    for (const Eigen::Vector3d& p : obj) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double diagonal = (hi - lo).norm();
    for (std::size_t v = 0; v < obj.size(); ++v) all.push_back((points[v] - obj[v]).norm() / diagonal);
    ++a.frames;
  }
  EXPECT_EQ(a.frames, last - first + 1);
  if (all.empty()) return a;
  std::sort(all.begin(), all.end());
  a.worst = all.back();
  a.median = all[all.size() / 2];
  std::printf(
      "%s: Blender's import of the GLB against the OBJ frames, %d frames: largest %.3g, median %.3g of "
      "the bounding box\n",
      name.c_str(), a.frames, a.worst, a.median);
  return a;
}

// The GLB that keeps the rig, as an engine plays it: Blender's importer
// (armature from the skin, shape keys from the morph targets, their weights
// animated) against squashpose's OBJ frames of the same bake. At level 0 the
// two are one computation (morph targets before skinning, as the Rig adds
// bind-space deltas) and agree to float precision. With refinement the GLB
// skins refined vertices with refined weights, the OBJ refines the skinned
// cage: not the same surface where the weights vary across a bent joint, by
// what docs/bake.md reports.
TEST(GltfBlender, TheRiggedGlbPlaysAsTheObjFramesOfItsBake) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed";
  Scratch scratch("gltf_blender_rig");
  const fs::path fox = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets" / "fox" / "fox.json";
  EXPECT_LT(rigAgainstObj(fox, "Walk", {"--level", "0", "--no-limit"}, "fox-walk-level0", scratch.path()).worst, 1e-5);
  EXPECT_LT(rigAgainstObj(fox, "Run", {"--clip", "Run", "--level", "0", "--no-limit"}, "fox-run-level0", scratch.path())
                .worst,
            1e-5);
  const Agreement level2 =
      rigAgainstObj(fox, "Walk", {"--level", "2", "--no-limit"}, "fox-walk-level2", scratch.path());
  EXPECT_LT(level2.worst, 0.035);  // measured 0.029 (docs/bake.md)
  EXPECT_LT(level2.median, 0.003);
  EXPECT_GT(level2.worst, 1e-4);  // refinement and skinning do not commute: if they agreed, this test measures nothing

  // RiggedSimple: a root given by a matrix, an unnamed clip.
  const fs::path rigged = scratch.path() / "rigged.json";
  ASSERT_EQ(
      sp::test::runCli({"init", (kSamples / "RiggedSimple" / "RiggedSimple.gltf").string(), "-o", rigged.string()})
          .exitCode,
      0);
  EXPECT_LT(rigAgainstObj(rigged, "0", {"--level", "0", "--no-limit"}, "rigged-level0", scratch.path()).worst, 1e-5);

  // The CUBICSPLINE column: the character's own morph target and its weights
  // carried with the squash targets, under a scaled, rotated parent.
  const fs::path column = scratch.path() / "column.gltf";
  sp::test::GltfBuilder::write(column.string(), cubicColumn().gltfText());
  const auto init = sp::test::runCli({"init", column.string(), "--clip", "bend"});
  ASSERT_EQ(init.exitCode, 0) << init.err;
  const fs::path columnScene = scratch.path() / "column.json";
  EXPECT_LT(rigAgainstObj(columnScene, "bend", {"--level", "0", "--no-limit"}, "column-level0", scratch.path()).worst,
            1e-5);
  // A 45° bend over one cage span, weights 0, 0.5, 1 on its three rings:
  // refinement and skinning part the most here (measured 0.082, docs/bake.md).
  const Agreement columnLevel2 =
      rigAgainstObj(columnScene, "bend", {"--level", "2", "--no-limit"}, "column-level2", scratch.path());
  EXPECT_LT(columnLevel2.worst, 0.1);
  EXPECT_GT(columnLevel2.worst, 1e-4);
}

}  // namespace
