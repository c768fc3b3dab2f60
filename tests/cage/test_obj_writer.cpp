// writeObjText / saveObj: what is written reads back as the identical cage,
// the text is deterministic, and a save is atomic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <unistd.h>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

// Bit-exact equality of the cage written and the cage read back, under the
// project's one rule for zero (base/number_text.h): -0 is written "0" and
// reads back as +0, so a zero of either sign matches a +0 and nothing else
// (NegativeZeroIsWrittenAsZero pins the text); every other value keeps every bit.
template <typename Real>
bool sameBits(Real a, Real b) {
  if (a == 0 && b == 0) return std::signbit(a) == false || std::signbit(b) == false;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectIdentical(const Cage& a, const Cage& b) {
  EXPECT_EQ(a.scheme, b.scheme);
  EXPECT_EQ(a.faceVertexCounts, b.faceVertexCounts);
  EXPECT_EQ(a.faceVertexIndices, b.faceVertexIndices);
  ASSERT_EQ(a.restPositions.rows(), b.restPositions.rows());
  for (Eigen::Index i = 0; i < a.restPositions.size(); ++i)
    EXPECT_TRUE(sameBits(a.restPositions.data()[i], b.restPositions.data()[i]))
        << i << ": " << a.restPositions.data()[i] << " vs " << b.restPositions.data()[i];
  ASSERT_EQ(a.creases.size(), b.creases.size());
  for (std::size_t i = 0; i < a.creases.size(); ++i) {
    EXPECT_EQ(a.creases[i].v0, b.creases[i].v0);
    EXPECT_EQ(a.creases[i].v1, b.creases[i].v1);
    EXPECT_TRUE(sameBits(a.creases[i].sharpness, b.creases[i].sharpness));
  }
  ASSERT_EQ(a.corners.size(), b.corners.size());
  for (std::size_t i = 0; i < a.corners.size(); ++i) {
    EXPECT_EQ(a.corners[i].vertex, b.corners[i].vertex);
    EXPECT_TRUE(sameBits(a.corners[i].sharpness, b.corners[i].sharpness));
  }
  EXPECT_EQ(a.holes, b.holes);
  EXPECT_EQ(a.boundary, b.boundary);
  EXPECT_EQ(a.creaseMethod, b.creaseMethod);
  EXPECT_EQ(a.triangleSubdivision, b.triangleSubdivision);
}

TEST(ObjWriter, NegativeZeroIsWrittenAsZero) {
  Cage cage;
  cage.restPositions.resize(3, 3);
  cage.restPositions << -0.0, 0.0, 1, 1, -0.0, 0, 0, 1, -0.0;
  cage.faceVertexCounts = {3};
  cage.faceVertexIndices = {0, 1, 2};
  const std::string text = writeObjText(cage);
  EXPECT_NE(text.find("\nv 0 0 1\nv 1 0 0\nv 0 1 0\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0"), std::string::npos) << text;
}

// Two quads and a triangle with awkward coordinates and every tag.
Cage taggedCage() {
  Cage cage;
  cage.restPositions.resize(7, 3);
  cage.restPositions << 0.1, 0.2, 0.30000000000000004,  //
      1.0 / 3.0, -0.0, 1e-310,                          // a subnormal
      1e300, -2.5, std::nextafter(1.0, 2.0),            //
      0, 1, 0,                                          //
      2, 0, std::numeric_limits<double>::min(),         //
      2, 1, -std::numeric_limits<double>::max(),        //
      3, 0.5, 123456789.123456789;
  cage.faceVertexCounts = {4, 4, 3};
  cage.faceVertexIndices = {0, 1, 2, 3, 1, 4, 5, 2, 4, 6, 5};
  cage.creases = {{0, 1, 10.0f}, {1, 2, 0.1f}, {4, 5, 1.0f / 3.0f}};
  cage.corners = {{3, 2.5f}, {6, 0.0f}};
  cage.holes = {2, 0};
  cage.boundary = BoundaryInterpolation::None;
  cage.creaseMethod = CreaseMethod::Chaikin;
  cage.triangleSubdivision = TriangleSubdivision::Smooth;
  return cage;
}

TEST(ObjWriter, RoundTripIsExactWithEveryTag) {
  const Cage cage = taggedCage();
  expectIdentical(parseObj(writeObjText(cage), "round.obj"), cage);
}

TEST(ObjWriter, EveryOptionalTagValueRoundTrips) {
  Cage cage = taggedCage();
  for (auto b : {BoundaryInterpolation::None, BoundaryInterpolation::EdgeAndCorner, BoundaryInterpolation::EdgeOnly})
    for (auto m : {CreaseMethod::Uniform, CreaseMethod::Chaikin})
      for (auto t : {TriangleSubdivision::CatmullClark, TriangleSubdivision::Smooth}) {
        cage.boundary = b;
        cage.creaseMethod = m;
        cage.triangleSubdivision = t;
        expectIdentical(parseObj(writeObjText(cage), "round.obj"), cage);
      }
}

TEST(ObjWriter, AbsentTagsStayAbsent) {
  Cage cage = taggedCage();
  cage.boundary.reset();
  cage.creaseMethod.reset();
  cage.triangleSubdivision.reset();
  cage.creases.clear();
  cage.corners.clear();
  cage.holes.clear();
  const std::string text = writeObjText(cage);
  EXPECT_EQ(text.find("\nt "), std::string::npos) << text;
  expectIdentical(parseObj(text, "plain.obj"), cage);
}

TEST(ObjWriter, RandomDoublesRoundTripExactly) {
  std::mt19937_64 random(12345);
  Cage cage;
  const int n = 2000;
  cage.restPositions.resize(n, 3);
  for (Eigen::Index i = 0; i < cage.restPositions.size(); ++i) {
    // Random bit patterns cover every exponent; non-finite ones are redrawn.
    double x;
    do {
      const std::uint64_t bits = random();
      std::memcpy(&x, &bits, sizeof x);
    } while (!std::isfinite(x));
    cage.restPositions.data()[i] = x;
  }
  for (int f = 0; f + 2 < n; f += 3) {
    cage.faceVertexCounts.push_back(3);
    for (int k = 0; k < 3; ++k) cage.faceVertexIndices.push_back(f + k);
  }
  cage.faceVertexCounts.push_back(3);
  cage.faceVertexIndices.insert(cage.faceVertexIndices.end(), {n - 2, n - 1, 0});
  expectIdentical(parseObj(writeObjText(cage), "random.obj"), cage);
}

TEST(ObjWriter, TextIsDeterministicAndStable) {
  const Cage cage = taggedCage();
  const std::string text = writeObjText(cage);
  EXPECT_EQ(text, writeObjText(parseObj(text, "again.obj")));
  EXPECT_NE(text.find("\nv 0.1 0.2 0.30000000000000004\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nf 1 2 3 4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt crease 2/1/0 1 2 0.1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt corner 1/1/0 3 2.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt hole 2/0/0 2 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt interpolateboundary 1/0/0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt creasemethod 0/0/1 chaikin\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt smoothtriangles 0/0/1 smooth\n"), std::string::npos) << text;
}

TEST(ObjWriter, RefusesNonFiniteCoordinates) {
  Cage cage = taggedCage();
  cage.restPositions(2, 1) = std::nan("");
  EXPECT_THROW(writeObjText(cage), InputError);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SaveObj, WritesAndLoadsBack) {
  const std::string path = ::testing::TempDir() + "/saved_cage.obj";
  const Cage cage = taggedCage();
  saveObj(cage, path);
  EXPECT_EQ(readFile(path), writeObjText(cage));
  expectIdentical(loadCage(path), cage);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));
  std::filesystem::remove(path);
}

TEST(SaveObj, OverwritesAnExistingFileWhole) {
  const std::string path = ::testing::TempDir() + "/overwritten_cage.obj";
  { std::ofstream(path) << std::string(100000, '#'); }
  const Cage cage = taggedCage();
  saveObj(cage, path);
  EXPECT_EQ(readFile(path), writeObjText(cage));
  std::filesystem::remove(path);
}

TEST(SaveObj, FailureThrowsAndLeavesNoTemporary) {
  const std::string dir = ::testing::TempDir() + "/no_such_dir_for_cage";
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/cage.obj";
  try {
    saveObj(taggedCage(), path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write", 0), 0u) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(SaveObj, FailedRenameKeepsThePreviousFileAndRemovesTheTemporary) {
  // The destination is a non-empty directory, so rename() fails after the
  // temporary file has been written.
  const std::string dir = ::testing::TempDir() + "/cage_dir_target.obj";
  std::filesystem::create_directories(dir + "/keep");
  EXPECT_THROW(saveObj(taggedCage(), dir), InputError);
  EXPECT_TRUE(std::filesystem::exists(dir + "/keep"));
  EXPECT_FALSE(std::filesystem::exists(dir + ".tmp." + std::to_string(::getpid())));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace squashpose::cage
