// OFF and PLY through OpenMesh. OpenMesh builds a half-edge mesh, which cannot
// hold every face a file may list: it drops faces with repeated or invalid
// vertices and moves non-manifold faces onto copies of their vertices. Either
// would renumber the degrees of freedom silently, so the counts OpenMesh ends
// up with are compared with the counts the file's header declares, and any
// difference is refused.
// GCC 12 with sanitizers warns about OpenMesh's property vectors
// (maybe-uninitialized inside the standard library); not our code to fix.
// The warning is GCC's own; clang has no such group.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "cage/cage_io.h"

namespace squashpose::cage {
namespace {

// Double-precision points: the default traits store floats.
struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using DoubleMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

struct DeclaredCounts {
  long long vertices = -1;
  long long faces = -1;
  bool floatCoordinates = false;  // binary float x/y/z: OpenMesh's float reading is exact
};

std::string lowerExtension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// OFF: keyword ([C][N][4][n]OFF), then "V F E" after optional comments.
DeclaredCounts offCounts(std::istream& in, const std::string& path) {
  std::string keyword;
  in >> keyword;
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    throw InputError(path + ":1: not an OFF file (no OFF keyword)");
  if (keyword.find('n') != std::string::npos)
    throw InputError(path + ":1: " + keyword + " (n-dimensional OFF) is not supported");
  DeclaredCounts counts;
  long long edges = 0;
  std::string token;
  std::vector<long long> numbers;
  while (numbers.size() < 3 && in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    if (token == "BINARY")
      throw InputError(path + ": binary OFF is not supported (use ASCII OFF, PLY or OBJ)");
    try {
      std::size_t used = 0;
      numbers.push_back(std::stoll(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw InputError(path + ": bad OFF header: expected vertex, face and edge counts, found '" + token + "'");
    }
  }
  if (numbers.size() < 3) throw InputError(path + ": bad OFF header: missing vertex, face and edge counts");
  counts.vertices = numbers[0];
  counts.faces = numbers[1];
  edges = numbers[2];
  (void)edges;  // OFF's edge count is informational and often 0
  return counts;
}

// PLY: "element vertex N" and "element face N" lines before "end_header".
DeclaredCounts plyCounts(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(path + ":1: not a PLY file (no 'ply' magic line)");
  DeclaredCounts counts;
  counts.faces = 0;
  bool binary = false, doubleCoordinates = false, inVertexElement = false;
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string first, second;
    words >> first;
    if (first == "end_header") {
      if (counts.vertices < 0) throw InputError(path + ": PLY header has no 'element vertex'");
      counts.floatCoordinates = binary && !doubleCoordinates;
      return counts;
    }
    if (first == "format") {
      words >> second;
      binary = second.rfind("binary", 0) == 0;
    }
    if (first == "property" && inVertexElement) {
      words >> second;
      doubleCoordinates |= second == "double" || second == "float64";
    }
    if (first != "element") continue;
    long long n = -1;
    words >> second >> n;
    if (!words || n < 0)
      throw InputError(path + ":" + std::to_string(lineNumber) + ": bad PLY element line '" + line + "'");
    inVertexElement = second == "vertex";
    if (second == "vertex") counts.vertices = n;
    if (second == "face") counts.faces = n;
  }
  throw InputError(path + ": PLY header has no end_header");
}

}  // namespace

Cage readMeshWithOpenMesh(const std::string& path, LoadReport* report) {
  const std::string ext = lowerExtension(path);
  DeclaredCounts declared;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open");
    if (ext == "off")
      declared = offCounts(in, path);
    else if (ext == "ply")
      declared = plyCounts(in, path);
    else
      throw InputError(path + ": OpenMesh reading is for .off and .ply files");
  }
  if (declared.vertices == 0) throw InputError(path + ": empty mesh: no vertices");
  if (declared.faces == 0) throw InputError(path + ": empty mesh: no faces");

  DoubleMesh mesh;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(mesh, path, options))
    throw InputError(path + ": OpenMesh could not read this " + ext + " file");
  if (mesh.n_vertices() == 0)
    throw InputError(path + ": OpenMesh read no vertices from it (its OFF reader accepts no comments and "
                            "wants the counts on the line after OFF)");
  if (static_cast<long long>(mesh.n_vertices()) != declared.vertices ||
      static_cast<long long>(mesh.n_faces()) != declared.faces)
    throw InputError(path + ": the file declares " + std::to_string(declared.vertices) + " vertices and " +
                     std::to_string(declared.faces) + " faces but OpenMesh kept " +
                     std::to_string(mesh.n_vertices()) + " and " + std::to_string(mesh.n_faces()) +
                     ": it drops faces with repeated vertices and copies the vertices of non-manifold "
                     "faces; save the cage as OBJ, which keeps any topology");

  if (report != nullptr && !declared.floatCoordinates)
    report->warnings.push_back(path + ": OpenMesh reads coordinates in single precision; save the cage as "
                                      "OBJ to keep them exactly");

  Cage cage;
  cage.restPositions.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    for (int c = 0; c < 3; ++c) cage.restPositions(vh.idx(), c) = p[c];
  }
  cage.faceVertexCounts.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    // OpenMesh's face circulator starts at the face's first vertex as given
    // to add_face, so each face keeps its first vertex (its parametrisation).
    int n = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      cage.faceVertexIndices.push_back(vh.idx());
      ++n;
    }
    cage.faceVertexCounts.push_back(n);
  }
  return cage;
}

}  // namespace squashpose::cage
