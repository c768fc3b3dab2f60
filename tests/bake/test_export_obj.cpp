// OBJ frames: vertices, normals and faces in the refiner's order, numbers in
// shortest round-trip form, names zero-padded.
#include <gtest/gtest.h>

#include "bake/export_obj_sequence.h"
#include "bake/text_fields.h"
#include "base/number_text.h"

using namespace squashpose;
using namespace squashpose::bake;

TEST(ExportObj, WritesVerticesNormalsAndFaces) {
  squashpose::cage::Points3f p(4, 3), n(4, 3);
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0.1f, 1, -0.0f;
  n.setZero();
  n.col(2).setOnes();
  std::string text;
  objFrameText(p, n, 4, {0, 1, 2, 3}, "frame 1", text);
  EXPECT_EQ(text,
            "# frame 1\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.1 1 0\n"
            "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
            "f 1//1 2//2 3//3 4//4\n");
  // The buffer is reused: a second call replaces the text.
  objFrameText(p.topRows(3), n.topRows(3), 3, {0, 1, 2}, "", text);
  EXPECT_EQ(text, "v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n");
}

TEST(ExportObj, TheFormatterWritesTheSameTextIntoOneBuffer) {
  squashpose::cage::Points3f p(4, 3), n(4, 3);
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0.1f, 1, -0.0f;
  n.setZero();
  n.col(2).setOnes();
  ObjFrameFormatter formatter;
  const std::string_view big = formatter.format(p, n, 4, {0, 1, 2, 3}, "frame 1");
  EXPECT_EQ(big,
            "# frame 1\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.1 1 0\n"
            "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
            "f 1//1 2//2 3//3 4//4\n");
  const char* buffer = big.data();
  // A smaller frame reuses the buffer and ends where its own text ends.
  const std::string_view small = formatter.format(p.topRows(3), n.topRows(3), 3, {0, 1, 2}, "");
  EXPECT_EQ(small, "v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n");
  EXPECT_EQ(small.data(), buffer);
  // A larger one than any before gets room for itself.
  squashpose::cage::Points3f many(1000, 3), up(1000, 3);
  many.setConstant(-1.17549435e-38f);  // the longest float text
  up.setConstant(1.0f);
  std::vector<int> faces(3000);
  for (int i = 0; i < 3000; ++i) faces[i] = 999 - i % 1000;
  const std::string_view large = formatter.format(many, up, 3, faces, "many");
  std::string expected;
  objFrameText(many, up, 3, faces, "many", expected);
  EXPECT_EQ(large, expected);
  const std::string_view firstRow = "# many\nv -1.1754944e-38 -1.1754944e-38 -1.1754944e-38\n";
  EXPECT_EQ(large.substr(0, firstRow.size()), firstRow);
}

TEST(ExportObj, FileNamesAreZeroPadded) {
  EXPECT_EQ(objFrameFileName("ball", 1), "ball_0001.obj");
  EXPECT_EQ(objFrameFileName("ball", 12345), "ball_12345.obj");
  EXPECT_EQ(objFrameFileName("ball", -1), "ball_-001.obj");
}

TEST(ExportText, NumbersRoundTrip) {
  std::string s;
  appendNumber(s, 0.1f);
  s += ' ';
  appendNumber(s, 1.0 / 3.0);
  s += ' ';
  appendNumber(s, -0.0);
  s += ' ';
  appendNumber(s, 1e-30f);
  EXPECT_EQ(s, "0.1 0.3333333333333333 0 1e-30");
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(fileSafe("a b/c.d"), "a_b_c.d");
}
