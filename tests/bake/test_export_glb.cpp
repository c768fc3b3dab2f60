// GLB export: read back with tinygltf and played as a glTF player would
// (base + Σ w_i target_i, then node T·R·S) it must match the rig's own
// evaluation of every frame; it must pass the Khronos validator.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "base/file_io.h"
#include "base/error.h"
#include "bake/export_glb.h"
#include "deformer/shot_samples.h"
#include "deformer/rig.h"
#include "bake/test_export_glb_reader.h"
#include "bake/test_export_scene.h"
#include "subdiv/test_refiner_support.h"

namespace sp = squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;
namespace fs = std::filesystem;

namespace {

struct Baked {
  std::string bytes;
  int instanceTargets = 0;
};

Baked bakeGlb(const Scene& scene, const Rig& rig) {
  const ShotSamples samples = sampleShot(rig, rig.frames());
  GlbOptions options;
  options.name = "cube";
  options.restCage = &scene.cage.restPositions;
  options.perVertexFrames = !scene.animation.perVertex.empty();
  Baked b;
  b.bytes = exportGlb(rig, samples, options);
  // One target per enabled instance that has a shape: null instances have none.
  for (const Layer& layer : scene.layers)
    if (layer.enabled)
      for (const PoseInstance& i : layer.instances)
        b.instanceTargets += i.enabled && i.kind != InstanceShape::Null ? 1 : 0;
  return b;
}

// Largest distance between the GLB at keyframe k and the rig's evaluation.
double maxError(const Rig& rig, const sp::test::LoadedGlb& glb, int frame, int k) {
  auto ws = rig.makeWorkspace();
  const int n = rig.refiner().outputVertexCount();
  Points3f positions(n, 3), normals(n, 3);
  rig.evaluate(frame, *ws, positions, normals);
  const std::vector<Eigen::Vector3d> played = sp::test::evaluateGlb(glb, k);
  EXPECT_EQ(static_cast<int>(played.size()), n);
  double worst = 0;
  for (int v = 0; v < n && v < static_cast<int>(played.size()); ++v)
    worst = std::max(worst, (positions.row(v).cast<double>().transpose() - played[v]).norm());
  return worst;
}

void expectReproduces(const Scene& scene, const RigOptions& rigOptions) {
  const Rig rig = Rig::compile(scene, rigOptions);
  const Baked baked = bakeGlb(scene, rig);
  const sp::test::LoadedGlb glb = sp::test::loadGlb(baked.bytes);
  const tinygltf::Primitive& p = glb.model.meshes.at(0).primitives.at(0);
  ASSERT_EQ(static_cast<int>(glb.times.size()), rig.frames().count());
  for (int f = rig.frames().first; f <= rig.frames().last; ++f) {
    const int k = f - rig.frames().first;
    EXPECT_NEAR(glb.times[k], (f - rig.frames().first) / rig.fps(), 1e-6);
    EXPECT_LT(maxError(rig, glb, f, k), 1e-5) << "frame " << f;
  }
  EXPECT_EQ(static_cast<int>(p.targets.size()),
            baked.instanceTargets + (scene.animation.perVertex.empty() ? 0 : rig.frames().count()));
}

}  // namespace

TEST(ExportGlb, ReproducesEveryFrameOfATransformAnimation) {
  RigOptions options;
  expectReproduces(sp::test::makeExportScene(), options);
}

TEST(ExportGlb, ReproducesLevelVerticesAndLatticeLayers) {
  RigOptions options;
  options.limit = false;
  options.level = 1;
  expectReproduces(sp::test::makeExportScene(40, true), options);
}

TEST(ExportGlb, ReproducesAPerVertexAnimation) {
  Scene scene = sp::test::makeExportScene(30);
  // Per-vertex frames: the cube breathes (non-rigid), so only frame targets can carry it.
  scene.animation.perVertex.pattern = "frames/cube_%04d.obj";
  scene.animation.perVertex.firstFrame = 1;
  for (int f = 1; f <= 30; ++f) {
    Points3d p = scene.cage.restPositions;
    p.col(1) *= 1.0 + 0.2 * std::sin(0.3 * f);
    p(0, 0) += 0.05 * std::cos(0.2 * f);
    scene.animation.perVertex.positions.push_back(p);
  }
  expectReproduces(scene, RigOptions{});
}

