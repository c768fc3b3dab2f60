// glTF animation as the pose source: the samplers against the specification's
// closed forms, the node hierarchy against matrices built here, skinning at
// the bind pose, a glTF scene's Rig (base cages, joint tracker), and sculpts
// stored in bind space (exact at their frame, carried by the bones elsewhere).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "base/error.h"
#include "deformer/rig.h"
#include "deformer/skinning.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"
#include "scene/scene_validation.h"
#include "scene/starter_scene.h"
#include "support/gltf_builder.h"

namespace squashpose::deformer {
namespace {

using cage::GltfChannel;
using cage::GltfChannelPath;
using cage::GltfInterpolation;
using Json = nlohmann::json;
using test::GltfBuilder;

RigOptions cageOnly() {
  RigOptions o;
  o.buildRefiner = false;
  return o;
}

const std::string kSamples = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/data/gltf-samples/";

GltfChannel channel(GltfChannelPath path, GltfInterpolation interpolation, std::vector<double> times,
                    std::vector<double> values) {
  GltfChannel c;
  c.path = path;
  c.interpolation = interpolation;
  c.times = std::move(times);
  c.values = std::move(values);
  c.width = path == GltfChannelPath::Rotation ? 4 : 3;
  return c;
}

TEST(GltfSampler, LinearAndStepHoldTheEndsAndInterpolateBetween) {
  const GltfChannel linear =
      channel(GltfChannelPath::Translation, GltfInterpolation::Linear, {1, 2}, {0, 0, 0, 2, 4, 6});
  double v[3];
  sampleGltfChannel(linear, 1.25, v);
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_DOUBLE_EQ(v[2], 1.5);
  sampleGltfChannel(linear, 0.0, v);  // before the first key: the first value
  EXPECT_EQ(v[1], 0.0);
  sampleGltfChannel(linear, 9.0, v);  // after the last: the last
  EXPECT_EQ(v[1], 4.0);
  GltfChannel step = linear;
  step.interpolation = GltfInterpolation::Step;
  sampleGltfChannel(step, 1.99, v);
  EXPECT_EQ(v[2], 0.0);
}

TEST(GltfSampler, LinearRotationsSlerpAlongTheShorterArc) {
  const double h = std::sqrt(0.5);
  // Identity to 90° about z; the second key written negated (the same rotation).
  const GltfChannel r =
      channel(GltfChannelPath::Rotation, GltfInterpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, -h, -h});
  double q[4];
  sampleGltfChannel(r, 0.5, q);  // 45° about z: (0, 0, sin 22.5°, cos 22.5°), up to sign
  const double sign = q[3] < 0 ? -1 : 1;
  EXPECT_NEAR(sign * q[2], std::sin(M_PI / 8), 1e-15);
  EXPECT_NEAR(sign * q[3], std::cos(M_PI / 8), 1e-15);
  sampleGltfChannel(r, 0.25, q);  // a quarter of the angle, not of the chord
  EXPECT_NEAR(std::abs(q[2]), std::sin(M_PI / 16), 1e-15);
}

TEST(GltfSampler, CubicSplineIsTheSpecificationsHermiteWithTangentsScaledByTheInterval) {
  // Keys at t = 0 and 2 (td = 2), values 1 and 3, out-tangent of key 0 = 5,
  // in-tangent of key 1 = -1; layout per key: in, value, out (each VEC3).
  GltfChannel c = channel(GltfChannelPath::Translation, GltfInterpolation::CubicSpline, {0, 2},
                          {9, 9, 9, 1, 1, 1, 5, 5, 5, -1, -1, -1, 3, 3, 3, 9, 9, 9});
  for (double s : {0.0, 0.25, 0.5, 0.9}) {
    const double s2 = s * s, s3 = s2 * s;
    const double expected =
        (2 * s3 - 3 * s2 + 1) * 1 + 2 * (s3 - 2 * s2 + s) * 5 + (-2 * s3 + 3 * s2) * 3 + 2 * (s3 - s2) * -1;
    double v[3];
    sampleGltfChannel(c, 2 * s, v);
    EXPECT_NEAR(v[0], expected, 1e-14) << s;
  }
  double v[3];
  sampleGltfChannel(c, 5, v);
  EXPECT_EQ(v[0], 3.0);  // the value, not a tangent
  GltfChannel r = channel(GltfChannelPath::Rotation, GltfInterpolation::CubicSpline, {0, 1},
                          {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0});
  double q[4];
  sampleGltfChannel(r, 0.5, q);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);  // normalised
}

