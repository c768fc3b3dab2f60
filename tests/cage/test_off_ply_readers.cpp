// OFF and PLY through the project's own readers: vertex order, face order and
// each face's first vertex kept, coordinates in double precision exactly as
// written, every malformed header refused with one line before anything is
// allocated. OpenMesh is the independent route: it writes the files (ASCII,
// binary of both byte orders) and its own mesh is what they must read back as.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // inside OpenMesh's property vectors
#endif
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "base/error.h"
#include "cage/cage_io.h"
#include "support/regression_shapes.h"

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
    "0.1 0.2 0.30000000000000004\n"  // 0: not a float
    "1 1 1\n"                        // 1
    "1 0 0\n"                        // 2
    "0 1 1\n"                        // 3
    "1 1 0\n"                        // 4
    "0 0 1\n"                        // 5
    "0 1 0\n"                        // 6
    "1 0 1\n";                       // 7
const std::vector<int> kCubeFaces = {0, 6, 4, 2, /**/ 7, 1, 3, 5, /**/ 0, 2, 7, 5,
                                     4, 6, 3, 1, /**/ 3, 6, 0, 5, /**/ 2, 4, 1, 7};

std::string facesText(const std::string& after = "") {
  std::string text;
  for (std::size_t f = 0; f < 6; ++f) {
    text += '4';
    for (std::size_t k = 0; k < 4; ++k) text += ' ' + std::to_string(kCubeFaces[4 * f + k]);
    text += after + '\n';
  }
  return text;
}

void expectCube(const Cage& cage) {
  ASSERT_EQ(cage.vertexCount(), 8);
  EXPECT_EQ(cage.faceVertexCounts, std::vector<int>(6, 4));
  EXPECT_EQ(cage.faceVertexIndices, kCubeFaces);
  EXPECT_EQ(cage.restPositions(0, 2), 0.30000000000000004);  // double precision, exactly
  EXPECT_EQ(cage.restPositions(1, 0), 1.0);
  EXPECT_EQ(cage.restPositions(5, 2), 1.0);
  EXPECT_EQ(cage.restPositions(6, 1), 1.0);
}

// The message of the InputError `load` throws; "" when it does not throw.
template <typename F>
std::string refusal(F load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OffReader, KeepsOrderAndDoublePrecisionWithoutWarnings) {
  const std::string path = writeTemp("cube.off", "OFF\n8 6 12\n" + std::string(kCubeVertices) + facesText());
  LoadReport report;
  const Cage cage = loadCage(path, &report);
  expectCube(cage);
  EXPECT_EQ(cage.scheme, Scheme::CatmullClark);
  EXPECT_TRUE(report.warnings.empty());
}

TEST(OffReader, CommentsCountsOnTheKeywordLineAndVariants) {
  expectCube(parseOff("# made by hand\nOFF 8 6 0 # counts here\n" + std::string(kCubeVertices) + facesText(), "a.off"));
  // NOFF: a normal after each vertex; face colours after the indices.
  std::string normals;
  for (const char* line = kCubeVertices; *line;) {
    const char* end = std::strchr(line, '\n');
    normals += std::string(line, end) + " 0 0 1\n";
    line = end + 1;
  }
  expectCube(parseOff("NOFF\n8 6 0\n" + normals + facesText(" 255 0 0"), "n.off"));
  // A plain OFF vertex with a fourth number is a different format, not a colour.
  EXPECT_NE(refusal([&] {
              parseOff("OFF\n8 6 0\n" + normals + facesText(), "x.off");
            }).find("x.off:3: vertex 0 has more than 3 coordinates"),
            std::string::npos);
}

TEST(OffReader, UpperCaseExtensionAndSchemeChoice) {
  const std::string path = writeTemp("CUBE.OFF", "OFF\n8 6 0\n" + std::string(kCubeVertices) + facesText());
  EXPECT_EQ(loadCage(path, Scheme::Bilinear).scheme, Scheme::Bilinear);
  EXPECT_NE(refusal([&] { loadCage(path, Scheme::Loop); }).find("Loop scheme needs triangles"), std::string::npos);
}