TEST(ExportGlb, HoldsOneNamedTargetPerInstanceAndTheBakeInExtras) {
  const Scene scene = sp::test::makeExportScene();
  const Rig rig = Rig::compile(scene);
  const sp::test::LoadedGlb glb = sp::test::loadGlb(bakeGlb(scene, rig).bytes);
  const tinygltf::Mesh& mesh = glb.model.meshes.at(0);
  // The null instance "rest-high" has no target: it would be a shape key that moves nothing.
  ASSERT_EQ(mesh.primitives.at(0).targets.size(), 2u);
  const tinygltf::Value& names = mesh.extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  ASSERT_EQ(names.ArrayLen(), 2u);
  EXPECT_EQ(names.Get(0).Get<std::string>(), "squash-stretch/stretch");
  EXPECT_EQ(names.Get(1).Get<std::string>(), "squash-stretch/squash");
  const tinygltf::Value& info = glb.model.scenes.at(0).extras.Get("squashpose");
  EXPECT_EQ(info.Get("firstFrame").GetNumberAsInt(), 1);
  EXPECT_EQ(info.Get("lastFrame").GetNumberAsInt(), 48);
  EXPECT_EQ(info.Get("fps").GetNumberAsDouble(), 24.0);
  // Four channels: translation, rotation, scale, weights, all LINEAR.
  ASSERT_EQ(glb.model.animations.at(0).channels.size(), 4u);
  for (const tinygltf::AnimationSampler& s : glb.model.animations[0].samplers) EXPECT_EQ(s.interpolation, "LINEAR");
  EXPECT_EQ(info.Get("instanceTargets").GetNumberAsInt(), 2);
  // The remaining targets keep their instances' weights, α of the rig, frame by frame.
  const tinygltf::AnimationChannel* weights = nullptr;
  for (const tinygltf::AnimationChannel& c : glb.model.animations[0].channels)
    if (c.target_path == "weights") weights = &c;
  ASSERT_NE(weights, nullptr);
  const std::vector<float> w =
      sp::test::accessorFloats(glb.model, glb.model.animations[0].samplers.at(weights->sampler).output);
  ASSERT_EQ(w.size(), 2u * 48u);
  Eigen::VectorXd alphas(rig.instanceCount(0));
  for (int f = 1; f <= 48; ++f) {
    rig.alphas(0, f, alphas);
    EXPECT_NEAR(w[2 * (f - 1)], alphas[0], 1e-6) << f;
    EXPECT_NEAR(w[2 * (f - 1) + 1], alphas[1], 1e-6) << f;
  }
}

// The GLB's triangles against OpenSubdiv's own uniform refinement of the cage
// (an independent conversion, tests/subdiv/test_refiner_support.h): each
// level-L face fanned (0,1,2), (0,2,3), in face order. Quads and triangles
// (Loop), every level, both modes; levels 5 and 6 span several of the
// exporter's blocks of faces.
TEST(ExportGlb, TrianglesFanOpenSubdivsRefinedFacesAtEveryLevel) {
  for (const bool loop : {false, true}) {
    Scene scene = sp::test::makeExportScene(12);
    if (loop) {  // the cube's 8 vertices as 12 triangles, so its sculpts still fit
      std::vector<int> triangles;
      for (std::size_t f = 0; f < 6; ++f) {
        const int* q = scene.cage.faceVertexIndices.data() + 4 * f;
        for (int k : {0, 1, 2, 0, 2, 3}) triangles.push_back(q[k]);
      }
      scene.cage.faceVertexIndices = triangles;
      scene.cage.faceVertexCounts.assign(12, 3);
      scene.cage.scheme = sp::cage::Scheme::Loop;
    }
    for (int level = 0; level <= 6; ++level)
      for (const bool limit : {false, true}) {
        SCOPED_TRACE((loop ? "loop" : "catmark") + std::string(" level ") + std::to_string(level) +
                     (limit ? " limit" : ""));
        RigOptions options;
        options.level = level;
        options.limit = limit;
        const Rig rig = Rig::compile(scene, options);
        const sp::test::LoadedGlb glb = sp::test::loadGlb(bakeGlb(scene, rig).bytes);
        const tinygltf::Primitive& p = glb.model.meshes.at(0).primitives.at(0);
        const tinygltf::Accessor& a = glb.model.accessors.at(p.indices);
        ASSERT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        const tinygltf::BufferView& v = glb.model.bufferViews.at(a.bufferView);
        std::vector<std::uint32_t> written(a.count);
        std::memcpy(written.data(), glb.model.buffers.at(0).data.data() + v.byteOffset + a.byteOffset,
                    written.size() * sizeof(std::uint32_t));

        auto reference = sp::test::referenceRefiner(scene.cage);
        reference->RefineUniform(OpenSubdiv::Far::TopologyRefiner::UniformOptions(level));
        const OpenSubdiv::Far::TopologyLevel& last = reference->GetLevel(level);
        std::vector<std::uint32_t> expected;
        for (int f = 0; f < last.GetNumFaces(); ++f) {
          const OpenSubdiv::Far::ConstIndexArray face = last.GetFaceVertices(f);
          for (int k = 1; k + 1 < face.size(); ++k)
            for (int corner : {0, k, k + 1}) expected.push_back(static_cast<std::uint32_t>(face[corner]));
        }
        EXPECT_EQ(written, expected);
        EXPECT_EQ(glb.model.accessors.at(p.attributes.at("POSITION")).count,
                  static_cast<std::size_t>(last.GetNumVertices()));
      }
  }
}

