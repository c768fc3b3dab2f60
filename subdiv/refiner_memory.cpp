// The Refiner's memory in closed form. Uniform refinement creates, per level,
// a vertex per vertex, edge and face (Catmull-Clark, bilinear) or per vertex and
// edge (Loop) of the level before; each face of n sides becomes n quads (or 4
// triangles) and each edge two, plus the new edges inside the faces. OpenSubdiv
// keeps every level's topology (for limit output the last level's face
// vertices only); the Refiner's tables and outputs are per vertex of the last
// level; the limit patches are per face of the adaptive refinement, which is
// at most a constant per cage face and isolation level. The bytes per element
// were measured on the bundled cages (refined: peak RSS of `squashpose refine`,
// levels 3-6, rounded up) and on quad spheres of 10k to 160k faces (limit:
// peak RSS of bench/bench_refine_scale.cpp's --peak-once, levels 2-3, fitted
// to within 3% above); see docs/limits.md.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "base/memory_limit.h"
#include "subdiv/refiner.h"

namespace squashpose::subdiv {
namespace {

constexpr std::uint64_t kBytesPerTopologyElement = 72;  // a level's vertices, edges, faces
// Refined output: every level's full topology (incident faces for the normals).
constexpr std::uint64_t kBytesPerOutputVertex = 200;  // tables, stencil rows, positions, normals
constexpr std::uint64_t kBytesPerCageFace = 512;      // a regular limit patch
// Limit output: the levels above the last in full, the last one's face
// vertices, the corners' locations, grids and outputs per vertex of the last.
constexpr std::uint64_t kBytesPerLimitOutputVertex = 128;
constexpr std::uint64_t kBytesPerLimitOutputFace = 16;  // its corners (a triangle cage has twice the faces)
constexpr std::uint64_t kBytesPerLimitCageFace = 720;   // its patch, grid and build-time lists
constexpr std::uint64_t kBytesPerIrregularPointPerIsolation = 12288;  // patches isolating it
constexpr std::uint64_t kBaseBytes = std::uint64_t{8} << 20;          // program, libraries

// The edges OpenSubdiv makes of the faces' sides: a vertex pair that one side
// uses, or two sides in opposite directions, is one edge; OpenSubdiv may split
// a pair used otherwise (non-manifold, same direction, collapsed) into as many
// edges as sides, so those count once per side: exact for manifold cages, an
// upper bound for the rest.
std::uint64_t cageEdges(const cage::Cage& cage) {
  struct Side {
    std::uint64_t key;
    bool forward;
    bool operator<(const Side& o) const { return key < o.key; }
  };
  std::vector<Side> sides;
  sides.reserve(cage.faceVertexIndices.size());
  std::size_t offset = 0;
  for (const int n : cage.faceVertexCounts) {
    for (int k = 0; k < n; ++k) {
      const auto a = static_cast<std::uint32_t>(cage.faceVertexIndices[offset + static_cast<std::size_t>(k)]);
      const auto b = static_cast<std::uint32_t>(cage.faceVertexIndices[offset + static_cast<std::size_t>((k + 1) % n)]);
      sides.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), a < b});
    }
    offset += static_cast<std::size_t>(n);
  }
  std::sort(sides.begin(), sides.end());
  std::uint64_t edges = 0;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const std::size_t uses = j - i;
    const bool collapsed = (sides[i].key >> 32) == (sides[i].key & 0xffffffffu);
    const bool manifold = !collapsed && (uses == 1 || (uses == 2 && sides[i].forward != sides[i + 1].forward));
    edges += manifold ? 1 : uses;
    i = j;
  }
  return edges;
}

// Extraordinary points, each isolated level by level for the limit: vertices
// whose face count is not the regular one (4 quads, 6 triangles), boundary
// vertices included, and faces that are not quads (Catmull-Clark), whose
// centre is one after the first level.
std::uint64_t irregularPoints(const cage::Cage& cage) {
  std::vector<int> valence(static_cast<std::size_t>(cage.vertexCount()), 0);
  for (const int v : cage.faceVertexIndices)
    if (v >= 0 && v < cage.vertexCount()) ++valence[static_cast<std::size_t>(v)];
  const bool loop = cage.scheme == cage::Scheme::Loop;
  const int regular = loop ? 6 : 4;
  auto points =
      static_cast<std::uint64_t>(std::count_if(valence.begin(), valence.end(), [&](int n) { return n != regular; }));
  if (!loop)
    points += static_cast<std::uint64_t>(
        std::count_if(cage.faceVertexCounts.begin(), cage.faceVertexCounts.end(), [](int n) { return n != 4; }));
  return points;
}

}  // namespace

RefinementCounts countRefinement(const cage::Cage& cage, int level) {
  RefinementCounts c;
  c.vertices = static_cast<std::uint64_t>(cage.vertexCount());
  c.edges = cageEdges(cage);
  c.faces = cage.faceVertexCounts.size();
  std::uint64_t corners = cage.faceVertexIndices.size();  // face-vertex pairs of the level
  c.allLevels = c.vertices + c.edges + c.faces;
  const bool loop = cage.scheme == cage::Scheme::Loop;
  for (int l = 0; l < level; ++l) {
    RefinementCounts next;
    if (loop) {
      next.vertices = c.vertices + c.edges;
      next.edges = saturatingMulAdd(2, c.edges, saturatingMulAdd(3, c.faces));
      next.faces = saturatingMulAdd(4, c.faces);
      corners = saturatingMulAdd(3, next.faces);
    } else {
      next.vertices = saturatingMulAdd(1, c.vertices, saturatingMulAdd(1, c.edges, c.faces));
      next.edges = saturatingMulAdd(2, c.edges, corners);
      next.faces = corners;
      corners = saturatingMulAdd(4, next.faces);
    }
    next.allLevels = saturatingMulAdd(1, c.allLevels,
                                      saturatingMulAdd(1, next.vertices, saturatingMulAdd(1, next.edges, next.faces)));
    c = next;
  }
  return c;
}

std::uint64_t estimateRefinerBytes(const cage::Cage& cage, const RefinerOptions& options) {
  const int level = std::clamp(options.level, 0, 6);
  const RefinementCounts counts = countRefinement(cage, level);
  const std::uint64_t isolation = static_cast<std::uint64_t>(std::clamp(options.adaptiveIsolation, 0, 10)) + 1;
  std::uint64_t bytes = kBaseBytes;
  if (options.limit) {
    const std::uint64_t above = level > 0 ? countRefinement(cage, level - 1).allLevels : 0;
    bytes = saturatingMulAdd(kBytesPerTopologyElement, above, bytes);
    bytes = saturatingMulAdd(kBytesPerLimitOutputVertex, counts.vertices, bytes);
    bytes = saturatingMulAdd(kBytesPerLimitOutputFace, counts.faces, bytes);
    bytes = saturatingMulAdd(kBytesPerLimitCageFace, cage.faceVertexCounts.size(), bytes);
  } else {
    bytes = saturatingMulAdd(kBytesPerTopologyElement, counts.allLevels, bytes);
    bytes = saturatingMulAdd(kBytesPerOutputVertex, counts.vertices, bytes);
    bytes = saturatingMulAdd(kBytesPerCageFace, cage.faceVertexCounts.size(), bytes);
  }
  bytes = saturatingMulAdd(kBytesPerIrregularPointPerIsolation * isolation, irregularPoints(cage), bytes);
  return bytes;
}

}  // namespace squashpose::subdiv
