// Where each level-L face's corners lie on the limit surface: followed from
// the base faces down OpenSubdiv's uniform refinement, one level at a time,
// exact in integer units of 2^-L (a child vertex is a parent corner, an edge
// midpoint or a face centre).
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "subdiv/refiner_impl.h"

namespace squashpose::subdiv::detail {
namespace {

// Parent faces per item of the threads' work.
constexpr int kFacesPerBlock = 2048;

[[noreturn]] void failAt(int face) {
  throw InputError("refiner: unsupported topology around face " + std::to_string(face));
}

/// One face of the parent level, as its children's corners are found from it.
struct ParentFace {
  const Far::TopologyLevel& level;
  int face;
  Far::ConstIndexArray vertices;
  Far::ConstIndexArray edges;
  const Loc* corners;
  Far::Index faceChild;  ///< INDEX_INVALID for Loop, which splits triangles without one
  int size() const { return vertices.size(); }
};

/// Corner j of a base face: a regular face is one ptex face with its corners at
/// (0,0), (S,0), (S,S), (0,S) (triangles (0,0), (S,0), (0,S)); an irregular
/// face has one ptex face per corner, each with its origin there.
Loc baseCorner(int ptexBase, int j, int n, int regularSize, std::int32_t S) {
  Loc c;
  if (n == regularSize) {
    c.ptex = ptexBase;
    c.a = (regularSize == 4 ? (j == 1 || j == 2) : j == 1) ? S : 0;
    c.b = regularSize == 4 ? ((j == 2 || j == 3) ? S : 0) : (j == 2 ? S : 0);
  } else {
    c.ptex = ptexBase + j;  // corner j is the origin of sub-face j
  }
  return c;
}

FaceCorners baseFaceCorners(const Far::TopologyLevel& l0, const std::vector<int>& ptexBase, int regularSize,
                            std::int32_t S) {
  FaceCorners fc;
  fc.offset.assign(1, 0);
  for (int f = 0; f < l0.GetNumFaces(); ++f) {
    const int n = l0.GetFaceVertices(f).size();
    for (int j = 0; j < n; ++j) fc.corners.push_back(baseCorner(ptexBase[f], j, n, regularSize, S));
    fc.offset.push_back(static_cast<int>(fc.corners.size()));
  }
  return fc;
}

/// The sub-face of an irregular base face that child face `cv` lies in: the
/// corner whose vertex child it holds.
int subFaceOf(const ParentFace& p, Far::ConstIndexArray cv) {
  int sub = -1;
  for (int x = 0; x < cv.size() && sub < 0; ++x)
    for (int j = 0; j < p.size(); ++j)
      if (cv[x] == p.level.GetVertexChildVertex(p.vertices[j])) sub = j;
  if (sub < 0) failAt(p.face);
  return sub;
}

/// A child vertex of an irregular base face in sub-face `sub`, whose ptex face
/// has the corner's vertex at (0,0), the next edge's midpoint at (S,0), the
/// face centre at (S,S) and the previous edge's midpoint at (0,S).
std::optional<Loc> subFaceCorner(const ParentFace& p, int ptex, int sub, Far::Index vertex, std::int32_t S) {
  const int n = p.size();
  const int prev = (sub + n - 1) % n;
  Loc c;
  c.ptex = ptex;
  if (vertex == p.level.GetVertexChildVertex(p.vertices[sub]))
    c.a = 0, c.b = 0;
  else if (vertex == p.level.GetEdgeChildVertex(p.edges[sub]))
    c.a = S, c.b = 0;
  else if (vertex == p.faceChild)
    c.a = S, c.b = S;
  else if (vertex == p.level.GetEdgeChildVertex(p.edges[prev]))
    c.a = 0, c.b = S;
  else
    return std::nullopt;
  return c;
}

/// A child vertex of a face that lies in one ptex face: a parent corner, the
/// midpoint of a parent edge, or the mean of the parent's corners.
std::optional<Loc> innerCorner(const ParentFace& p, int child, Far::Index vertex) {
  const int n = p.size();
  const Loc* pc = p.corners;
  Loc c;
  c.ptex = pc[0].ptex;
  // Child `child` sits at corner `child`; try its own corner and edges first so
  // a face with a repeated vertex (a collapsed edge) still maps right.
  for (int jj = 0; jj < n; ++jj) {
    const int j = (child + (jj == 0 ? 0 : (jj == 1 ? n - 1 : jj - 1))) % n;
    if (vertex == p.level.GetVertexChildVertex(p.vertices[j])) {
      c.a = pc[j].a, c.b = pc[j].b;
      return c;
    }
    if (vertex == p.level.GetEdgeChildVertex(p.edges[j])) {
      const Loc& q = pc[(j + 1) % n];
      c.a = (pc[j].a + q.a) / 2, c.b = (pc[j].b + q.b) / 2;
      return c;
    }
  }
  if (p.faceChild != Far::INDEX_INVALID && vertex == p.faceChild) {
    std::int32_t sa = 0, sb = 0;
    for (int j = 0; j < n; ++j) sa += pc[j].a, sb += pc[j].b;
    c.a = sa / n, c.b = sb / n;
    return c;
  }
  return std::nullopt;
}

/// The corners of level l+1's faces from those of level l's.
FaceCorners childFaceCorners(const Far::TopologyLevel& pl, const Far::TopologyLevel& cl, const FaceCorners& parent,
                             bool baseLevel, const std::vector<int>& ptexBase, cage::Scheme scheme, int regularSize,
                             std::int32_t S, ThreadPool& pool) {
  FaceCorners next;
  next.corners.resize(static_cast<std::size_t>(cl.GetNumFaceVertices()));
  next.offset.assign(cl.GetNumFaces() + 1, 0);
  for (int f = 0; f < cl.GetNumFaces(); ++f) next.offset[f + 1] = next.offset[f] + cl.GetFaceVertices(f).size();
  // The corners of parent face pf's children (and only theirs).
  auto cornersOfChildren = [&](int pf) {
    const ParentFace p{pl,
                       pf,
                       pl.GetFaceVertices(pf),
                       pl.GetFaceEdges(pf),
                       parent.of(pf),
                       scheme == cage::Scheme::Loop ? Far::INDEX_INVALID : pl.GetFaceChildVertex(pf)};
    const bool root = baseLevel && p.size() != regularSize;  // children are the sub-faces
    auto kids = pl.GetFaceChildFaces(pf);
    for (int ci = 0; ci < kids.size(); ++ci) {
      const int cf = kids[ci];
      auto cv = cl.GetFaceVertices(cf);
      const int sub = root ? subFaceOf(p, cv) : -1;
      for (int x = 0; x < cv.size(); ++x) {
        const std::optional<Loc> c =
            root ? subFaceCorner(p, ptexBase[pf] + sub, sub, cv[x], S) : innerCorner(p, ci, cv[x]);
        if (!c) failAt(pf);
        next.corners[next.offset[cf] + x] = *c;
      }
    }
  };
  // Blocks of parent faces go to the threads. The face an error names is the
  // first that fails in face order, so neither the result nor the error
  // depends on the thread count.
  const int parents = pl.GetNumFaces();
  const int blocks = (parents + kFacesPerBlock - 1) / kFacesPerBlock;
  std::vector<int> failedFace(static_cast<std::size_t>(blocks), -1);
  parallelFor(pool, blocks, [&](int block) {
    const int end = std::min(parents, (block + 1) * kFacesPerBlock);
    for (int pf = block * kFacesPerBlock; pf < end; ++pf) {
      try {
        cornersOfChildren(pf);
      } catch (const InputError&) {
        failedFace[static_cast<std::size_t>(block)] = pf;
        return;
      }
    }
  });
  for (const int face : failedFace)
    if (face >= 0) failAt(face);
  return next;
}

}  // namespace

FaceCorners levelFaceCorners(const Far::TopologyRefiner& uniform, const std::vector<int>& ptexBase, cage::Scheme scheme,
                             int level, ThreadPool& pool) {
  const int regularSize = scheme == cage::Scheme::Loop ? 3 : 4;
  const std::int32_t S = 1 << level;
  FaceCorners corners = baseFaceCorners(uniform.GetLevel(0), ptexBase, regularSize, S);
  for (int l = 0; l < level; ++l)
    corners = childFaceCorners(uniform.GetLevel(l), uniform.GetLevel(l + 1), corners, l == 0, ptexBase, scheme,
                               regularSize, S, pool);
  return corners;
}

}  // namespace squashpose::subdiv::detail