// The thread count is tested with the bake (Bake.SameSceneSameBytesWhateverTheThreads): the
// targets are refined one after the other, each by the Refiner's own threads.
TEST(ExportGlb, SameBytesEveryTime) {
  const Scene scene = sp::test::makeExportScene(24, true);
  const Rig rig = Rig::compile(scene);
  EXPECT_EQ(bakeGlb(scene, rig).bytes, bakeGlb(scene, rig).bytes);
}

TEST(ExportGlb, DecomposesTrsExactly) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Affine3d m = Eigen::Translation3d(1, -2, 3) * q * Eigen::Scaling(Eigen::Vector3d(2, 0.5, 1.5));
  Eigen::Vector3d t, s;
  Eigen::Quaterniond r;
  decomposeTrs(m, t, r, s);
  const Eigen::Affine3d back = Eigen::Translation3d(t) * r * Eigen::Scaling(s);
  EXPECT_LT((back.matrix() - m.matrix()).norm(), 1e-12);
  EXPECT_NEAR(s.y(), 0.5, 1e-12);
  // A mirror goes into the x scale.
  const Eigen::Affine3d mirror = Eigen::Affine3d(Eigen::Scaling(Eigen::Vector3d(-1, 1, 1)));
  decomposeTrs(mirror, t, r, s);
  EXPECT_EQ(s.x(), -1.0);
  EXPECT_TRUE((Eigen::Translation3d(t) * r * Eigen::Scaling(s)).matrix().isApprox(mirror.matrix(), 1e-12));
}

TEST(ExportGlb, RefusesAFileOverTheGltfLimit) {
  Scene scene = sp::test::makeExportScene(24);
  const Rig rig = Rig::compile(scene);
  // 24 frames are tiny; ask for a plan of an absurd per-vertex bake instead.
  EXPECT_NO_THROW(planGlb(rig, {1, 24}, true));
  EXPECT_THROW(planGlb(rig, {1, 30000000}, true), sp::InputError);
}

TEST(ExportGlb, PassesTheKhronosValidator) {
  if (std::system("node --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
  const std::string script = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/tools/validate_gltf.js";
  const fs::path dir = sp::test::freshDir("export-glb-validator");
  std::vector<std::string> files;
  {
    const Scene scene = sp::test::makeExportScene(48, true);
    const Rig rig = Rig::compile(scene);
    files.push_back((dir / "cube.glb").string());
    sp::writeFileAtomically(files.back(), bakeGlb(scene, rig).bytes);
  }
  {
    Scene scene = sp::test::makeExportScene(12);
    scene.layers.clear();  // no targets at all
    const Rig rig = Rig::compile(scene);
    files.push_back((dir / "plain.glb").string());
    sp::writeFileAtomically(files.back(), bakeGlb(scene, rig).bytes);
  }
  for (const std::string& file : files) {
    const std::string command = "node '" + script + "' '" + file + "' > '" + file + ".txt' 2>&1";
    const int status = std::system(command.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 2) GTEST_SKIP() << "gltf-validator is not installed (scripts/bootstrap installs it)";
    EXPECT_EQ(code, 0) << sp::test::fileBytes(file + ".txt");
  }
}
