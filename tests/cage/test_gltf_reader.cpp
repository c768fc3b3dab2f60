// The glTF reader: the Khronos samples as characters (welded cage, skin,
// clips), small files built here for each rule, and every bad input a
// one-line error naming the file and the JSON path.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>
#include <unistd.h>

#include "base/error.h"
#include "cage/gltf.h"
#include "support/gltf_builder.h"

namespace squashpose::cage {
namespace {

namespace fs = std::filesystem;
using test::GltfBuilder;
using test::tetraCorners;
using test::tetraTriangles;
using Json = nlohmann::json;

const std::string kSamples = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/data/gltf-samples/";

/// A tetrahedron mesh on node 0; `split` gives every triangle its own three vertices.
GltfBuilder tetra(bool split = false) {
  GltfBuilder b;
  std::vector<float> p = tetraCorners();
  std::vector<std::uint16_t> t = tetraTriangles();
  if (split) {
    std::vector<float> q;
    for (std::uint16_t v : t) q.insert(q.end(), {p[3 * v], p[3 * v + 1], p[3 * v + 2]});
    p = q;
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<std::uint16_t>(i);
  }
  const int position = b.floats(p, "VEC3");
  const int indices = b.ushorts(t, "SCALAR");
  b.doc["meshes"] =
      Json::array({{{"name", "tetra"},
                    {"primitives", Json::array({{{"attributes", {{"POSITION", position}}}, {"indices", indices}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}}});
  return b;
}

std::string errorOf(const std::string& text, const GltfReadOptions& options = {}) {
  try {
    parseGltf(text, false, "t.gltf", "", options);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(GltfReader, FoxWeldsIntoAManifoldCageWithItsSkinAndClips) {
  LoadReport report;
  const GltfCharacter fox = loadGltf(kSamples + "Fox/Fox.gltf", {}, &report);
  EXPECT_EQ(fox.meshName, "fox1");
  EXPECT_EQ(fox.cageVertexOfFileVertex.size(), 1728u);
  // 290 distinct (position, skin) pairs, counted by a script apart from this reader.
  EXPECT_EQ(fox.cage.vertexCount(), 290);
  EXPECT_EQ(fox.weldedVertices, 1728 - 290);
  EXPECT_EQ(fox.cage.faceCount(), 576);
  EXPECT_EQ(report.nonManifold, 0u);
  bool said = false;
  for (const std::string& w : report.warnings)
    said |= w.find("welded 1438 of 1728 vertices into 290") != std::string::npos;
  EXPECT_TRUE(said);
  ASSERT_TRUE(fox.skinned);
  EXPECT_EQ(fox.jointNodes.size(), 24u);
  ASSERT_EQ(fox.clips.size(), 3u);
  EXPECT_EQ(gltfClipLabel(fox, 0), "Survey");
  EXPECT_EQ(findGltfClip(fox, "Run"), 2);
  EXPECT_NEAR(fox.clips[1].duration, 0.7083333, 1e-6);
  EXPECT_EQ(fox.jointNamed("b_Head_05"), 6);
  for (int v = 0; v < fox.cage.vertexCount(); ++v) {
    double sum = 0;
    for (int k = fox.skin.offsets[v]; k < fox.skin.offsets[v + 1]; ++k) sum += fox.skin.weights[k];
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(GltfReader, RiggedSimpleNeedsNoWeldAndItsClipIsNamedByIndex) {
  const GltfCharacter c = loadGltf(kSamples + "RiggedSimple/RiggedSimple.gltf");
  EXPECT_EQ(c.cage.vertexCount(), 96);
  EXPECT_EQ(c.weldedVertices, 0);
  EXPECT_EQ(c.jointNodes.size(), 2u);
  ASSERT_EQ(c.clips.size(), 1u);
  EXPECT_EQ(gltfClipLabel(c, 0), "0");
  EXPECT_EQ(findGltfClip(c, "0"), 0);
}

TEST(GltfReader, SplitVerticesWeldBackAndTheMappingPointsAtEqualPositions) {
  const GltfBuilder b = tetra(true);
  const GltfCharacter c = parseGltf(b.gltfText(), false, "t.gltf", "");
  EXPECT_EQ(c.cage.vertexCount(), 4);
  EXPECT_EQ(c.weldedVertices, 8);
  const std::vector<float>& p = tetraCorners();
  const std::vector<std::uint16_t>& t = tetraTriangles();
  for (std::size_t f = 0; f < t.size(); ++f) {
    const int v = c.cageVertexOfFileVertex[f];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c.cage.restPositions(v, k), p[3 * t[f] + k]);
  }
}

TEST(GltfReader, GlbReadsAsTheSameCage) {
  const GltfBuilder b = tetra();
  const GltfCharacter a = parseGltf(b.gltfText(), false, "t.gltf", "");
  const GltfCharacter g = parseGltf(b.glbBytes(), true, "t.glb", "");
  EXPECT_EQ(a.cage.restPositions, g.cage.restPositions);
  EXPECT_EQ(a.cage.faceVertexIndices, g.cage.faceVertexIndices);
}

TEST(GltfReader, VerticesWithEqualPositionsButOtherWeightsStayApart) {
  GltfBuilder b = tetra(true);
  std::vector<std::uint8_t> joints(12 * 4, 0);
  std::vector<float> weights(12 * 4, 0.0f);
  for (int v = 0; v < 12; ++v) {
    joints[4 * v + 1] = 1;
    weights[4 * v] = 1.0f;
  }
  weights[0] = 0.5f;  // file vertex 0 is half on joint 1: it cannot weld with corner 0's others
  weights[1] = 0.5f;
  b.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = b.ubytes(joints, "VEC4");
  b.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = b.floats(weights, "VEC4");
  b.doc["nodes"] = Json::array({{{"mesh", 0}, {"skin", 0}}, Json::object(), Json::object()});
  b.doc["skins"] = Json::array({{{"joints", {1, 2}}}});
  // The corner split off by its weights stays a vertex of its own (the cage is
  // open there, which a cage may be).
  const GltfCharacter c = parseGltf(b.gltfText(), false, "t.gltf", "");
  EXPECT_EQ(c.cage.vertexCount(), 5);
  EXPECT_EQ(c.weldedVertices, 7);
  EXPECT_NE(c.cageVertexOfFileVertex[0], c.cageVertexOfFileVertex[3]);
}

TEST(GltfReader, ThreeTrianglesOnOneEdgeAreRefusedAsNonManifold) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1}, "VEC3");
  const int t = b.ushorts({0, 1, 2, 1, 0, 3, 0, 1, 4}, "SCALAR");
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", p}}}, {"indices", t}}})}}});
  const std::string e = errorOf(b.gltfText());
  EXPECT_NE(e.find("t.gltf: meshes[0]: 1 non-manifold edges"), std::string::npos) << e;
  EXPECT_NE(e.find("not a manifold cage"), std::string::npos) << e;
}

TEST(GltfReader, BadInputsNameTheFileAndTheJsonPath) {
  EXPECT_EQ(errorOf(R"({"asset":{"version":"2.0"}})"), "t.gltf: meshes: the file has no mesh");

  EXPECT_NE(errorOf(tetra().gltfText(), {"horse", Scheme::CatmullClark})
                .find("t.gltf: meshes: no mesh named 'horse' (the file has: 'tetra')"),
            std::string::npos);

  GltfBuilder nan = tetra();
  std::vector<float> p = tetraCorners();
  p[4] = std::numeric_limits<float>::quiet_NaN();
  nan.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = nan.floats(p, "VEC3");
  EXPECT_NE(errorOf(nan.gltfText())
                .find("t.gltf: meshes[0].primitives[0].attributes.POSITION (accessors[2]): element 1 "
                      "is not a finite number"),
            std::string::npos);

  GltfBuilder range = tetra();
  range.doc["meshes"][0]["primitives"][0]["indices"] = range.ushorts({0, 1, 9}, "SCALAR");
  EXPECT_NE(errorOf(range.gltfText()).find("t.gltf: meshes[0].primitives[0].indices: index 2 is 9, out of range"),
            std::string::npos);

  GltfBuilder view = tetra();
  view.doc["bufferViews"][0]["byteLength"] = 200;  // past the buffer's end
  EXPECT_NE(errorOf(view.gltfText())
                .find("t.gltf: meshes[0].primitives[0].attributes.POSITION (accessors[0]): "
                      "bufferViews[0] ends at byte 200"),
            std::string::npos);

  GltfBuilder element = tetra();
  element.doc["accessors"][0]["count"] = 40;  // more elements than the view holds
  EXPECT_NE(
      errorOf(element.gltfText()).find("meshes[0].primitives[0].attributes.POSITION (accessors[0]): reads 480 bytes"),
      std::string::npos);
}

TEST(GltfReader, ATruncatedGlbAndAMissingExternalBufferAreNamed) {
  const GltfBuilder b = tetra();
  std::string glb = b.glbBytes();
  glb.resize(glb.size() - 8);
  try {
    parseGltf(glb, true, "t.glb", "");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.glb: ", 0), 0u) << e.what();
  }

  const fs::path dir = fs::temp_directory_path() / ("squashpose_gltf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "t.gltf").string();
  GltfBuilder::write(file, b.gltfText("t.bin"));
  try {
    loadGltf(file);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": buffers[0].uri: external buffer not found: 't.bin'");
  }
  GltfBuilder::write((dir / "t.bin").string(), b.bin);
  EXPECT_EQ(loadGltf(file).cage.vertexCount(), 4);
  fs::remove_all(dir);
}

TEST(GltfReader, UnknownClipNamesTheClipsThereAre) {
  const GltfCharacter fox = loadGltf(kSamples + "Fox/Fox.gltf");
  try {
    findGltfClip(fox, "Trot");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kSamples +
                                         "Fox/Fox.gltf: animations: no clip named 'Trot' (the file has: 'Survey', "
                                         "'Walk', 'Run')");
  }
}

TEST(GltfReader, ANodeTreeWithACycleIsRefused) {
  GltfBuilder b = tetra();
  b.doc["nodes"] = Json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
  EXPECT_NE(errorOf(b.gltfText()).find("t.gltf: nodes[0]: the node is its own ancestor"), std::string::npos);
}

}  // namespace
}  // namespace squashpose::cage
