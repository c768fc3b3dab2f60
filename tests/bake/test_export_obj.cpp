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

// The writer's pieces, joined, are objFrameText's text, whatever the frame's
// size: none, one piece, many pieces with lines of every length at the seams.
TEST(ExportObj, TheWritersPiecesJoinToTheWholeText) {
  squashpose::cage::Points3f p(4, 3), n(4, 3);
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0.1f, 1, -0.0f;
  n.setZero();
  n.col(2).setOnes();
  ObjFrameWriter writer;
  std::string joined;
  std::vector<std::size_t> sizes;
  auto sink = [&](std::string_view piece) {
    joined.append(piece);
    sizes.push_back(piece.size());
  };
  writer.write(p, n, 4, {0, 1, 2, 3}, "frame 1", sink);
  EXPECT_EQ(joined,
            "# frame 1\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.1 1 0\n"
            "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
            "f 1//1 2//2 3//3 4//4\n");
  EXPECT_EQ(sizes.size(), 1u);
  // Nothing at all: no piece.
  joined.clear();
  sizes.clear();
  writer.write(squashpose::cage::Points3f(0, 3), squashpose::cage::Points3f(0, 3), 3, {}, "", sink);
  EXPECT_TRUE(sizes.empty());
  // Many pieces: 40,000 rows of varied lengths, the longest floats included.
  const int count = 40000;
  squashpose::cage::Points3f many(count, 3), up(count, 3);
  for (int i = 0; i < count; ++i) {
    many.row(i) << (i % 7 == 0 ? -1.17549435e-38f : i * 0.37f), -float(i) / 3, i % 2 ? 0.5f : 1e-7f * i;
    up.row(i) << 0, float(i % 3), 1;
  }
  std::vector<int> faces(3 * count);
  for (int i = 0; i < 3 * count; ++i) faces[i] = (count - 1) - (i * 7919) % count;
  joined.clear();
  sizes.clear();
  writer.write(many, up, 3, faces, "many", sink);
  // The expected text line by line, by appending (no buffer, no pieces).
  std::string expected = "# many\n";
  for (const auto* rows : {&many, &up})
    for (int i = 0; i < count; ++i) {
      expected += rows == &many ? "v" : "vn";
      for (int c = 0; c < 3; ++c) {
        expected += ' ';
        expected += numberText((*rows)(i, c));
      }
      expected += "\n";
    }
  for (int f = 0; f < count; ++f) {
    expected += "f";
    for (int k = 0; k < 3; ++k) {
      // Appended piece by piece: GCC 12 misreports " " + std::string under -Wrestrict.
      const std::string index = std::to_string(faces[3 * f + k] + 1);
      expected += ' ';
      expected += index;
      expected += "//";
      expected += index;
    }
    expected += "\n";
  }
  EXPECT_EQ(joined, expected);
  std::string whole;
  objFrameText(many, up, 3, faces, "many", whole);
  EXPECT_EQ(whole, expected);
  ASSERT_GT(sizes.size(), 5u);
  for (std::size_t size : sizes) EXPECT_LE(size, kObjPieceBytes);
  // Every piece but the last ends a line: a reader sees whole lines per piece.
  std::size_t at = 0;
  for (std::size_t size : sizes) {
    at += size;
    EXPECT_EQ(joined[at - 1], '\n') << "piece ending at " << at;
  }
  // The first row: the longest float, and -0 written as 0.
  const std::string_view firstRow = "# many\nv -1.1754944e-38 0 0\n";
  EXPECT_EQ(std::string_view(joined).substr(0, firstRow.size()), firstRow);
}

// A comment longer than a piece still comes out whole.
TEST(ExportObj, ACommentLongerThanAPieceIsWrittenWhole) {
  squashpose::cage::Points3f p(1, 3), n(1, 3);
  p << 1, 2, 3;
  n << 0, 0, 1;
  const std::string comment(kObjPieceBytes + 10, 'c');
  ObjFrameWriter writer;
  std::string joined;
  writer.write(p, n, 3, {}, comment, [&](std::string_view piece) { joined.append(piece); });
  EXPECT_EQ(joined, "# " + comment + "\nv 1 2 3\nvn 0 0 1\n");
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
