#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cage/cage_io.h"
#include "base/error.h"
#include "deformer/per_vertex.h"
#include "scene/per_vertex_files.h"
#include "fixtures.h"
#include "support/scratch_dir.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;
namespace fs = std::filesystem;

namespace {

class PerVertex : public ::testing::Test {
 protected:
  void SetUp() override {
    dir =
        test::scratchDir(std::string("per-vertex-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir / "walk");
    cage = test::makeCube();
    for (int f = 1; f <= 3; ++f) {
      cage::Cage c = cage;
      c.restPositions.col(1) *= 1 + 0.1 * f;
      write(f, cage::writeObjText(c));
    }
  }
  void TearDown() override { fs::remove_all(dir); }
  void write(int frame, const std::string& text) {
    std::ofstream(dir / "walk" / formatFramePath("walk_%04d.obj", frame)) << text;
  }
  std::string error(int first, int last) {
    try {
      loadPerVertexSequence("walk/walk_%04d.obj", first, last, cage, dir.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir;
  cage::Cage cage;
};

}  // namespace

TEST(FramePath, Patterns) {
  EXPECT_EQ(formatFramePath("walk_%04d.obj", 7), "walk_0007.obj");
  EXPECT_EQ(formatFramePath("f%d.obj", 123), "f123.obj");
  EXPECT_EQ(formatFramePath("100%%_%03d.ply", 5), "100%_005.ply");
  EXPECT_THROW(formatFramePath("walk.obj", 1), InputError);
  EXPECT_THROW(formatFramePath("a%d_%d.obj", 1), InputError);
  EXPECT_THROW(formatFramePath("a%s.obj", 1), InputError);
}

TEST_F(PerVertex, LoadsFramesInOrderRelativeToTheScene) {
  const PerVertexAnimation a = loadPerVertexSequence("walk/walk_%04d.obj", 1, 3, cage, dir.string());
  EXPECT_EQ(a.pattern, "walk/walk_%04d.obj");
  EXPECT_EQ(a.firstFrame, 1);
  ASSERT_EQ(a.positions.size(), 3u);
  EXPECT_NEAR(a.positions[2](7, 1), 0.5 * 1.3, 1e-12);
  EXPECT_NEAR(a.positions[0](7, 0), 0.5, 1e-12);
  EXPECT_NO_THROW(validatePerVertex(a, {1, 3}, 8));
  EXPECT_THROW(validatePerVertex(a, {1, 4}, 8), InputError);
  EXPECT_EQ(&baseCageAt(a, cage.restPositions, 2), &a.positions[1]);
}

TEST_F(PerVertex, VertexCountMismatchNamesTheFile) {
  cage::Cage c = cage;
  c.restPositions.conservativeResize(9, 3);
  c.restPositions.row(8) << 0, 0, 0;
  write(2, cage::writeObjText(c));
  const std::string m = error(1, 3);
  EXPECT_NE(m.find("walk_0002.obj: 9 vertices, the cage has 8"), std::string::npos) << m;
}

TEST_F(PerVertex, TopologyMismatchNamesTheFileAndFace) {
  cage::Cage c = cage;
  std::swap(c.faceVertexIndices[8], c.faceVertexIndices[9]);  // face 3 reordered
  write(3, cage::writeObjText(c));
  const std::string m = error(1, 3);
  EXPECT_NE(m.find("walk_0003.obj: face 3 differs from the cage's"), std::string::npos) << m;
}

TEST_F(PerVertex, MissingFrameAndBadRange) {
  EXPECT_NE(error(1, 4).find("walk_0004.obj"), std::string::npos);
  EXPECT_NE(error(3, 1).find("before first frame"), std::string::npos);
}
