#include "deformer/export_obj_sequence.h"

#include <cstdio>

#include "deformer/export_text.h"

namespace squashpose::deformer {

void objFrameText(const cage::Points3f& positions, const cage::Points3f& normals,
                  int verticesPerFace, const std::vector<int>& faces,
                  const std::string& comment, std::string& out) {
  out.clear();
  if (!comment.empty()) out += "# " + comment + "\n";
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    out += "v ";
    appendNumber(out, positions(v, 0));
    out += ' ';
    appendNumber(out, positions(v, 1));
    out += ' ';
    appendNumber(out, positions(v, 2));
    out += '\n';
  }
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    out += "vn ";
    appendNumber(out, normals(v, 0));
    out += ' ';
    appendNumber(out, normals(v, 1));
    out += ' ';
    appendNumber(out, normals(v, 2));
    out += '\n';
  }
  for (std::size_t f = 0; f + verticesPerFace <= faces.size(); f += verticesPerFace) {
    out += 'f';
    for (int k = 0; k < verticesPerFace; ++k) {
      const long long index = faces[f + k] + 1LL;
      out += ' ';
      appendNumber(out, index);
      out += "//";
      appendNumber(out, index);
    }
    out += '\n';
  }
}

std::string objFrameFileName(const std::string& name, int frame) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%04d", frame);
  return name + "_" + digits + ".obj";
}

}  // namespace squashpose::deformer