TEST(OffReader, NonManifoldTopologyIsKeptAsWrittenLikeObj) {
  // Three triangles on one edge: a half-edge mesh would have to copy vertices.
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n";
  LoadReport offReport, objReport;
  const Cage off =
      parseOff("OFF\n6 3 0\n" + vertices + "3 0 1 2\n3 1 0 3\n3 0 1 4\n", "fin.off", Scheme::CatmullClark, &offReport);
  const Cage obj = parseObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
      "f 1 2 3\nf 2 1 4\nf 1 2 5\n",
      "fin.obj", &objReport);
  EXPECT_EQ(off.vertexCount(), 6);
  EXPECT_EQ(off.faceVertexIndices, obj.faceVertexIndices);
  EXPECT_EQ(off.restPositions, obj.restPositions);
  EXPECT_EQ(offReport.warnings.size(), objReport.warnings.size());
  EXPECT_FALSE(offReport.warnings.empty());
}

TEST(OffReader, BrokenFilesAreRefusedWithTheirLine) {
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"", "b.off:1: not an OFF file"},
      {"OFF\n", "b.off:2: expected the vertex count"},
      {"OFF\n8 six 0\n", "b.off:2: expected the face count, found 'six'"},
      {"NOT AN OFF\n", "b.off:1: not an OFF file"},
      {"4OFF\n", "b.off:1: '4OFF': OFF in other than three dimensions"},
      {"OFF\n-4 -1 0\n", "b.off:2: negative vertex count -4"},
      {"OFF\n2000000000 2000000000 0\n0 0 0\n",
       "b.off:2: the header declares 2000000000 vertices and 2000000000 faces, more than the 7 bytes after it can "
       "hold"},
      {"OFF\n99999999999999999999 1 0\n", "b.off:2: expected the vertex count"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n",
       "b.off:2: the header declares 3 vertices and 1 faces, more than the 19 bytes"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n# a comment as long as a face\n", "b.off:7: the file ends after 0 of 1 faces"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "b.off:6: face 0: vertex index 7 out of range (valid 0..2)"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n2 0 1\n", "b.off:6: face 0 lists 2 of its 3 vertices"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e400 0\n3 0 1 2\n",
       "b.off:5: vertex 2: expected a coordinate, got '1e400' (out of range)"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n70000 0 1 2\n", "b.off:6: face 0 has 70000 vertices"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "b.off:7: unexpected '3' after the 1 faces"},
      {"OFF\n0 0 0\n", "b.off: empty mesh: no vertices"},
      {"OFF BINARY\n\x01\x02", "b.off:1: binary OFF is not supported"},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 0 2\n", "b.off:7: face uses vertex 0"},
  };
  for (const Case& c : cases) {
    const std::string message = refusal([&] { parseOff(c.text, "b.off"); });
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << "text: " << c.text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

const char* kCubePlyHeader =
    "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 8\nproperty double x\nproperty double y\n"
    "property double z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyReader, AsciiKeepsOrderAndDoublePrecision) {
  LoadReport report;
  expectCube(loadCage(writeTemp("cube_ascii.ply", kCubePlyHeader + std::string(kCubeVertices) + facesText()), &report));
  EXPECT_TRUE(report.warnings.empty());
}

TEST(PlyReader, ElementsInAnyOrderOtherElementsAndPropertiesReadPast) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nelement face 6\r\nproperty uchar flags\r\nproperty list uchar int vertex_indices\r\n"
      "property list uchar float texcoord\r\nelement edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
      "element vertex 8\r\nproperty float nx\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "end_header\r\n" +
      [] {
        std::string faces;
        for (std::size_t f = 0; f < 6; ++f) {
          faces += "7 4";
          for (std::size_t k = 0; k < 4; ++k) faces += ' ' + std::to_string(kCubeFaces[4 * f + k]);
          faces += " 2 0.5 0.5\r\n";
        }
        return faces;
      }() +
      "0 1\r\n" + [] {
        std::string vertices;
        for (const char* line = kCubeVertices; *line;) {
          const char* end = std::strchr(line, '\n');
          vertices += "9 " + std::string(line, end) + "\r\n";
          line = end + 1;
        }
        return vertices;
      }();
  expectCube(parsePly(text, "order.ply"));
}

