// The OBJ writer: deterministic text (same cage, same bytes) that reads back to
// the identical cage, tags and their presence included.
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

#include "cage/cage_io.h"
#include "base/error.h"
#include "base/file_io.h"
#include "base/number_text.h"

namespace squashpose::cage {
namespace {

const char* creaseMethodWord(CreaseMethod m) { return m == CreaseMethod::Chaikin ? "chaikin" : "normal"; }
const char* triangleWord(TriangleSubdivision t) { return t == TriangleSubdivision::Smooth ? "smooth" : "catmark"; }

}  // namespace

std::string writeObjText(const Cage& cage) {
  std::size_t total = 0;
  for (int n : cage.faceVertexCounts) total += static_cast<std::size_t>(n < 0 ? 0 : n);
  if (total != cage.faceVertexIndices.size())
    throw InputError("cannot write cage: face vertex counts add up to " + std::to_string(total) + " but there are " +
                     std::to_string(cage.faceVertexIndices.size()) + " face vertex indices");
  std::string out;
  out.reserve(static_cast<std::size_t>(cage.vertexCount()) * 48 + total * 8 + 256);
  out += "# squashpose cage: " + std::to_string(cage.vertexCount()) + " vertices, " + std::to_string(cage.faceCount()) +
         " faces\n";
  for (int v = 0; v < cage.vertexCount(); ++v) {
    out += 'v';
    for (int c = 0; c < 3; ++c) {
      const double x = cage.restPositions(v, c);
      if (!std::isfinite(x))
        throw InputError("cannot write cage: vertex " + std::to_string(v) + " has a coordinate that is not finite");
      out += ' ';
      appendNumber(out, x);
    }
    out += '\n';
  }
  std::size_t offset = 0;
  for (int n : cage.faceVertexCounts) {
    out += 'f';
    for (int k = 0; k < n; ++k) {
      out += ' ';
      out += std::to_string(cage.faceVertexIndices[offset++] + 1);
    }
    out += '\n';
  }
  for (const EdgeCrease& c : cage.creases) {
    out += "t crease 2/1/0 " + std::to_string(c.v0) + ' ' + std::to_string(c.v1) + ' ';
    appendNumber(out, c.sharpness);
    out += '\n';
  }
  for (const VertexCorner& c : cage.corners) {
    out += "t corner 1/1/0 " + std::to_string(c.vertex) + ' ';
    appendNumber(out, c.sharpness);
    out += '\n';
  }
  if (!cage.holes.empty()) {
    out += "t hole " + std::to_string(cage.holes.size()) + "/0/0";
    for (int f : cage.holes) out += ' ' + std::to_string(f);
    out += '\n';
  }
  if (cage.boundary) out += "t interpolateboundary 1/0/0 " + std::to_string(static_cast<int>(*cage.boundary)) + '\n';
  if (cage.creaseMethod) out += std::string("t creasemethod 0/0/1 ") + creaseMethodWord(*cage.creaseMethod) + '\n';
  if (cage.triangleSubdivision)
    out += std::string("t smoothtriangles 0/0/1 ") + triangleWord(*cage.triangleSubdivision) + '\n';
  return out;
}

void saveObj(const Cage& cage, const std::string& path) { writeFileAtomically(path, writeObjText(cage)); }

}  // namespace squashpose::cage