/// A tetrahedron on a child node under a scaled, rotated, translated parent.
GltfBuilder nestedTetra() {
  GltfBuilder b;
  const int p = b.floats(test::tetraCorners(), "VEC3");
  const int t = b.ushorts(test::tetraTriangles(), "SCALAR");
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", p}}}, {"indices", t}}})}}});
  const double h = std::sqrt(0.5);
  b.doc["nodes"] =
      Json::array({{{"children", {1}}, {"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {2, 3, 0.5}}},
                   {{"mesh", 0}, {"translation", {0, 0, 1}}}});
  return b;
}

TEST(GltfSkinning, AMeshUnderAScaledRotatedParentIsPlacedByTheWholeHierarchy) {
  const cage::GltfCharacter c = cage::parseGltf(nestedTetra().gltfText(), false, "t.gltf", "");
  Points3d placed;
  skinGltfCage(c, sampleGltfPose(c, -1, 0), placed, nullptr);
  const Eigen::Affine3d parent = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
                                 Eigen::Scaling(Eigen::Vector3d(2, 3, 0.5));
  const Eigen::Affine3d world = parent * Eigen::Translation3d(0, 0, 1);
  for (int v = 0; v < 4; ++v) {
    const Eigen::Vector3d expected = world * c.cage.restPositions.row(v).transpose();
    EXPECT_LT((placed.row(v).transpose() - expected).norm(), 1e-14) << v;
  }
}

TEST(GltfSkinning, RiggedSimpleAtItsBindPoseIsItsMesh) {
  // The file's rest TRS is its bind pose, so G_j · IBM_j is the mesh node's
  // global transform (the root's matrix here) and the skinned mesh is the mesh placed by it.
  const cage::GltfCharacter c = cage::loadGltf(kSamples + "RiggedSimple/RiggedSimple.gltf");
  Points3d skinned;
  skinGltfCage(c, sampleGltfPose(c, -1, 0), skinned, nullptr);
  const cage::GltfNode& root = c.nodes[0];
  ASSERT_TRUE(root.matrix.has_value());
  ASSERT_EQ(c.nodes[c.meshNode].parent, 0);
  const Eigen::Affine3d placed(*root.matrix);
  for (int v = 0; v < c.cage.vertexCount(); ++v)
    EXPECT_LT((skinned.row(v).transpose() - placed * c.cage.restPositions.row(v).transpose()).norm(), 1e-5) << v;
}

scene::Scene foxScene(const std::string& clip, scene::FrameRange range) {
  scene::Scene s;
  auto fox = std::make_shared<cage::GltfCharacter>(cage::loadGltf(kSamples + "Fox/Fox.gltf"));
  s.cage = fox->cage;
  s.animation.gltf.clip = clip;
  s.animation.gltf.character = fox;
  s.animation.range = range;
  s.animation.fps = 24;
  s.output.level = 0;
  return s;
}

TEST(GltfRig, TheFoxsWalkIsTheBaseCageAndItsHipsATracker) {
  scene::Scene s = foxScene("Walk", {1, 18});
  scene::Layer layer;
  layer.name = "hips";
  layer.poseSpace.tracker.kind = scene::TrackerKind::Joint;
  layer.poseSpace.tracker.joint = "b_Hip_01";
  layer.poseSpace.features = {scene::Feature{scene::FeatureKind::Position, {false, true, false}, ""}};
  s.layers.push_back(layer);
  const Rig rig = Rig::compile(s, cageOnly());
  ASSERT_TRUE(rig.hasPerVertexAnimation());
  ASSERT_TRUE(rig.hasBindSpace());
  // The hips go up and down over a walk: the tracker's height is not constant.
  const Trajectory& hips = rig.trackerPath(0);
  EXPECT_GT(hips.col(1).maxCoeff() - hips.col(1).minCoeff(), 0.5);
  // Frame 1 is the clip's first key; the cage moves between frames.
  EXPECT_GT((rig.baseCage(1) - rig.baseCage(7)).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_GT((rig.baseCage(1) - s.cage.restPositions).cwiseAbs().maxCoeff(), 0.0);
}

/// Vertices that only one joint moves (weight 1), with that joint.
std::vector<std::pair<int, int>> rigidVertices(const cage::GltfCharacter& c) {
  std::vector<std::pair<int, int>> out;
  for (int v = 0; v < c.cage.vertexCount(); ++v)
    if (c.skin.offsets[v + 1] - c.skin.offsets[v] == 1) out.push_back({v, c.skin.joints[c.skin.offsets[v]]});
  return out;
}

TEST(GltfRig, ASculptIsExactAtItsFrameAndRidesItsBoneElsewhere) {
  scene::Scene s = foxScene("Walk", {1, 18});
  const cage::GltfCharacter& fox = *s.animation.gltf.character;
  scene::Layer layer;
  layer.name = "squash";
  layer.poseSpace.tracker.kind = scene::TrackerKind::Joint;
  layer.poseSpace.tracker.joint = "b_Hip_01";
  layer.poseSpace.features = {scene::Feature{scene::FeatureKind::Position, {false, true, false}, ""}};
  layer.poseSpace.normalisation = scene::Normalisation::None;
  layer.sigma = 1e-3;  // so narrow that frame 12's weight of the sculpt is 0 to double precision
  const Rig plain = Rig::compile(s, cageOnly());
  scene::PoseInstance sculpt;
  sculpt.name = "s";
  sculpt.frame = 5;
  sculpt.kind = scene::InstanceShape::Sculpt;
  sculpt.shape = plain.baseCage(5);
  const Eigen::RowVector3d offset(0.3, -0.2, 0.1);
  for (int v = 0; v < fox.cage.vertexCount(); ++v) sculpt.shape.row(v) += offset;
  layer.instances = {sculpt};
  s.layers.push_back(layer);
  const Rig rig = Rig::compile(s, cageOnly());
  auto ws = rig.makeWorkspace();
  Points3d cage(fox.cage.vertexCount(), 3);
  rig.evaluateCage(5, *ws, cage);
  EXPECT_LT((cage - sculpt.shape).cwiseAbs().maxCoeff(), 1e-12 * sculpt.shape.cwiseAbs().maxCoeff());

  // Elsewhere the bind-space delta of a vertex one joint moves is that joint's
  // linear map at the frame times its inverse at the sculpt's frame, times the
  // offset: computed here from the joint matrices, not the blended maps.
  const Eigen::VectorXd weightAt12 = [&] {
    Eigen::VectorXd a(1);
    rig.alphas(0, 12, a);
    return a;
  }();
  auto jointLinear = [&](int joint, int frame) {
    const GltfPose pose = sampleGltfPose(fox, 1, (frame - 1) / 24.0);
    return Eigen::Matrix3d((pose.world[fox.jointNodes[joint]] * fox.inverseBindMatrices[joint]).block<3, 3>(0, 0));
  };
  rig.evaluateCage(12, *ws, cage);
  const auto rigid = rigidVertices(fox);
  ASSERT_FALSE(rigid.empty());
  for (const auto& [v, joint] : rigid) {
    const Eigen::Vector3d expected = rig.baseCage(12).row(v).transpose() + weightAt12[0] * jointLinear(joint, 12) *
                                                                               jointLinear(joint, 5).inverse() *
                                                                               offset.transpose();
    EXPECT_LT((cage.row(v).transpose() - expected).norm(), 1e-9) << v;
  }
}

TEST(GltfRig, ASculptWhereTheSkinFlattensSpaceIsRefusedNamingTheVertices) {
  // A tetrahedron bound to one joint whose scale goes to 0 at t = 1 s (frame 25).
  GltfBuilder b;
  const int p = b.floats(test::tetraCorners(), "VEC3");
  const int t = b.ushorts(test::tetraTriangles(), "SCALAR");
  const int j = b.ubytes(std::vector<std::uint8_t>(16, 0), "VEC4");
  const int w = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.doc["meshes"] = Json::array(
      {{{"primitives",
         Json::array({{{"attributes", {{"POSITION", p}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}, {"indices", t}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}, {"skin", 0}}, Json::object()});
  b.doc["skins"] = Json::array({{{"joints", {1}}}});
  const int times = b.floats({0, 1}, "SCALAR");
  const int scales = b.floats({1, 1, 1, 0, 0, 0}, "VEC3");
  b.doc["animations"] =
      Json::array({{{"name", "shrink"},
                    {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "scale"}}}}})},
                    {"samplers", Json::array({{{"input", times}, {"output", scales}}})}}});
  scene::Scene s;
  auto character = std::make_shared<cage::GltfCharacter>(cage::parseGltf(b.gltfText(), false, "t.gltf", ""));
  s.cage = character->cage;
  s.animation.gltf = {"", "shrink", "", character};
  s.animation.range = {1, 25};
  scene::Layer layer;
  layer.name = "l";
  layer.poseSpace.features = {scene::Feature{scene::FeatureKind::Position, {true, true, true}, ""}};
  scene::PoseInstance sculpt;
  sculpt.name = "flat";
  sculpt.frame = 25;
  sculpt.kind = scene::InstanceShape::Sculpt;
  sculpt.shape = Points3d::Constant(4, 3, 0.5);
  layer.instances = {sculpt};
  s.layers.push_back(layer);
  try {
    Rig::compile(s, cageOnly());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "instances[0] \"flat\": at frame 25 the skinning of 4 sculpted vertices (0, 1, 2, 3)"),
              std::string::npos)
        << e.what();
  }
  s.layers[0].instances[0].frame = 13;  // half scale: invertible
  EXPECT_NO_THROW(Rig::compile(s, cageOnly()));
}

