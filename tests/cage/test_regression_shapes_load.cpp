// Every OpenSubdiv regression shape loads with the scheme its name gives, or
// (hierarchical edits only) is refused with a message saying why.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "cage/cage_io.h"
#include "base/error.h"
#include "support/regression_shapes.h"

namespace squashpose::cage {
namespace {

using squashpose::test::RegressionShape;
using squashpose::test::regressionShapes;

class RegressionShapeLoad : public ::testing::TestWithParam<RegressionShape> {};

TEST_P(RegressionShapeLoad, LoadsOrIsRefusedClearly) {
  const RegressionShape& shape = GetParam();
  LoadReport report;
  if (shape.loadable) {
    Cage cage;
    ASSERT_NO_THROW(cage = loadCage(shape.path, shape.scheme, &report)) << shape.name;
    EXPECT_EQ(cage.scheme, shape.scheme);
    EXPECT_GT(cage.vertexCount(), 0);
    EXPECT_GT(cage.faceCount(), 0);
    // The round trip through our writer keeps everything the file said.
    const Cage again = parseObj(writeObjText(cage), shape.name, shape.scheme);
    EXPECT_EQ(again.faceVertexIndices, cage.faceVertexIndices);
    EXPECT_EQ(again.restPositions, cage.restPositions);
    EXPECT_EQ(again.creases.size(), cage.creases.size());
  } else {
    try {
      loadCage(shape.path, shape.scheme, &report);
      FAIL() << shape.name << " loaded, but it should be refused";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(shape.refusal), std::string::npos) << message;
      EXPECT_NE(message.find(shape.name + ".obj:"), std::string::npos) << message;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(OpenSubdiv, RegressionShapeLoad, ::testing::ValuesIn(regressionShapes()),
                         [](const auto& info) { return info.param.name; });

TEST(RegressionShapes, ListMatchesTheDataDirectory) {
  std::set<std::string> onDisk;
  for (const auto& entry : std::filesystem::directory_iterator(squashpose::test::regressionShapesDir()))
    if (entry.path().extension() == ".obj") onDisk.insert(entry.path().stem().string());
  std::set<std::string> listed;
  for (const auto& shape : regressionShapes()) listed.insert(shape.name);
  EXPECT_EQ(listed, onDisk);
  EXPECT_EQ(listed.size(), 122u);
}

TEST(RegressionShapes, SchemeFollowsThePrefix) {
  for (const auto& shape : regressionShapes()) {
    if (shape.name.rfind("catmark_", 0) == 0)
      EXPECT_EQ(shape.scheme, Scheme::CatmullClark);
    else if (shape.name.rfind("loop_", 0) == 0)
      EXPECT_EQ(shape.scheme, Scheme::Loop);
    else
      EXPECT_EQ(shape.scheme, Scheme::Bilinear) << shape.name;
  }
}

TEST(RegressionShapes, TagsAreRead) {
  const std::string dir = squashpose::test::regressionShapesDir();
  const Cage holes = loadCage(dir + "/catmark_hole_test3.obj");
  EXPECT_EQ(holes.holes, (std::vector<int>{15, 2, 7, 8, 9, 5, 13, 14}));
  const Cage chaikin = loadCage(dir + "/catmark_chaikin1.obj");
  EXPECT_EQ(chaikin.creaseMethod, CreaseMethod::Chaikin);
  const Cage normal = loadCage(dir + "/catmark_chaikin0.obj");
  EXPECT_EQ(normal.creaseMethod, CreaseMethod::Uniform);
  const Cage smooth = loadCage(dir + "/catmark_smoothtris1.obj");
  EXPECT_EQ(smooth.triangleSubdivision, TriangleSubdivision::Smooth);
  const Cage crease = loadCage(dir + "/catmark_single_crease.obj");
  ASSERT_FALSE(crease.creases.empty());
  EXPECT_EQ(crease.boundary, std::nullopt);
  LoadReport report;
  const Cage fvar = loadCage(dir + "/catmark_cubes_infsharp.obj", &report);
  bool mentioned = false;
  for (const auto& w : report.warnings) mentioned |= w.find("face-varying") != std::string::npos;
  EXPECT_TRUE(mentioned);
}

TEST(RegressionShapes, NonManifoldShapesWarn) {
  LoadReport report;
  loadCage(squashpose::test::regressionShapesDir() + "/catmark_val2_nonman.obj", &report);
  ASSERT_EQ(report.warnings.size(), 4u);
  EXPECT_NE(report.warnings[0].find("non-manifold edges"), std::string::npos) << report.warnings[0];
  LoadReport poles;
  loadCage(squashpose::test::regressionShapesDir() + "/catmark_nonman_quadpole8.obj", &poles);
  ASSERT_FALSE(poles.warnings.empty());
  EXPECT_NE(poles.warnings[0].find("collapsed edges"), std::string::npos) << poles.warnings[0];
}

}  // namespace
}  // namespace squashpose::cage
