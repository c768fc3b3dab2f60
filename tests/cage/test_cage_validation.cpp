// validateCage on cages built in code (no file lines: messages name the
// element by its 0-based index), and the warnings for what OpenSubdiv refines.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

Cage twoQuads() {
  Cage cage;
  cage.restPositions.resize(6, 3);
  cage.restPositions << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0;
  cage.faceVertexCounts = {4, 4};
  cage.faceVertexIndices = {0, 1, 2, 3, 1, 4, 5, 2};
  return cage;
}

std::string refusal(const Cage& cage) {
  try {
    validateCage(cage, "code");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(CageValidation, ValidCagePasses) {
  LoadReport report;
  EXPECT_NO_THROW(validateCage(twoQuads(), "code", &report));
  EXPECT_TRUE(report.warnings.empty());
}

TEST(CageValidation, EachProblemIsNamed) {
  {
    Cage c = twoQuads();
    c.faceVertexIndices[5] = 6;
    EXPECT_EQ(refusal(c), "code: face 1: face vertex index 6 out of range (valid 0..5)");
  }
  {
    Cage c = twoQuads();
    c.faceVertexIndices[0] = -1;
    EXPECT_EQ(refusal(c), "code: face 0: face vertex index -1 out of range (valid 0..5)");
  }
  {
    Cage c = twoQuads();
    c.faceVertexIndices[2] = 0;
    EXPECT_NE(refusal(c).find("code: face 0: face uses vertex 0 (0-based) twice"), std::string::npos) << refusal(c);
  }
  {
    Cage c = twoQuads();
    c.faceVertexCounts = {2, 4, 2};
    EXPECT_EQ(refusal(c), "code: face 0: face has 2 vertices (at least 3 needed)");
  }
  {
    Cage c = twoQuads();
    c.faceVertexCounts = {4, 3};
    EXPECT_NE(refusal(c).find("add up to 7 but there are 8"), std::string::npos) << refusal(c);
  }
  {
    Cage c = twoQuads();
    c.faceVertexCounts = {4, 5};
    EXPECT_NE(refusal(c).find("add up to more than the 8"), std::string::npos) << refusal(c);
  }
  {
    Cage c = twoQuads();
    c.restPositions(3, 1) = std::nan("");
    EXPECT_EQ(refusal(c), "code: vertex 3 has a coordinate that is not finite (nan)");
  }
  {
    Cage c = twoQuads();
    c.scheme = Scheme::Loop;
    EXPECT_EQ(refusal(c), "code: face 0: the Loop scheme needs triangles, but this face has 4 vertices");
  }
  {
    Cage c = twoQuads();
    c.creases = {{0, 1, 1.0f}, {0, 2, 1.0f}};
    EXPECT_EQ(refusal(c), "code: crease 1: crease names edge (0,2), which no face has");
  }
  {
    Cage c = twoQuads();
    c.creases = {{1, 1, 1.0f}};
    EXPECT_NE(refusal(c).find("same vertex twice"), std::string::npos) << refusal(c);
  }
  {
    Cage c = twoQuads();
    c.creases = {{1, 2, -2.0f}};
    EXPECT_EQ(refusal(c), "code: crease 0: negative crease sharpness -2");
  }
  {
    Cage c = twoQuads();
    c.creases = {{1, 2, NAN}};
    EXPECT_EQ(refusal(c), "code: crease 0: crease sharpness is not a finite number");
  }
  {
    Cage c = twoQuads();
    c.corners = {{6, 1.0f}};
    EXPECT_EQ(refusal(c), "code: corner 0: corner names vertex 6, which does not exist (valid 0..5, 0-based)");
  }
  {
    Cage c = twoQuads();
    c.corners = {{5, -1.0f}};
    EXPECT_EQ(refusal(c), "code: corner 0: negative corner sharpness -1");
  }
  {
    Cage c = twoQuads();
    c.holes = {0, 2};
    EXPECT_EQ(refusal(c), "code: hole 1: hole names face 2, which does not exist (valid 0..1, 0-based)");
  }
  {
    Cage c = twoQuads();
    c.boundary = static_cast<BoundaryInterpolation>(7);
    EXPECT_EQ(refusal(c), "code: boundary interpolation 7 is not 0, 1 or 2");
  }
  EXPECT_EQ(refusal(Cage{}), "code: empty mesh: no vertices");
  {
    Cage c = twoQuads();
    c.faceVertexCounts.clear();
    c.faceVertexIndices.clear();
    EXPECT_EQ(refusal(c), "code: empty mesh: no faces");
  }
}

TEST(CageValidation, LinesAreUsedWhenKnown) {
  Cage c = twoQuads();
  c.creases = {{0, 2, 1.0f}};
  CageSourceLines lines;
  lines.creases = {17};
  try {
    validateCage(c, "box.obj", lines);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "box.obj:17: crease names edge (0,2), which no face has");
  }
}

TEST(CageValidation, LoopTrianglesAndBilinearAnything) {
  Cage tri;
  tri.scheme = Scheme::Loop;
  tri.restPositions.resize(3, 3);
  tri.restPositions << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  tri.faceVertexCounts = {3};
  tri.faceVertexIndices = {0, 1, 2};
  EXPECT_NO_THROW(validateCage(tri, "tri"));
  Cage quads = twoQuads();
  quads.scheme = Scheme::Bilinear;
  EXPECT_NO_THROW(validateCage(quads, "quads"));
}

// Topologies OpenSubdiv 3.5's TopologyRefinerFactory accepts (checked against
// it): warned about, not refused.
TEST(CageValidation, NonManifoldIsAWarning) {
  auto warningsOf = [](const Cage& c) {
    LoadReport report;
    validateCage(c, "nm", &report);
    return report.warnings;
  };
  {
    // Three triangles on the edge (0,1).
    Cage c;
    c.restPositions.resize(5, 3);
    c.restPositions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
    c.faceVertexCounts = {3, 3, 3};
    c.faceVertexIndices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    const auto w = warningsOf(c);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w[0].rfind("nm: 1 non-manifold edges (more than two faces), e.g. (0,1)", 0), 0u) << w[0];
  }
  {
    // Two triangles walking (0,1) the same way: inconsistent winding.
    Cage c;
    c.restPositions.resize(4, 3);
    c.restPositions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0;
    c.faceVertexCounts = {3, 3};
    c.faceVertexIndices = {0, 1, 2, 0, 1, 3};
    const auto w = warningsOf(c);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("inconsistent winding"), std::string::npos) << w[0];
  }
  {
    // Two triangles touching at vertex 0 only: a bowtie.
    Cage c;
    c.restPositions.resize(5, 3);
    c.restPositions << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
    c.faceVertexCounts = {3, 3};
    c.faceVertexIndices = {0, 1, 2, 0, 3, 4};
    const auto w = warningsOf(c);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].rfind("nm: 1 non-manifold vertices", 0), 0u) << w[0];
  }
  {
    // An unused vertex keeps its number.
    Cage c = twoQuads();
    c.restPositions.conservativeResize(7, 3);
    c.restPositions.row(6) << 5, 5, 5;
    const auto w = warningsOf(c);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("vertices used by no face"), std::string::npos) << w[0];
  }
}

TEST(CageValidation, WarningsNeedNoReport) {
  Cage c = twoQuads();
  c.faceVertexIndices = {0, 1, 2, 3, 0, 1, 5, 4};  // (0,1) walked twice the same way
  EXPECT_NO_THROW(validateCage(c, "no report"));
}

}  // namespace
}  // namespace squashpose::cage
