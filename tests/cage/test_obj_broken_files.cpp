// The corpus in tests/cage/broken/: one small file per kind of bad input, each
// refused with one line that names the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <set>
#include <string>

#include "cage/cage_io.h"
#include "base/error.h"

namespace squashpose::cage {
namespace {

struct BrokenFile {
  const char* file;      ///< in tests/cage/broken/
  int line;              ///< line the message names; 0: the problem has no line
  const char* expected;  ///< part of the message
  Scheme scheme = Scheme::CatmullClark;
};

void PrintTo(const BrokenFile& b, std::ostream* out) { *out << b.file; }

const BrokenFile kBrokenFiles[] = {
    {"bad_number.obj", 3, "expected a number, got 'abc'"},
    {"nan_coordinate.obj", 2, "vertex coordinate 'nan' is not finite"},
    {"inf_coordinate.obj", 3, "vertex coordinate '-inf' is not finite"},
    {"face_index_out_of_range.obj", 6, "face index 40 out of range (valid 1..4)"},
    {"face_index_zero.obj", 5, "face index 0 is invalid"},
    {"face_index_too_negative.obj", 5, "face index -5 out of range"},
    {"face_two_vertices.obj", 6, "face has 2 vertices (at least 3 needed)"},
    {"face_repeated_vertex.obj", 6, "face uses vertex 1 twice, not side by side"},
    {"crease_not_an_edge.obj", 7, "crease names edge (0,2), which no face has"},
    {"crease_missing_vertex.obj", 7, "crease names vertex 9, which does not exist (valid 0..3"},
    {"corner_missing_vertex.obj", 6, "corner names vertex 4, which does not exist"},
    {"hole_missing_face.obj", 6, "hole names face 1, which does not exist (valid 0..0"},
    {"negative_crease_sharpness.obj", 6, "negative sharpness '-1'"},
    {"negative_corner_sharpness.obj", 6, "negative sharpness '-0.5'"},
    {"loop_non_triangle.obj", 7, "the Loop scheme needs triangles, but this face has 4 vertices", Scheme::Loop},
    {"empty_mesh.obj", 0, "empty mesh: no vertices"},
    {"no_faces.obj", 0, "empty mesh: no faces"},
    {"unknown_tag.obj", 6, "unknown tag 'sharpen'"},
    {"unknown_statement.obj", 5, "unknown OBJ statement 'q'"},
    {"hierarchical_edit.obj", 6, "'faceedit' is a hierarchical edit, which OpenSubdiv 3 cannot do"},
    {"tag_argument_count.obj", 6, "declares 2/1/0, 3 arguments, but has 2"},
    {"tag_bad_counts.obj", 6, "bad tag counts '2-1-0'"},
    {"crease_odd_vertex_count.obj", 6, "is not of the form 2k/1/0"},
    {"interpolateboundary_out_of_range.obj", 6, "interpolateboundary 5 is not 0"},
    {"creasemethod_unknown.obj", 6, "creasemethod 'sharp' is not"},
    {"vertex_two_coordinates.obj", 2, "vertex needs 3 coordinates, got 2"},
    {"face_vertex_malformed.obj", 5, "bad face vertex '1/1/1/1'"},
    {"bad_face_index.obj", 5, "expected an integer, got 'three'"},
};

std::string brokenDir() { return std::string(SQUASHPOSE_TEST_DIR) + "/broken"; }

class BrokenFileTest : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(BrokenFileTest, IsRefusedWithFileLineAndReason) {
  const BrokenFile& b = GetParam();
  const std::string path = brokenDir() + "/" + b.file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    loadCage(path, b.scheme);
    FAIL() << b.file << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string where = path + (b.line > 0 ? ":" + std::to_string(b.line) + ": " : ": ");
    EXPECT_EQ(message.rfind(where, 0), 0u) << "message does not start with '" << where << "': " << message;
    EXPECT_NE(message.find(b.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenFileTest, ::testing::ValuesIn(kBrokenFiles), [](const auto& info) {
  std::string name = std::filesystem::path(info.param.file).stem().string();
  return name;
});

TEST(BrokenFiles, EveryFileInTheCorpusHasAnExpectation) {
  std::set<std::string> listed;
  for (const BrokenFile& b : kBrokenFiles) listed.insert(b.file);
  std::set<std::string> onDisk;
  for (const auto& entry : std::filesystem::directory_iterator(brokenDir()))
    if (entry.path().extension() == ".obj") onDisk.insert(entry.path().filename().string());
  EXPECT_EQ(listed, onDisk);
}

TEST(BrokenFiles, LoopFileIsFineForCatmullClark) {
  EXPECT_NO_THROW(loadCage(brokenDir() + "/loop_non_triangle.obj", Scheme::CatmullClark));
}

TEST(BrokenFiles, MissingFileIsNamed) {
  const std::string path = brokenDir() + "/does_not_exist.obj";
  try {
    loadCage(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot read: No such file or directory");
  }
}

TEST(BrokenFiles, DirectoryIsRefused) {
  const std::string dir = ::testing::TempDir() + "/directory_named_like_a_cage.obj";
  std::filesystem::create_directories(dir);
  try {
    loadCage(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a cage file");
  }
  std::filesystem::remove(dir);
}

TEST(BrokenFiles, UnknownExtensionIsRefused) {
  try {
    loadCage("cage.stl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown cage file type '.stl'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace squashpose::cage