TEST(GltfScene, AGltfCageWithMeshClipAndJointTrackerReadsAndWritesBack) {
  const std::string text = R"({"squashpose": 1, "cage": ")" + kSamples + R"(Fox/Fox.gltf", "mesh": "fox1",
    "animation": {"fps": 24, "frames": [1, 18], "clip": "Walk"},
    "layers": [{"name": "l", "pose": {"tracker": {"joint": "b_Hip_01"}, "features": [{"type": "position", "mask": "y"}]}}]})";
  const scene::Scene s = scene::parseScene(text, "/tmp/fox.json");
  ASSERT_FALSE(s.animation.gltf.empty());
  EXPECT_EQ(s.cage.vertexCount(), 290);
  EXPECT_EQ(s.animation.gltf.clip, "Walk");
  EXPECT_EQ(s.layers[0].poseSpace.tracker.kind, scene::TrackerKind::Joint);
  const std::string written = scene::sceneToJson(s);
  EXPECT_NE(written.find(R"("mesh": "fox1")"), std::string::npos) << written;
  EXPECT_NE(written.find(R"("clip": "Walk")"), std::string::npos) << written;
  EXPECT_NE(written.find(R"("joint": "b_Hip_01")"), std::string::npos) << written;

  auto errorOf = [&](std::string bad) {
    try {
      scene::parseScene(bad, "/tmp/fox.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string unknownClip = text;
  unknownClip.replace(unknownClip.find("\"Walk\""), 6, "\"Trot\"");
  EXPECT_NE(errorOf(unknownClip).find("animation.clip: " + kSamples + "Fox/Fox.gltf: animations: no clip named 'Trot'"),
            std::string::npos)
      << errorOf(unknownClip);
  std::string unknownJoint = text;
  unknownJoint.replace(unknownJoint.find("b_Hip_01"), 8, "b_Hip_0");
  EXPECT_NE(errorOf(unknownJoint).find("no joint named \"b_Hip_0\""), std::string::npos) << errorOf(unknownJoint);
  std::string unknownMesh = text;
  unknownMesh.replace(unknownMesh.find("fox1"), 4, "cat1");
  EXPECT_NE(errorOf(unknownMesh).find("no mesh named 'cat1'"), std::string::npos) << errorOf(unknownMesh);
}

// The glTF keys follow the one scene validation: a scene made in code (as the
// module and the viewer make them) is refused for what its file would be, in
// the file's JSON paths.
TEST(GltfScene, TheOneValidationNamesTheGltfKeysOfASceneMadeInCode) {
  scene::Scene fox =
      scene::parseScene(R"({"squashpose": 1, "cage": ")" + kSamples +
                            R"(Fox/Fox.gltf", "animation": {"fps": 24, "frames": [1, 18], "clip": "Walk"}})",
                        "/tmp/fox.json");
  fox.layers.push_back(scene::makeStarterLayer("l"));
  fox.layers[0].poseSpace.tracker = {scene::TrackerKind::Joint, {}, "b_Hip_0"};
  fox.animation.gltf.scalesClip = "Trot";
  auto problems = [](const scene::Scene& s) {
    std::string all;
    for (const scene::SceneProblem& p : scene::findSceneProblems(s)) all += p.path + ": " + p.message + "\n";
    return all;
  };
  const std::string found = problems(fox);
  EXPECT_NE(found.find("animation.scalesClip: " + kSamples + "Fox/Fox.gltf: animations: no clip named 'Trot'"),
            std::string::npos)
      << found;
  EXPECT_NE(found.find("layers[0].pose.tracker.joint: no joint named \"b_Hip_0\" in the skin (did you mean "
                       "\"b_Hip_01\"?)"),
            std::string::npos)
      << found;

  scene::Scene plain = fox;
  plain.animation.gltf = {};
  plain.animation.gltf.mesh = "fox1";
  plain.animation.gltf.clip = "Walk";
  const std::string notGltf = problems(plain);
  EXPECT_NE(notGltf.find("mesh: a mesh is chosen only in a glTF cage"), std::string::npos) << notGltf;
  EXPECT_NE(notGltf.find("animation.clip: a clip needs a glTF cage"), std::string::npos) << notGltf;
  EXPECT_NE(notGltf.find("layers[0].pose.tracker.joint: a joint tracker needs a glTF cage"), std::string::npos)
      << notGltf;
  EXPECT_THROW(deformer::Rig::compile(plain), InputError);
}

