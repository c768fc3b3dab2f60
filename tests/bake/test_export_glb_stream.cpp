// The GLB container written around pieces of the exporter's arrays must be
// byte for byte what tinygltf writes when the model holds the buffer itself,
// and the streamed file must be what the in-memory export returns.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "bake/export_glb.h"
#include "bake/export_glb_stream.h"
#include "bake/test_export_scene.h"
#include "base/error.h"
#include "base/file_io.h"
#include "deformer/rig.h"
#include "deformer/shot_samples.h"

namespace sp = squashpose;
using namespace squashpose::bake;
namespace fs = std::filesystem;

namespace {

std::string streamed(const tinygltf::Model& model, const detail::GlbBinary& binary) {
  std::string bytes;
  detail::writeGlb(model, binary, [&](std::string_view piece) { bytes += piece; });
  return bytes;
}

// tinygltf's own GLB of `model` with the pieces copied into its buffer.
std::string tinygltfBytes(tinygltf::Model model, const detail::GlbBinary& binary) {
  std::vector<unsigned char>& data = model.buffers.at(0).data;
  data.clear();
  binary.emit([&](std::string_view piece) { data.insert(data.end(), piece.begin(), piece.end()); });
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  EXPECT_TRUE(writer.WriteGltfSceneToStream(&model, stream, false, true));
  return std::move(stream).str();
}

TEST(GlbStream, WritesWhatTinygltfWritesForTheSameBuffer) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  detail::GlbBinary binary(model);
  sp::cage::Points3f rows(5, 3);
  rows << 0.1f, -2.5f, 3.0f, 1e-7f, 4.0f, -0.0f, 7.0f, 8.0f, 9.0f, -1.0f, 0.5f, 0.25f, 3e8f, -3e-8f, 1.0f;
  binary.addVec3(rows, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  const std::vector<std::uint32_t>& indices = binary.keep({0, 1, 2, 2, 3, 4, 0, 4, 1});
  binary.addAccessor(indices.data(), indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                     TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  // Two views made at write time by one producer, in two sends.
  const float later[4] = {1.5f, -2.0f, 0.0f, 8.0f};
  binary.addLaterAccessor(1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0, {1.5}, {1.5});
  binary.addLaterAccessor(3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
  binary.addProducer([&](const detail::ByteSink& out) {
    out(std::string_view(reinterpret_cast<const char*>(later), 4));
    out(std::string_view(reinterpret_cast<const char*>(later + 1), 12));
  });
  const float times[3] = {0.0f, 1.0f / 24, 2.0f / 24};
  binary.addAccessor(times, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0, {0.0}, {2.0 / 24});
  tinygltf::Mesh mesh;
  // A name that spells the placeholder the JSON is patched at, and one that needs escapes.
  mesh.name = "\"buffers\":[{\"byteLength\":1}]";
  tinygltf::Value::Object extras;
  extras["targetNames"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(std::string("tab\there \"q\" é"))});
  mesh.extras = tinygltf::Value(std::move(extras));
  model.meshes.push_back(mesh);

  EXPECT_EQ(binary.size(), 5u * 12 + 9 * 4 + 4 * 4 + 3 * 4);
  const std::string ours = streamed(model, binary);
  EXPECT_EQ(ours, tinygltfBytes(model, binary));
}

TEST(GlbStream, AProducerMustSendExactlyItsViewsBytes) {
  for (const std::size_t sent : {4u, 12u}) {
    tinygltf::Model model;
    detail::GlbBinary binary(model);
    binary.addLaterAccessor(2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
    const std::string bytes(sent, '\0');
    binary.addProducer([&](const detail::ByteSink& out) { out(bytes); });
    EXPECT_THROW(streamed(model, binary), std::logic_error) << sent << " bytes for 8";
  }
  tinygltf::Model model;
  detail::GlbBinary binary(model);
  binary.addLaterAccessor(2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
  EXPECT_THROW(streamed(model, binary), std::logic_error) << "no producer";
}

TEST(GlbStream, AnEmptyBufferHasNoBinaryChunk) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  detail::GlbBinary binary(model);
  const std::string ours = streamed(model, binary);
  EXPECT_EQ(ours, tinygltfBytes(model, binary));
  EXPECT_EQ(ours.find("BIN"), std::string::npos);
}

struct ExportInputs {
  sp::scene::Scene scene = sp::test::makeExportScene(24, true);
  sp::deformer::Rig rig = sp::deformer::Rig::compile(scene);
  sp::deformer::ShotSamples samples = sp::deformer::sampleShot(rig, rig.frames());
  GlbOptions options;
  ExportInputs() {
    options.name = "cube";
    options.restCage = &scene.cage.restPositions;
  }
};

TEST(GlbStream, TheFileHoldsTheExportsBytesAndNothingIsLeftBeside) {
  const ExportInputs in;
  const fs::path dir = sp::test::freshDir("glb-stream");
  const fs::path path = dir / "cube.glb";
  const std::uint64_t size = writeGlbFile(in.rig, in.samples, in.options, path.string());
  const std::string bytes = exportGlb(in.rig, in.samples, in.options);
  EXPECT_EQ(size, bytes.size());
  EXPECT_EQ(sp::test::fileBytes(path), bytes);
  EXPECT_EQ(sp::test::listDir(dir), std::vector<std::string>{"cube.glb"});
}

TEST(GlbStream, AnUnwritableFileIsAnErrorNamingIt) {
  const ExportInputs in;
  const fs::path dir = sp::test::freshDir("glb-stream-missing");
  const std::string path = (dir / "no-such-folder" / "cube.glb").string();
  try {
    writeGlbFile(in.rig, in.samples, in.options, path);
    FAIL() << "expected an InputError";
  } catch (const sp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(sp::test::listDir(dir).empty());
}

TEST(GlbStream, AFailedExportLeavesTheOldFileAndNoTemporary) {
  ExportInputs in;
  const fs::path dir = sp::test::freshDir("glb-stream-failed");
  const fs::path path = dir / "cube.glb";
  sp::writeFileAtomically(path.string(), "old");
  in.options.restCage = nullptr;  // refused before any byte
  EXPECT_THROW(writeGlbFile(in.rig, in.samples, in.options, path.string()), sp::InputError);
  EXPECT_EQ(sp::test::fileBytes(path), "old");
  EXPECT_EQ(sp::test::listDir(dir), std::vector<std::string>{"cube.glb"});
}

}  // namespace
