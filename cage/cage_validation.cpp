// validateCage: everything OpenSubdiv's Far::TopologyRefinerFactory would
// reject (or silently ignore, like a crease on a missing edge) is refused here
// with a message a user can act on; what it refines anyway (non-manifold edges
// and vertices, inconsistent winding, unused vertices) becomes a warning.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "cage/cage_io.h"
#include "base/error.h"
#include "base/number_text.h"

namespace squashpose::cage {
namespace {

// Vtr::VALENCE_LIMIT in OpenSubdiv 3.5: faces with more vertices, and vertices
// with more incident edges or faces, make TopologyRefinerFactory fail.
constexpr int kValenceLimit = (1 << 16) - 1;

// How many example elements a warning lists before it stops.
constexpr int kWarningExamples = 3;

class Locator {
 public:
  Locator(const std::string& name, const CageSourceLines& lines) : name_(name), lines_(lines) {}

  std::string face(int f) const { return at(lines_.faces, f, "face"); }
  std::string crease(int i) const { return at(lines_.creases, i, "crease"); }
  std::string corner(int i) const { return at(lines_.corners, i, "corner"); }
  std::string hole(int i) const { return at(lines_.holes, i, "hole"); }
  std::string file() const { return name_ + ": "; }

 private:
  // "name:12: " when the line is known, else "name: face 11: " (0-based).
  std::string at(const std::vector<int>& lines, int index, const char* what) const {
    if (index >= 0 && index < static_cast<int>(lines.size()))
      return name_ + ":" + std::to_string(lines[static_cast<std::size_t>(index)]) + ": ";
    return name_ + ": " + what + " " + std::to_string(index) + ": ";
  }

  const std::string& name_;
  const CageSourceLines& lines_;
};

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (std::uint64_t{lo} << 32) | hi;
}

std::string edgeName(std::uint64_t key) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "(%u,%u)", static_cast<unsigned>(key >> 32),
                static_cast<unsigned>(key & 0xffffffffu));
  return buffer;
}

