#include "bake/export_obj_sequence.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "base/number_text.h"

namespace squashpose::bake {

namespace {

// Upper bounds of one item's text, so a line is formatted straight into the
// buffer once it has room for the longest: a float in shortest form
// (base/number_text.h), an index at most 11 characters.
constexpr std::size_t kFloatChars = kMaxFloatChars;
constexpr std::size_t kIndexChars = 11;

char* putRow(char* p, const char* tag, std::size_t tagLength, const float* xyz) {
  std::memcpy(p, tag, tagLength);
  p += tagLength;
  p = writeNumber(p, xyz[0]);
  *p++ = ' ';
  p = writeNumber(p, xyz[1]);
  *p++ = ' ';
  p = writeNumber(p, xyz[2]);
  *p++ = '\n';
  return p;
}

// The longest line: a "vn" row of three longest floats, or a face row.
std::size_t longestLine(int verticesPerFace, const std::string& comment) {
  const std::size_t row = 3 + 3 * (kFloatChars + 1);
  const std::size_t face = 2 + static_cast<std::size_t>(std::max(verticesPerFace, 0)) * (2 * kIndexChars + 3);
  return std::max({row, face, comment.size() + 3});
}

// Formats the frame line by line into [buffer, buffer + size); whenever the
// next line might not fit, the full part goes to `sink` and the buffer starts
// again. `size` holds at least one longest line.
template <class Sink>
void putObjText(char* buffer, std::size_t size, const cage::Points3f& positions, const cage::Points3f& normals,
                int verticesPerFace, const std::vector<int>& faces, const std::string& comment, Sink&& sink) {
  char* p = buffer;
  char* const last = buffer + size - longestLine(verticesPerFace, comment);
  auto room = [&] {
    if (p <= last) return;
    sink(std::string_view(buffer, static_cast<std::size_t>(p - buffer)));
    p = buffer;
  };
  if (!comment.empty()) {
    *p++ = '#';
    *p++ = ' ';
    std::memcpy(p, comment.data(), comment.size());
    p += comment.size();
    *p++ = '\n';
  }
  // Points3f is row-major: a row is three contiguous floats.
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    room();
    p = putRow(p, "v ", 2, positions.data() + 3 * v);
  }
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    room();
    p = putRow(p, "vn ", 3, normals.data() + 3 * v);
  }
  const std::size_t faceCount = verticesPerFace > 0 ? faces.size() / verticesPerFace : 0;
  for (std::size_t f = 0; f < faceCount; ++f) {
    room();
    *p++ = 'f';
    for (int k = 0; k < verticesPerFace; ++k) {
      const long long index = faces[f * verticesPerFace + k] + 1LL;
      *p++ = ' ';
      char* start = p;
      p = std::to_chars(p, p + kIndexChars, index).ptr;
      *p++ = '/';
      *p++ = '/';
      const std::size_t length = static_cast<std::size_t>(p - 2 - start);
      std::memmove(p, start, length);
      p += length;
    }
    *p++ = '\n';
  }
  if (p > buffer) sink(std::string_view(buffer, static_cast<std::size_t>(p - buffer)));
}

}  // namespace

void objFrameText(const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
                  const std::vector<int>& faces, const std::string& comment, std::string& out) {
  out.clear();
  const std::size_t size = std::max(kObjPieceBytes, 2 * longestLine(verticesPerFace, comment));
  std::unique_ptr<char[]> buffer(new char[size]);
  putObjText(buffer.get(), size, positions, normals, verticesPerFace, faces, comment,
             [&](std::string_view piece) { out.append(piece); });
}

ObjFrameWriter::ObjFrameWriter() : buffer_(new char[kObjPieceBytes]) {}

void ObjFrameWriter::write(const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
                           const std::vector<int>& faces, const std::string& comment, const Sink& sink) {
  if (2 * longestLine(verticesPerFace, comment) > kObjPieceBytes) {
    // A comment or face longer than a piece: not what a bake makes, but
    // still written whole.
    std::string text;
    objFrameText(positions, normals, verticesPerFace, faces, comment, text);
    sink(text);
    return;
  }
  putObjText(buffer_.get(), kObjPieceBytes, positions, normals, verticesPerFace, faces, comment, sink);
}

std::string objFrameFileName(const std::string& name, int frame) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%04d", frame);
  return name + "_" + digits + ".obj";
}

}  // namespace squashpose::bake
