// parseObj on well-formed input: every face format, relative indices, every
// tag form OpenSubdiv's shapes use, and the file's vertex order kept.
#include <gtest/gtest.h>

#include <string>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

const char* kSquare =
    "v 0 0 0\n"
    "v 1 0 0\n"
    "v 1 1 0\n"
    "v 0 1 0\n";

TEST(ObjReader, AllFaceFormatsGiveTheSameFace) {
  for (const char* face : {"f 1 2 3 4", "f 1/1 2/2 3/3 4/4", "f 1/1/1 2/2/2 3/3/3 4/4/4", "f 1//1 2//2 3//3 4//4",
                           "f -4 -3 -2 -1", "f -4/-4/-4 -3/-3/-3 -2//-2 -1/-1"}) {
    const Cage cage = parseObj(std::string(kSquare) + "vt 0 0\nvn 0 0 1\n" + face + "\n", "square.obj");
    EXPECT_EQ(cage.faceVertexCounts, std::vector<int>{4}) << face;
    EXPECT_EQ(cage.faceVertexIndices, (std::vector<int>{0, 1, 2, 3})) << face;
  }
}

TEST(ObjReader, RelativeIndicesCountFromTheVerticesReadSoFar) {
  const Cage cage = parseObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f -3 -2 -1\n"
      "v 1 1 0\n"
      "f -3 -1 -2\n",
      "relative.obj");
  EXPECT_EQ(cage.faceVertexIndices, (std::vector<int>{0, 1, 2, 1, 3, 2}));
}

TEST(ObjReader, FacesMayNameVerticesThatFollow) {
  const Cage cage = parseObj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "forward.obj");
  EXPECT_EQ(cage.vertexCount(), 3);
}

TEST(ObjReader, VertexOrderIsTheFileOrder) {
  // Coincident and unused vertices are kept: nothing is merged or dropped.
  const Cage cage = parseObj(
      "v 5 0 0\nv 0 0 0\nv 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\n"
      "f 2 5 6\nf 3 6 1\n",
      "order.obj");
  ASSERT_EQ(cage.vertexCount(), 6);
  EXPECT_EQ(cage.restPositions(0, 0), 5.0);
  EXPECT_EQ(cage.restPositions(3, 2), 9.0);
  EXPECT_EQ(cage.restPositions(4, 0), 1.0);
  EXPECT_EQ(cage.faceVertexIndices, (std::vector<int>{1, 4, 5, 2, 5, 0}));
}

TEST(ObjReader, FacesKeepTheirFirstVertex) {
  const Cage cage = parseObj(std::string(kSquare) + "f 3 4 1 2\n", "rotated.obj");
  EXPECT_EQ(cage.faceVertexIndices, (std::vector<int>{2, 3, 0, 1}));
}

TEST(ObjReader, IgnoresWhatDoesNotShapeTheCage) {
  const Cage cage = parseObj(
      "# comment\r\n"
      "mtllib a.mtl\r\no thing\r\ng group\r\ns 1\r\nusemtl red\r\n"
      "v 0 0 0 1\r\nv 1 0 0 1\r\nv 0 1 0 0.5   # with w\r\n"
      "vt 0 0\r\nvn 0 0 1\r\nvp 0.5\r\nl 1 2\r\np 1\r\n"
      "\t f  1   2\t3  \r\n"
      "s off",
      "ignored.obj");
  EXPECT_EQ(cage.faceCount(), 1);
  EXPECT_EQ(cage.vertexCount(), 3);
  EXPECT_EQ(cage.restPositions(1, 0), 1.0);
}

TEST(ObjReader, NumbersInEveryUsualForm) {
  const Cage cage = parseObj("v +1 -2.5e-3 .5\nv 1e2 0. -0\nv 1E+2 3 4\nf 1 2 3\n", "numbers.obj");
  EXPECT_EQ(cage.restPositions(0, 0), 1.0);
  EXPECT_EQ(cage.restPositions(0, 1), -2.5e-3);
  EXPECT_EQ(cage.restPositions(0, 2), 0.5);
  EXPECT_EQ(cage.restPositions(1, 0), 100.0);
  EXPECT_EQ(cage.restPositions(2, 0), 100.0);
}