// One use of an edge by a face, in the face's winding direction.
struct EdgeUse {
  std::uint64_t key;
  bool forward;  // true when the face walks it from the lower vertex index
  bool operator<(const EdgeUse& o) const { return key != o.key ? key < o.key : forward < o.forward; }
};

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      auto& p = parent[static_cast<std::size_t>(x)];
      p = parent[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

void checkFaces(const Cage& cage, const Locator& at, LoadReport* report) {
  std::size_t collapsedEdges = 0;
  const int vertexCount = cage.vertexCount();
  std::size_t offset = 0;
  std::vector<int> sorted;
  for (int f = 0; f < cage.faceCount(); ++f) {
    const int n = cage.faceVertexCounts[static_cast<std::size_t>(f)];
    if (n < 3) throw InputError(at.face(f) + "face has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (n > kValenceLimit)
      throw InputError(at.face(f) + "face has " + std::to_string(n) + " vertices (OpenSubdiv allows at most " +
                       std::to_string(kValenceLimit) + ")");
    if (offset + static_cast<std::size_t>(n) > cage.faceVertexIndices.size())
      throw InputError(at.file() + "face vertex counts add up to more than the " +
                       std::to_string(cage.faceVertexIndices.size()) + " face vertex indices");
    sorted.assign(cage.faceVertexIndices.begin() + static_cast<std::ptrdiff_t>(offset),
                  cage.faceVertexIndices.begin() + static_cast<std::ptrdiff_t>(offset) + n);
    for (int v : sorted)
      if (v < 0 || v >= vertexCount)
        throw InputError(at.face(f) + "face vertex index " + std::to_string(v) + " out of range (valid 0.." +
                         std::to_string(vertexCount - 1) + ")");
    // Collapse vertices repeated next to themselves (collapsed edges, which
    // OpenSubdiv refines); any vertex still repeated makes a figure-eight face.
    sorted.clear();
    for (int k = 0; k < n; ++k) {
      const int v = cage.faceVertexIndices[offset + static_cast<std::size_t>(k)];
      if (v != cage.faceVertexIndices[offset + static_cast<std::size_t>((k + 1) % n)])
        sorted.push_back(v);
      else
        ++collapsedEdges;
    }
    std::sort(sorted.begin(), sorted.end());
    const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeat != sorted.end())
      throw InputError(at.face(f) + "face uses vertex " + std::to_string(*repeat) +
                       " (0-based) twice, not side by side (only a collapsed edge, a vertex repeated next to "
                       "itself, is allowed)");
    if (cage.scheme == Scheme::Loop && n != 3)
      throw InputError(at.face(f) + "the Loop scheme needs triangles, but this face has " + std::to_string(n) +
                       " vertices");
    offset += static_cast<std::size_t>(n);
  }
  if (offset != cage.faceVertexIndices.size())
    throw InputError(at.file() + "face vertex counts add up to " + std::to_string(offset) + " but there are " +
                     std::to_string(cage.faceVertexIndices.size()) + " face vertex indices");
  if (report != nullptr && collapsedEdges > 0)
    report->warnings.push_back(at.file() + std::to_string(collapsedEdges) +
                               " collapsed edges (a face repeats a vertex next to itself); OpenSubdiv refines "
                               "them as degenerate edges");
}

void checkPositions(const Cage& cage, const Locator& at) {
  for (int v = 0; v < cage.vertexCount(); ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(cage.restPositions(v, c)))
        throw InputError(at.file() + "vertex " + std::to_string(v) + " has a coordinate that is not finite (" +
                         std::to_string(cage.restPositions(v, c)) + ")");
}

void checkSharpness(float s, const std::string& where, const char* what) {
  if (!std::isfinite(s)) throw InputError(where + what + " sharpness is not a finite number");
  if (s < 0.0f) throw InputError(where + "negative " + what + " sharpness " + readableNumber(s));
}

void checkTags(const Cage& cage, const Locator& at, const std::vector<EdgeUse>& uses) {
  const int vertexCount = cage.vertexCount();
  const std::string validVertices = " (valid 0.." + std::to_string(vertexCount - 1) + ", 0-based)";
  auto vertexExists = [&](int v) { return v >= 0 && v < vertexCount; };

  for (std::size_t i = 0; i < cage.creases.size(); ++i) {
    const EdgeCrease& c = cage.creases[i];
    const std::string where = at.crease(static_cast<int>(i));
    for (int v : {c.v0, c.v1})
      if (!vertexExists(v))
        throw InputError(where + "crease names vertex " + std::to_string(v) + ", which does not exist" + validVertices);
    const std::uint64_t key = edgeKey(c.v0, c.v1);
    if (c.v0 == c.v1)
      throw InputError(where + "crease names " + edgeName(key) + ", which is not an edge (same vertex twice)");
    const auto found = std::lower_bound(uses.begin(), uses.end(), EdgeUse{key, false});
    if (found == uses.end() || found->key != key)
      throw InputError(where + "crease names edge " + edgeName(key) + ", which no face has");
    checkSharpness(c.sharpness, where, "crease");
  }
  for (std::size_t i = 0; i < cage.corners.size(); ++i) {
    const VertexCorner& c = cage.corners[i];
    const std::string where = at.corner(static_cast<int>(i));
    if (!vertexExists(c.vertex))
      throw InputError(where + "corner names vertex " + std::to_string(c.vertex) + ", which does not exist" +
                       validVertices);
    checkSharpness(c.sharpness, where, "corner");
  }
  for (std::size_t i = 0; i < cage.holes.size(); ++i) {
    const int f = cage.holes[i];
    if (f < 0 || f >= cage.faceCount())
      throw InputError(at.hole(static_cast<int>(i)) + "hole names face " + std::to_string(f) +
                       ", which does not exist (valid 0.." + std::to_string(cage.faceCount() - 1) + ", 0-based)");
  }
  if (cage.boundary) {
    const int b = static_cast<int>(*cage.boundary);
    if (b < 0 || b > 2)
      throw InputError(at.file() + "boundary interpolation " + std::to_string(b) + " is not 0, 1 or 2");
  }
}

// Appends "3 non-manifold edges, e.g. (1,2) (4,5): what" when count > 0.
void warn(LoadReport* report, const Locator& at, std::size_t count, const std::string& what,
          const std::vector<std::string>& examples, const std::string& consequence) {
  if (report == nullptr || count == 0) return;
  std::string line = at.file() + std::to_string(count) + " " + what + ", e.g.";
  for (const auto& e : examples) line += " " + e;
  report->warnings.push_back(line + "; " + consequence);
}

void checkManifoldness(const Cage& cage, const Locator& at, const std::vector<EdgeUse>& uses, LoadReport* report) {
  // Edges: more than two faces, or two faces walking it the same way.
  std::size_t nonManifoldEdges = 0, misWound = 0;
  std::vector<std::string> nonManifoldExamples, misWoundExamples;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i, forward = 0;
    while (j < uses.size() && uses[j].key == uses[i].key) forward += uses[j++].forward ? 1 : 0;
    const std::size_t faces = j - i;
    if (faces > 2) {
      if (nonManifoldExamples.size() < kWarningExamples) nonManifoldExamples.push_back(edgeName(uses[i].key));
      ++nonManifoldEdges;
    } else if (faces == 2 && forward != 1) {
      if (misWoundExamples.size() < kWarningExamples) misWoundExamples.push_back(edgeName(uses[i].key));
      ++misWound;
    }
    i = j;
  }
  warn(report, at, nonManifoldEdges, "non-manifold edges (more than two faces)", nonManifoldExamples,
       "OpenSubdiv refines them as non-manifold (sharp) edges");
  warn(report, at, misWound, "edges walked the same way by both their faces (inconsistent winding)", misWoundExamples,
       "OpenSubdiv refines them as non-manifold (sharp) edges");

  // Vertices: the face corners around a vertex must form one fan, i.e. be
  // connected through the edges they share at that vertex.
  struct CornerEdge {
    std::uint64_t key;  // the edge
    int vertex;         // the corner's vertex
    int corner;         // index into faceVertexIndices
    bool operator<(const CornerEdge& o) const {
      return key != o.key ? key < o.key : vertex != o.vertex ? vertex < o.vertex : corner < o.corner;
    }
  };
  const std::size_t cornerCount = cage.faceVertexIndices.size();
  std::vector<CornerEdge> cornerEdges;
  cornerEdges.reserve(2 * cornerCount);
  std::vector<int> valence(static_cast<std::size_t>(cage.vertexCount()), 0);
  std::size_t offset = 0;
  for (int n : cage.faceVertexCounts) {
    for (int k = 0; k < n; ++k) {
      const int v = cage.faceVertexIndices[offset + static_cast<std::size_t>(k)];
      const int next = cage.faceVertexIndices[offset + static_cast<std::size_t>((k + 1) % n)];
      const int prev = cage.faceVertexIndices[offset + static_cast<std::size_t>((k + n - 1) % n)];
      const int corner = static_cast<int>(offset) + k;
      cornerEdges.push_back({edgeKey(v, next), v, corner});
      cornerEdges.push_back({edgeKey(v, prev), v, corner});
      ++valence[static_cast<std::size_t>(v)];
    }
    offset += static_cast<std::size_t>(n);
  }
  for (int v = 0; v < cage.vertexCount(); ++v)
    if (valence[static_cast<std::size_t>(v)] > kValenceLimit)
      throw InputError(at.file() + "vertex " + std::to_string(v) + " is used by " +
                       std::to_string(valence[static_cast<std::size_t>(v)]) + " faces (OpenSubdiv allows at most " +
                       std::to_string(kValenceLimit) + ")");
  std::sort(cornerEdges.begin(), cornerEdges.end());
  UnionFind fans(cornerCount);
  for (std::size_t i = 1; i < cornerEdges.size(); ++i)
    if (cornerEdges[i].key == cornerEdges[i - 1].key && cornerEdges[i].vertex == cornerEdges[i - 1].vertex)
      fans.unite(cornerEdges[i].corner, cornerEdges[i - 1].corner);
  std::vector<int> firstFan(static_cast<std::size_t>(cage.vertexCount()), -1);
  std::vector<char> flagged(static_cast<std::size_t>(cage.vertexCount()), 0);
  std::size_t nonManifoldVertices = 0, unused = 0;
  std::vector<std::string> vertexExamples, unusedExamples;
  for (std::size_t c = 0; c < cornerCount; ++c) {
    const auto v = static_cast<std::size_t>(cage.faceVertexIndices[c]);
    const int fan = fans.find(static_cast<int>(c));
    if (firstFan[v] < 0) {
      firstFan[v] = fan;
    } else if (firstFan[v] != fan && !flagged[v]) {
      flagged[v] = 1;
      if (vertexExamples.size() < kWarningExamples) vertexExamples.push_back(std::to_string(v));
      ++nonManifoldVertices;
    }
  }
  for (int v = 0; v < cage.vertexCount(); ++v)
    if (firstFan[static_cast<std::size_t>(v)] < 0) {
      if (unusedExamples.size() < kWarningExamples) unusedExamples.push_back(std::to_string(v));
      ++unused;
    }
  if (report != nullptr) report->nonManifold += nonManifoldEdges + misWound + nonManifoldVertices;
  warn(report, at, nonManifoldVertices, "non-manifold vertices (faces around them form several fans)", vertexExamples,
       "OpenSubdiv refines them as non-manifold (sharp) vertices");
  warn(report, at, unused, "vertices used by no face (0-based)", unusedExamples,
       "they are kept, unrefined, so vertex numbering stays as in the file");
}

}  // namespace

void validateCage(const Cage& cage, const std::string& name, const CageSourceLines& lines, LoadReport* report) {
  const Locator at(name, lines);
  if (cage.vertexCount() == 0) throw InputError(at.file() + "empty mesh: no vertices");
  if (cage.faceCount() == 0) throw InputError(at.file() + "empty mesh: no faces");
  checkPositions(cage, at);
  checkFaces(cage, at, report);

  std::vector<EdgeUse> uses;
  uses.reserve(cage.faceVertexIndices.size());
  std::size_t offset = 0;
  for (int n : cage.faceVertexCounts) {
    for (int k = 0; k < n; ++k) {
      const int a = cage.faceVertexIndices[offset + static_cast<std::size_t>(k)];
      const int b = cage.faceVertexIndices[offset + static_cast<std::size_t>((k + 1) % n)];
      uses.push_back({edgeKey(a, b), a < b});
    }
    offset += static_cast<std::size_t>(n);
  }
  std::sort(uses.begin(), uses.end());

  checkTags(cage, at, uses);
  checkManifoldness(cage, at, uses, report);
}

void validateCage(const Cage& cage, const std::string& name, LoadReport* report) {
  validateCage(cage, name, CageSourceLines{}, report);
}

}  // namespace squashpose::cage
