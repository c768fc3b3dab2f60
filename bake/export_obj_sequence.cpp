#include "bake/export_obj_sequence.h"

#include <charconv>
#include <cstdio>
#include <cstring>

#include "base/number_text.h"

namespace squashpose::bake {

namespace {

// Upper bounds of one item's text, so a frame is formatted straight into a
// buffer sized once: a float in shortest form (base/number_text.h), an index
// at most 11 characters.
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

std::size_t objTextBound(const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
                         const std::vector<int>& faces, const std::string& comment) {
  const std::size_t rows = static_cast<std::size_t>(positions.rows() + normals.rows());
  const std::size_t faceCount = verticesPerFace > 0 ? faces.size() / verticesPerFace : 0;
  return comment.size() + 3 + rows * (3 + 3 * (kFloatChars + 1)) +
         faceCount * (2 + verticesPerFace * (2 * kIndexChars + 3));
}

// Writes the frame's text at `p`, which has room for objTextBound(); returns its end.
char* putObjText(char* p, const cage::Points3f& positions, const cage::Points3f& normals, int verticesPerFace,
                 const std::vector<int>& faces, const std::string& comment) {
  const std::size_t faceCount = verticesPerFace > 0 ? faces.size() / verticesPerFace : 0;
  if (!comment.empty()) {
    *p++ = '#';
    *p++ = ' ';
    std::memcpy(p, comment.data(), comment.size());
    p += comment.size();
    *p++ = '\n';
  }
  // Points3f is row-major: a row is three contiguous floats.
  for (Eigen::Index v = 0; v < positions.rows(); ++v) p = putRow(p, "v ", 2, positions.data() + 3 * v);
  for (Eigen::Index v = 0; v < normals.rows(); ++v) p = putRow(p, "vn ", 3, normals.data() + 3 * v);
  for (std::size_t f = 0; f < faceCount; ++f) {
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
  return p;
}

}  // namespace

void objFrameText(const cage::Points3f& positions, const cage::Points3f& normals,
                  int verticesPerFace, const std::vector<int>& faces,
                  const std::string& comment, std::string& out) {
  out.resize(objTextBound(positions, normals, verticesPerFace, faces, comment));
  char* end = putObjText(out.data(), positions, normals, verticesPerFace, faces, comment);
  out.resize(static_cast<std::size_t>(end - out.data()));
}

std::string_view ObjFrameFormatter::format(const cage::Points3f& positions, const cage::Points3f& normals,
                                           int verticesPerFace, const std::vector<int>& faces,
                                           const std::string& comment) {
  const std::size_t bound = objTextBound(positions, normals, verticesPerFace, faces, comment);
  if (bound > capacity_) {
    buffer_.reset(new char[bound]);
    capacity_ = bound;
  }
  const char* end = putObjText(buffer_.get(), positions, normals, verticesPerFace, faces, comment);
  return {buffer_.get(), static_cast<std::size_t>(end - buffer_.get())};
}

std::string objFrameFileName(const std::string& name, int frame) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%04d", frame);
  return name + "_" + digits + ".obj";
}

}  // namespace squashpose::bake