// The cube as binary PLY with the given byte order and types, written by hand.
template <typename Coordinate, typename Count, typename Index>
std::string binaryCube(std::endian order, const char* coordinate, const char* count, const char* index) {
  std::string bytes =
      std::string("ply\nformat ") + (order == std::endian::little ? "binary_little_endian" : "binary_big_endian") +
      " 1.0\nelement vertex 8\nproperty " + coordinate + " x\nproperty " + coordinate + " y\nproperty " + coordinate +
      " z\nelement face 6\nproperty list " + count + " " + index + " vertex_indices\nend_header\n";
  auto put = [&]<typename T>(T value) {
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    if (order != std::endian::native) std::reverse(raw, raw + sizeof value);
    bytes.append(raw, sizeof value);
  };
  const double positions[8][3] = {
      {0.1, 0.2, 0.30000000000000004}, {1, 1, 1}, {1, 0, 0}, {0, 1, 1}, {1, 1, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 1}};
  for (const auto& p : positions)
    for (double c : p) put(static_cast<Coordinate>(c));
  for (std::size_t f = 0; f < 6; ++f) {
    put(static_cast<Count>(4));
    for (std::size_t k = 0; k < 4; ++k) put(static_cast<Index>(kCubeFaces[4 * f + k]));
  }
  return bytes;
}

TEST(PlyReader, BinaryOfBothByteOrdersAndEveryType) {
  for (const std::endian order : {std::endian::little, std::endian::big}) {
    expectCube(parsePly(binaryCube<double, std::uint8_t, std::int32_t>(order, "double", "uchar", "int"), "d.ply"));
    const Cage f =
        parsePly(binaryCube<float, std::uint32_t, std::uint16_t>(order, "float32", "uint", "ushort"), "f.ply");
    EXPECT_EQ(f.faceVertexIndices, kCubeFaces);
    EXPECT_EQ(f.restPositions(0, 2), static_cast<double>(0.30000000000000004f));  // as stored
    const Cage i =
        parsePly(binaryCube<std::int16_t, std::int8_t, std::uint8_t>(order, "short", "char", "uint8"), "i.ply");
    EXPECT_EQ(i.faceVertexIndices, kCubeFaces);
    EXPECT_EQ(i.restPositions(1, 0), 1.0);
  }
}

