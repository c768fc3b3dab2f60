// OFF and PLY through OpenMesh: vertex order, face order and each face's first
// vertex kept; files OpenMesh cannot keep as written are refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

std::string writeTemp(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A cube whose vertex order and face starts are deliberately irregular, so a
// reader that renumbers or rotates would be caught.
const char* kCubeVertices =
    "0.1 0.2 0.30000000000000004\n"  // 0
    "1 1 1\n"                         // 1
    "1 0 0\n"                         // 2
    "0 1 1\n"                         // 3
    "1 1 0\n"                         // 4
    "0 0 1\n"                         // 5
    "0 1 0\n"                         // 6
    "1 0 1\n";                        // 7
const std::vector<int> kCubeFaces = {0, 6, 4, 2, /**/ 7, 1, 3, 5, /**/ 0, 2, 7, 5,
                                     4, 6, 3, 1, /**/ 3, 6, 0, 5, /**/ 2, 4, 1, 7};

std::string facesText() {
  std::string text;
  for (std::size_t f = 0; f < 6; ++f) {
    text += '4';
    for (std::size_t k = 0; k < 4; ++k) {
      text += ' ';
      text += std::to_string(kCubeFaces[4 * f + k]);
    }
    text += '\n';
  }
  return text;
}

void expectCube(const Cage& cage) {
  ASSERT_EQ(cage.vertexCount(), 8);
  EXPECT_EQ(cage.faceVertexCounts, std::vector<int>(6, 4));
  EXPECT_EQ(cage.faceVertexIndices, kCubeFaces);
  EXPECT_EQ(cage.restPositions(1, 0), 1.0);
  EXPECT_EQ(cage.restPositions(5, 2), 1.0);
  EXPECT_EQ(cage.restPositions(6, 1), 1.0);
}

TEST(OffReader, KeepsVertexAndFaceOrder) {
  const std::string path = writeTemp("cube.off", "OFF\n8 6 12\n" + std::string(kCubeVertices) + facesText());
  LoadReport report;
  const Cage cage = loadCage(path, &report);
  expectCube(cage);
  EXPECT_EQ(cage.scheme, Scheme::CatmullClark);
  // OpenMesh reads floats: the loss is reported, not silent.
  EXPECT_EQ(cage.restPositions(0, 2), static_cast<double>(0.30000000000000004f));
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("single precision"), std::string::npos) << report.warnings[0];
}

TEST(OffReader, CommentsAreRefusedClearly) {
  const std::string path = writeTemp("commented.off", "OFF\n# a comment\n8 6 12\n" + std::string(kCubeVertices) + facesText());
  try {
    loadCage(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("accepts no comments"), std::string::npos) << e.what();
  }
}

TEST(OffReader, UpperCaseExtensionAndSchemeChoice) {
  const std::string path = writeTemp("CUBE.OFF", "OFF\n8 6 0\n" + std::string(kCubeVertices) + facesText());
  EXPECT_EQ(loadCage(path, Scheme::Bilinear).scheme, Scheme::Bilinear);
  EXPECT_THROW(loadCage(path, Scheme::Loop), InputError);  // quads
}

TEST(PlyReader, AsciiKeepsVertexAndFaceOrder) {
  const std::string path = writeTemp(
      "cube_ascii.ply",
      "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 8\nproperty double x\nproperty double y\n"
      "property double z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n" +
          std::string(kCubeVertices) + facesText());
  expectCube(loadCage(path));
}

TEST(PlyReader, BinaryLittleEndian) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  const float positions[8][3] = {{0.25f, 0.5f, 0.75f}, {1, 1, 1}, {1, 0, 0}, {0, 1, 1},
                                 {1, 1, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 1}};
  bytes.append(reinterpret_cast<const char*>(positions), sizeof positions);
  for (std::size_t f = 0; f < 6; ++f) {
    bytes.push_back(4);
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int32_t v = kCubeFaces[4 * f + k];
      bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  LoadReport report;
  const Cage cage = loadCage(writeTemp("cube_binary.ply", bytes), &report);
  expectCube(cage);
  EXPECT_EQ(cage.restPositions(0, 0), 0.25);
  EXPECT_TRUE(report.warnings.empty());  // float in the file, float read: exact
}

TEST(OffReader, NonManifoldFaceIsRefusedNotRenumbered) {
  // Three quads on one edge: OpenMesh would move the third onto copies of
  // its vertices, which would add vertices and renumber the cage.
  const std::string path = writeTemp("fin.off",
                                     "OFF\n6 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                                     "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  try {
    loadCage(path);
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": the file declares 6 vertices and 3 faces but OpenMesh kept", 0), 0u)
        << message;
    EXPECT_NE(message.find("save the cage as OBJ"), std::string::npos) << message;
  }
  // The same topology as OBJ loads, with a warning.
  LoadReport report;
  const Cage cage = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                             "f 1 2 3\nf 2 1 4\nf 1 2 5\n", "fin.obj", &report);
  EXPECT_EQ(cage.vertexCount(), 6);
  EXPECT_FALSE(report.warnings.empty());
}

TEST(OffReader, FaceWithRepeatedVertexIsRefused) {
  const std::string path = writeTemp("repeat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n4 0 1 0 2\n");
  EXPECT_THROW(loadCage(path), InputError);
}

TEST(OffReader, BrokenFilesAreRefused) {
  for (const std::string& text : {std::string(""), std::string("OFF\n"), std::string("OFF\n8 six 0\n"),
                                  std::string("NOT AN OFF\n"), std::string("OFF\n0 0 0\n"),
                                  std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n"),  // truncated
                                  std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                                  std::string("OFF BINARY\n\x01\x02")}) {
    const std::string path = writeTemp("broken.off", text);
    EXPECT_THROW(loadCage(path), InputError) << text;
  }
}

TEST(PlyReader, BrokenFilesAreRefused) {
  for (const std::string& text :
       {std::string(""), std::string("ply\n"), std::string("ply\nformat ascii 1.0\nelement vertex 3\n"),
        std::string("ply\nformat ascii 1.0\nelement vertex x\nend_header\n"),
        std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n")}) {
    const std::string path = writeTemp("broken.ply", text);
    EXPECT_THROW(loadCage(path), InputError) << text;
  }
}

TEST(OffReader, MissingFile) {
  try {
    loadCage(::testing::TempDir() + "/missing.off");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.off: cannot read"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace squashpose::cage