/// A tetrahedron on one joint; clip "up" raises the joint from y = 0 to 2 over
/// one second, clip "down" lowers it from 2 to 0: at 0.5 s both are at y = 1.
scene::Scene upAndDown() {
  GltfBuilder b;
  const int p = b.floats(test::tetraCorners(), "VEC3");
  const int t = b.ushorts(test::tetraTriangles(), "SCALAR");
  const int j = b.ubytes(std::vector<std::uint8_t>(16, 0), "VEC4");
  const int w = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.doc["meshes"] = Json::array(
      {{{"primitives",
         Json::array({{{"attributes", {{"POSITION", p}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}, {"indices", t}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}, {"skin", 0}}, {{"name", "bone"}}});
  b.doc["skins"] = Json::array({{{"joints", {1}}}});
  const int times = b.floats({0, 1}, "SCALAR");
  auto clip = [&](const char* name, float from, float to) {
    const int values = b.floats({0, from, 0, 0, to, 0}, "VEC3");
    return Json{{"name", name},
                {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}})},
                {"samplers", Json::array({{{"input", times}, {"output", values}}})}};
  };
  b.doc["animations"] = Json::array({clip("up", 0, 2), clip("down", 2, 0)});
  scene::Scene s;
  auto character = std::make_shared<cage::GltfCharacter>(cage::parseGltf(b.gltfText(), false, "t.gltf", ""));
  s.cage = character->cage;
  s.animation.gltf = {"", "up", "", character};
  s.animation.range = {1, 25};
  scene::Layer layer;
  layer.name = "height";
  layer.poseSpace.tracker.kind = scene::TrackerKind::Joint;
  layer.poseSpace.tracker.joint = "bone";
  layer.poseSpace.features = {scene::Feature{scene::FeatureKind::Position, {false, true, false}, ""}};
  layer.sigma = 0.5;
  scene::PoseInstance sculpt;
  sculpt.name = "squash";
  sculpt.frame = 13;  // y = 1 on "up"
  sculpt.kind = scene::InstanceShape::Sculpt;
  sculpt.shape = Rig::compile(s, cageOnly()).baseCage(13);
  sculpt.shape.col(0) *= 1.5;
  sculpt.shape.col(1).array() -= 0.2;
  layer.instances = {sculpt};
  s.layers.push_back(layer);
  return s;
}

TEST(GltfClips, AnInstanceSculptedOnOneClipReturnsOnAnotherWhereThePoseReturns) {
  scene::Scene s = upAndDown();
  const Points3d sculpt = s.layers[0].instances[0].shape;
  scene::showGltfClip(s, "down");
  EXPECT_EQ(s.animation.gltf.clip, "down");
  EXPECT_EQ(s.animation.gltf.scalesClip, "up");
  EXPECT_EQ(s.animation.range.last, 25);
  const Rig rig = Rig::compile(s, cageOnly());
  // The scale is the standard deviation of the height over "up": y_f = 2(f-1)/24.
  double mean = 0, var = 0;
  for (int f = 1; f <= 25; ++f) mean += 2.0 * (f - 1) / 24 / 25;
  for (int f = 1; f <= 25; ++f) var += std::pow(2.0 * (f - 1) / 24 - mean, 2) / 25;
  const double scale = std::sqrt(var);
  EXPECT_NEAR(rig.poseSpace(0).scales[0], scale, 1e-12);
  Eigen::VectorXd alpha(1);
  auto ws = rig.makeWorkspace();
  Points3d cage(4, 3);
  // Frame 13 of "down" is at y = 1 too: the pose returns exactly, so does the sculpt.
  rig.alphas(0, 13, alpha);
  EXPECT_NEAR(alpha[0], 1.0, 1e-12);
  rig.evaluateCage(13, *ws, cage);
  EXPECT_LT((cage - sculpt).cwiseAbs().maxCoeff(), 1e-12);
  // Elsewhere the weight is the Gaussian of the normalised distance (one instance, λ = 0).
  for (int f : {1, 7, 20, 25}) {
    const double y = 2.0 - 2.0 * (f - 1) / 24;
    const double d = (y - 1.0) / scale;
    rig.alphas(0, f, alpha);
    EXPECT_NEAR(alpha[0], std::exp(-d * d / (2 * 0.5 * 0.5)), 1e-12) << f;
  }
  EXPECT_THROW(scene::showGltfClip(s, "sideways"), InputError);
}

TEST(GltfClips, TheBundledFoxSquashesAtTheWalksFootfallsAndAgainOnTheRun) {
  scene::Scene s = scene::loadScene(std::string(SQUASHPOSE_SOURCE_DIR) + "/assets/fox/fox.json");
  const Rig walk = Rig::compile(s, cageOnly());
  Eigen::VectorXd alpha(2);
  walk.alphas(0, 8, alpha);
  EXPECT_NEAR(alpha[0], 1.0, 1e-9);
  EXPECT_NEAR(alpha[1], 0.0, 1e-9);
  walk.alphas(0, 17, alpha);
  EXPECT_NEAR(alpha[1], 1.0, 1e-9);
  scene::showGltfClip(s, "Run");
  const Rig run = Rig::compile(s, cageOnly());
  EXPECT_EQ(run.frames().last, 29);
  double most = 0;
  for (int f = 1; f <= 29; ++f) {
    run.alphas(0, f, alpha);
    most = std::max(most, alpha.maxCoeff());
  }
  EXPECT_GT(most, 0.5);  // the Run's hips pass near a footfall pose of the Walk
}

}  // namespace
}  // namespace squashpose::deformer