TEST(PlyReader, BrokenHeadersAndDataAreRefusedWithOneLine) {
  struct Case {
    std::string text, message;
  };
  const std::string vertex3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face1 = "element face 1\nproperty list uchar int vertex_indices\n";
  const Case cases[] = {
      {"", "b.ply:1: not a PLY file"},
      {"ply\n", "b.ply:1: the header has no end_header line"},
      {"ply\nformat ascii 1.0\nelement vertex 3\n", "b.ply:3: the header has no end_header line"},
      {"ply\nformat ascii 1.0\nelement vertex x\nend_header\n", "b.ply:3: element 'vertex': bad count 'x'"},
      {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "b.ply:3: element 'vertex': bad count '-1'"},
      // The shapes that crashed or hung a general-purpose reader: a mangled
      // keyword, a negative count, face before vertex with stray tokens.
      {"ply\nformat ascii 1.0\nelemnt vertex 3\nproperty float x\n", "b.ply:3: unknown header keyword 'elemnt'"},
      {"ply\nformat binary_little_endian 1.0\nelement face 1 t t\nproperty list uchar int vertex_indices\n"
       "element vertex 3\nend_header\n",
       "b.ply:3: expected 'element NAME COUNT'"},
      {"ply\nformat ascii 1.0\n" + vertex3 + "element face 1\nproperty list float int vertex_indices\nend_header\n",
       "b.ply:8: a list's count type must be an integer type"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n",
       "b.ply:3: element vertex declares 3 elements, more than the 12 bytes of data can hold"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n" + std::string(20, ' '),
       "b.ply:12: the file ends inside element vertex 2"},
      {"ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\n" +
           face1 + "end_header\n0 0 0\n",
       "b.ply:3: element vertex declares 2000000000 elements, more than the 6 bytes of data can hold"},
      {"ply\nformat ascii 1.0\n" + vertex3 + "element junk 99999999999\nend_header\n",
       "b.ply:7: element junk has no properties"},
      {"ply\nformat ascii 1.0\n" + vertex3 +
           "element face 1\nproperty list int int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
       "b.ply:13: negative list length -3"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
       "b.ply:13: expected a uchar value, got '-3'"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
       "b.ply:13: vertex index 5 out of range (valid 0..2)"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n9\n",
       "b.ply:14: unexpected '9' after the last element"},
      {"ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
       "b.ply:13: expected a uchar value, got '300'"},
      {"ply\nformat binary_little_endian 1.0\n" + vertex3 + face1 + "end_header\n" + std::string(36, '\0') + "\x02",
       "b.ply: face 0: face has 2 vertices"},
      {"ply\nformat binary_little_endian 1.0\n" + vertex3 + face1 + "end_header\n" + std::string(36, '\0') + "\x03",
       "b.ply: face 0: list of 3 values, more than the rest of the file holds"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n",
       "b.ply:3: element vertex needs properties x, y and z"},
      {"ply\nformat ascii 2.0\n", "b.ply:2: PLY version '2.0' is not supported"},
  };
  for (const Case& c : cases) {
    const std::string message = refusal([&] { parsePly(c.text, "b.ply"); });
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << "text: " << c.text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CageFiles, MissingFileIsOneLine) {
  for (const char* name : {"missing.off", "missing.ply"}) {
    const std::string message = refusal([&] { loadCage(::testing::TempDir() + "/" + name); });
    EXPECT_NE(message.find(std::string(name) + ": cannot"), std::string::npos) << message;
  }
}

// OpenMesh writes each regression shape it can hold (manifold ones) as OFF,
// ASCII PLY and binary PLY of both byte orders; every file must read back as
// OpenMesh's own mesh: the same points in the same order, the same faces with
// the same first vertex.
using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;

bool toOpenMesh(const Cage& cage, Mesh& mesh) {
  std::vector<Mesh::VertexHandle> handles;
  for (int v = 0; v < cage.vertexCount(); ++v)
    handles.push_back(mesh.add_vertex(Mesh::Point(static_cast<float>(cage.restPositions(v, 0)),
                                                  static_cast<float>(cage.restPositions(v, 1)),
                                                  static_cast<float>(cage.restPositions(v, 2)))));
  std::size_t offset = 0;
  for (int n : cage.faceVertexCounts) {
    std::vector<Mesh::VertexHandle> face;
    for (int k = 0; k < n; ++k) face.push_back(handles[static_cast<std::size_t>(cage.faceVertexIndices[offset++])]);
    if (!mesh.add_face(face).is_valid()) return false;
  }
  return true;
}

TEST(CageFiles, WhatOpenMeshWritesReadsBackAsOpenMeshsMesh) {
  int checked = 0;
  for (const auto& shape : test::regressionShapes()) {
    if (!shape.loadable) continue;
    // OpenMesh asserts on some non-manifold vertices: only clean shapes.
    LoadReport report;
    const Cage cage = loadCage(shape.path, shape.scheme, &report);
    Mesh mesh;
    if (!report.warnings.empty() || !toOpenMesh(cage, mesh)) continue;
    std::vector<int> faces;
    for (const auto fh : mesh.faces())
      for (const auto vh : mesh.fv_range(fh)) faces.push_back(vh.idx());
    struct Variant {
      const char* ext;
      OpenMesh::IO::Options::Flag flags;
    };
    for (const Variant variant :
         {Variant{".off", OpenMesh::IO::Options::Default}, Variant{".ply", OpenMesh::IO::Options::Default},
          Variant{".ply", OpenMesh::IO::Options::Binary},
          Variant{".ply", OpenMesh::IO::Options::Flag(OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::MSB)}}) {
      const std::string path =
          ::testing::TempDir() + "/om_" + shape.name + "_" + std::to_string(variant.flags) + variant.ext;
      ASSERT_TRUE(OpenMesh::IO::write_mesh(mesh, path, OpenMesh::IO::Options(variant.flags), 17)) << path;
      const Cage read = loadCage(path, shape.scheme);
      ASSERT_EQ(read.vertexCount(), static_cast<int>(mesh.n_vertices())) << path;
      for (const auto vh : mesh.vertices())
        for (int c = 0; c < 3; ++c)
          EXPECT_EQ(static_cast<float>(read.restPositions(vh.idx(), c)), mesh.point(vh)[c]) << path;
      EXPECT_EQ(read.faceVertexIndices, faces) << path;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);  // most shapes are clean, four files each
}

}  // namespace
}  // namespace squashpose::cage