TEST(ObjReader, EveryTagKind) {
  const Cage cage = parseObj(std::string(kSquare) +
                                 "v 2 0 0\nv 2 1 0\n"
                                 "f 1 2 3 4\nf 2 5 6 3\n"
                                 "t crease 2/1/0 0 1 10.000000\n"
                                 "t crease 4/1/0 1 2 4 5 2.5\n"    // two edges, one sharpness
                                 "t crease 4/2/0 2 3 3 0 1 0.5\n"  // two edges, one sharpness each
                                 "t corner 1/1/0 4 3\n"
                                 "t corner 2/2/0 0 5 1 2\n"
                                 "t hole 1/0/0 1\n"
                                 "t interpolateboundary 1/0/0 2 \n"
                                 "t creasemethod 0/0/1 chaikin\n"
                                 "t smoothtriangles 0/0/1 smooth\n",
                             "tags.obj");
  ASSERT_EQ(cage.creases.size(), 5u);
  EXPECT_EQ(cage.creases[0].v0, 0);
  EXPECT_EQ(cage.creases[0].v1, 1);
  EXPECT_EQ(cage.creases[0].sharpness, 10.0f);
  EXPECT_EQ(cage.creases[1].v0, 1);
  EXPECT_EQ(cage.creases[1].v1, 2);
  EXPECT_EQ(cage.creases[2].v0, 4);
  EXPECT_EQ(cage.creases[2].v1, 5);
  EXPECT_EQ(cage.creases[2].sharpness, 2.5f);
  EXPECT_EQ(cage.creases[3].sharpness, 1.0f);
  EXPECT_EQ(cage.creases[4].v0, 3);
  EXPECT_EQ(cage.creases[4].v1, 0);
  EXPECT_EQ(cage.creases[4].sharpness, 0.5f);
  ASSERT_EQ(cage.corners.size(), 3u);
  EXPECT_EQ(cage.corners[0].vertex, 4);
  EXPECT_EQ(cage.corners[0].sharpness, 3.0f);
  EXPECT_EQ(cage.corners[2].vertex, 5);
  EXPECT_EQ(cage.corners[2].sharpness, 2.0f);
  EXPECT_EQ(cage.holes, std::vector<int>{1});
  EXPECT_EQ(cage.boundary, BoundaryInterpolation::EdgeOnly);
  EXPECT_EQ(cage.creaseMethod, CreaseMethod::Chaikin);
  EXPECT_EQ(cage.triangleSubdivision, TriangleSubdivision::Smooth);
}

TEST(ObjReader, OptionalTagsAbsentStayAbsent) {
  const Cage cage = parseObj(std::string(kSquare) + "f 1 2 3 4\n", "plain.obj");
  EXPECT_FALSE(cage.boundary.has_value());
  EXPECT_FALSE(cage.creaseMethod.has_value());
  EXPECT_FALSE(cage.triangleSubdivision.has_value());
  EXPECT_EQ(cage.boundaryOrDefault(), BoundaryInterpolation::EdgeAndCorner);
  EXPECT_EQ(cage.scheme, Scheme::CatmullClark);
}

TEST(ObjReader, TagSpellingsOfOpenSubdiv) {
  const std::string square = std::string(kSquare) + "f 1 2 3 4\n";
  EXPECT_EQ(parseObj(square + "t creasemethod 0/0/1 normal\n", "a").creaseMethod, CreaseMethod::Uniform);
  EXPECT_EQ(parseObj(square + "t creasemethod 0/0/1 uniform\n", "a").creaseMethod, CreaseMethod::Uniform);
  EXPECT_EQ(parseObj(square + "t smoothtriangles 0/0/1 catmark\n", "a").triangleSubdivision,
            TriangleSubdivision::CatmullClark);
  for (int b = 0; b <= 2; ++b)
    EXPECT_EQ(parseObj(square + "t interpolateboundary 1/0/0 " + std::to_string(b) + "\n", "a").boundary,
              static_cast<BoundaryInterpolation>(b));
  // A multi-face hole tag, as catmark_hole_test2 has.
  const Cage holes = parseObj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "f 1 2 3\nf 1 3 4\nf 2 5 3\nt hole 2/0/0 2 0\n",
      "holes.obj");
  EXPECT_EQ(holes.holes, (std::vector<int>{2, 0}));
}

TEST(ObjReader, FaceVaryingTagIsIgnoredWithAWarning) {
  LoadReport report;
  const Cage cage =
      parseObj(std::string(kSquare) + "f 1 2 3 4\nt facevaryinginterpolateboundary 1/0/0 1\n", "fvar.obj", &report);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0].rfind("fvar.obj:6: ", 0), 0u) << report.warnings[0];
}

TEST(ObjReader, SchemeIsTheCallersChoice) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(parseObj(triangle, "t.obj").scheme, Scheme::CatmullClark);
  EXPECT_EQ(parseObj(triangle, "t.obj", Scheme::Loop).scheme, Scheme::Loop);
  EXPECT_EQ(parseObj(triangle, "t.obj", Scheme::Bilinear).scheme, Scheme::Bilinear);
  EXPECT_THROW(parseObj(std::string(kSquare) + "f 1 2 3 4\n", "q.obj", Scheme::Loop), InputError);
}

TEST(ObjReader, CollapsedEdgeIsAcceptedWithAWarning) {
  // A vertex repeated next to itself: OpenSubdiv's quad-pole shapes use it.
  LoadReport report;
  const Cage cage = parseObj(std::string(kSquare) + "f 1 2 3 3\n", "pole.obj", &report);
  EXPECT_EQ(cage.faceVertexIndices, (std::vector<int>{0, 1, 2, 2}));
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("collapsed edges"), std::string::npos) << report.warnings[0];
}

TEST(ObjReader, NameIsUsedInMessages) {
  try {
    parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "my cage");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "my cage:4: face index 4 out of range (valid 1..3)");
  }
}

TEST(ObjReader, LastLineWithoutNewline) {
  EXPECT_EQ(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3", "a").faceCount(), 1);
}

}  // namespace
}  // namespace squashpose::cage
