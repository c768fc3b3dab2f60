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
