// The GLB container written around pieces of the exporter's arrays must be
// byte for byte what tinygltf writes when the model holds the buffer itself
// (with bounds given by producers, the JSON chunk is tinygltf's JSON followed
// by spaces), and the streamed file must be what the in-memory export returns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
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

std::string streamed(detail::GlbBinary& binary) {
  std::string bytes;
  const detail::GlbOutput out{[&](std::string_view piece) { bytes += piece; },
                              [&](std::uint64_t at, std::string_view piece) {
                                ASSERT_LE(at + piece.size(), bytes.size()) << "overwrite past the bytes appended";
                                bytes.replace(at, piece.size(), piece);
                              }};
  detail::writeGlb(binary, out);
  return bytes;
}

// tinygltf's own GLB of the binary's model, the pieces copied into its buffer
// (the model as the pieces' producers leave it, bounds included).
std::string tinygltfBytes(detail::GlbBinary& binary) {
  std::vector<unsigned char> data;
  binary.emit([&](std::string_view piece) { data.insert(data.end(), piece.begin(), piece.end()); });
  tinygltf::Model model = binary.model();
  model.buffers.at(0).data = std::move(data);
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
  const std::vector<std::uint32_t> indices = {0, 1, 2, 2, 3, 4, 0, 4, 1};
  binary.addAccessor(indices.data(), indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1,
                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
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
  const std::string ours = streamed(binary);
  EXPECT_EQ(ours, tinygltfBytes(binary));
}

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);  // little-endian, as this machine
  return value;
}

// A GLB's JSON chunk without its trailing spaces, and its binary chunk.
struct GlbChunks {
  std::string json, bin;
};

GlbChunks chunksOf(const std::string& glb) {
  EXPECT_EQ(u32At(glb, 8), glb.size()) << "header length";
  const std::uint32_t jsonLength = u32At(glb, 12);
  EXPECT_EQ(jsonLength % 4, 0u);
  GlbChunks chunks;
  chunks.json = glb.substr(20, jsonLength);
  const std::size_t end = chunks.json.find_last_not_of(' ');
  chunks.json.resize(end == std::string::npos ? 0 : end + 1);
  if (20 + jsonLength < glb.size()) chunks.bin = glb.substr(20 + jsonLength);
  return chunks;
}

// One target-like accessor whose producer gives its bounds as it sends its bytes.
struct BoundsLater {
  tinygltf::Model model;
  detail::GlbBinary binary{model};
  std::vector<double> lo, hi;
  int accessor = -1;
  const float values[3] = {0.5f, -1.0f, 2.0f};
  explicit BoundsLater(int components) {
    model.asset.version = "2.0";
    accessor = binary.addLaterAccessorWithBounds(3 / components, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                 components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR,
                                                 components, TINYGLTF_TARGET_ARRAY_BUFFER);
    binary.addProducer([this](const detail::ByteSink& out) {
      binary.setBounds(accessor, lo, hi);
      out(std::string_view(reinterpret_cast<const char*>(values), sizeof values));
    });
  }
};

TEST(GlbStream, BoundsGivenByAProducerAreInTheJsonWrittenLast) {
  // Bounds of every text length nlohmann gives a double, the longest included.
  const std::vector<std::vector<double>> cases = {
      {0.0, -0.0, 1.0},
      {-3.4028234663852886e+38, 1.401298464324817e-45, -0.00012345678901234567},
      {-1.2345678901234567e-300, 123456789012345.67, -1.7976931348623157e308},
      {-2.2250738585072014e-308, -4.9406564584124654e-324, 1e21},
      {-0.1, -1234567890123456.7, 9.999999999999999e+99},
  };
  for (const std::vector<double>& lo : cases) {
    BoundsLater later(3);
    later.lo = lo;
    later.hi = {lo[2], lo[0], lo[1]};
    const std::string ours = streamed(later.binary);
    const tinygltf::Accessor& written = later.model.accessors.at(later.accessor);
    EXPECT_EQ(written.minValues, later.lo);
    EXPECT_EQ(written.maxValues, later.hi);
    const GlbChunks mine = chunksOf(ours);
    const GlbChunks theirs = chunksOf(tinygltfBytes(later.binary));
    EXPECT_EQ(mine.json, theirs.json) << lo[0];
    EXPECT_EQ(mine.bin, theirs.bin);
    EXPECT_NE(mine.json.find("\"min\""), std::string::npos);
    // The file reads back with the bounds given.
    tinygltf::Model read;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromMemory(&read, &err, &warn, reinterpret_cast<const unsigned char*>(ours.data()),
                                            static_cast<unsigned int>(ours.size())))
        << err;
    EXPECT_EQ(read.accessors.at(later.accessor).minValues, later.lo);
    EXPECT_EQ(read.accessors.at(later.accessor).maxValues, later.hi);
  }
}

TEST(GlbStream, TheRoomForTheJsonHoldsAnyDouble) {
  // Finite negative doubles of random bits, one value in all six bounds of an
  // accessor: were its text one character longer than the room allows, the
  // JSON would outgrow it by six, more than the chunk's rounding to 4 hides.
  std::mt19937_64 random(11);
  for (int round = 0; round < 2000; ++round) {
    double value = 0;
    do {
      const std::uint64_t bits = random();
      std::memcpy(&value, &bits, sizeof value);
    } while (!std::isfinite(value));
    BoundsLater later(3);
    later.lo.assign(3, -std::abs(value));
    later.hi = later.lo;
    EXPECT_NO_THROW(streamed(later.binary)) << value;
  }
}

TEST(GlbStream, AProducerMustGiveItsBoundsOnceRightSized) {
  {
    tinygltf::Model model;
    detail::GlbBinary binary(model);
    binary.addLaterAccessorWithBounds(1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, 0);
    const std::string bytes(12, '\0');
    binary.addProducer([&](const detail::ByteSink& out) { out(bytes); });
    EXPECT_THROW(streamed(binary), std::logic_error) << "bounds left unset";
  }
  BoundsLater wrongSize(3);
  wrongSize.lo = {0.0, 1.0};
  wrongSize.hi = {0.0, 1.0, 2.0};
  EXPECT_THROW(streamed(wrongSize.binary), std::logic_error);
  tinygltf::Model model;
  detail::GlbBinary binary(model);
  const int plain = binary.addLaterAccessor(1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
  EXPECT_THROW(binary.setBounds(plain, {0.0}, {0.0}), std::logic_error) << "an accessor without later bounds";
}

TEST(GlbStream, AProducerMustSendExactlyItsViewsBytes) {
  for (const std::size_t sent : {4u, 12u}) {
    tinygltf::Model model;
    detail::GlbBinary binary(model);
    binary.addLaterAccessor(2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
    const std::string bytes(sent, '\0');
    binary.addProducer([&](const detail::ByteSink& out) { out(bytes); });
    EXPECT_THROW(streamed(binary), std::logic_error) << sent << " bytes for 8";
  }
  tinygltf::Model model;
  detail::GlbBinary binary(model);
  binary.addLaterAccessor(2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0);
  EXPECT_THROW(streamed(binary), std::logic_error) << "no producer";
}

TEST(GlbStream, AnEmptyBufferHasNoBinaryChunk) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  detail::GlbBinary binary(model);
  const std::string ours = streamed(binary);
  EXPECT_EQ(ours, tinygltfBytes(binary));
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
