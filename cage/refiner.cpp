// Refiner: all OpenSubdiv work happens in the constructor, which turns the
// cage's topology into the flat tables of refiner_tables.h; evaluate() only
// runs the kernels on them (see refiner_tables.h for the per-frame steps).
#include "cage/refiner.h"

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include "base/error.h"
#include "cage/refiner_pool.h"
#include "cage/refiner_tables.h"
#include "cage/refiner_topology.h"

namespace squashpose::cage {

namespace {

namespace Osd = OpenSubdiv::OPENSUBDIV_VERSION;
namespace Far = Osd::Far;
using detail::Range;
using detail::Tables;

constexpr int kMaxLevel = 6;
constexpr int kMaxIsolation = 10;
constexpr int kMaxThreads = 64;

[[noreturn]] void fail(const std::string& what) { throw InputError("refiner: " + what); }

/// A level-L face corner on the limit surface: ptex face and (a, b) / 2^L.
struct Loc {
  int ptex = -1;
  std::int32_t a = 0;
  std::int32_t b = 0;
};

// Records OpenSubdiv's refinement as stencil rows instead of computing values:
// Interpolate() calls Clear() then AddWithWeight() for each child vertex in the
// order it computes them, and a row may read children computed before it.
struct Recorder {
  std::vector<int> dst, offsets, src;
  std::vector<double> weights;
};

struct RecordedVertex {
  int id = 0;
  Recorder* rec = nullptr;
  void Clear() {
    rec->dst.push_back(id);
    rec->offsets.push_back(static_cast<int>(rec->src.size()));
  }
  void AddWithWeight(const RecordedVertex& s, double w) {
    rec->src.push_back(s.id);
    rec->weights.push_back(w);
  }
};

std::vector<Range> splitEven(int count, int parts) {
  std::vector<Range> r(parts);
  for (int t = 0; t < parts; ++t) {
    r[t].begin = static_cast<int>(static_cast<long long>(count) * t / parts);
    r[t].end = static_cast<int>(static_cast<long long>(count) * (t + 1) / parts);
  }
  return r;
}

// Split [0, cost.size()) into contiguous parts of about equal total cost, with
// `head` extra cost already on part 0.
std::vector<Range> splitByCost(const std::vector<double>& cost, int parts, double head) {
  double total = head;
  for (double c : cost) total += c;
  std::vector<Range> r(parts);
  int i = 0;
  double acc = head;
  const int n = static_cast<int>(cost.size());
  for (int t = 0; t < parts; ++t) {
    r[t].begin = i;
    const double target = total * (t + 1) / parts;
    while (i < n && (t == parts - 1 || acc + 0.5 * cost[i] <= target)) acc += cost[i++];
    r[t].end = i;
  }
  return r;
}

}  // namespace

struct Refiner::Impl {
  RefinerOptions options;
  Scheme scheme = Scheme::CatmullClark;
  int cageVertices = 0;
  int outputVertices = 0;
  int level = 0;
  int verticesPerFace = 4;
  std::vector<int> faces;

  // Kept for evaluateLimitAt(): the limit patches and their lookup.
  std::unique_ptr<Far::TopologyRefiner> adaptive;
  std::unique_ptr<Far::PatchTable> patches;
  std::unique_ptr<Far::PatchMap> patchMap;
  std::vector<int> ptexBase;     ///< per base face, first ptex face
  std::vector<int> ptexFace;     ///< per ptex face, base face
  std::vector<int> ptexSub;      ///< per ptex face, sub-face within the base face
  std::vector<int> faceSize;     ///< per base face
  std::vector<Loc> vertexLoc;    ///< per output vertex (ptex -1: in no output face)

  Tables tables;
  mutable std::vector<double> points;
  mutable std::vector<std::vector<float>> gridScratch;
  mutable std::mutex mutex;
  std::unique_ptr<detail::WorkerPool> pool;

  void build(const Cage& cage);
  void buildControlStencils();
  const Far::PatchTable::PatchHandle* find(const Loc& l) const {
    const double s = static_cast<double>(1 << level);
    return patchMap->FindPatch(l.ptex, l.a / s, l.b / s);
  }
};

void Refiner::Impl::buildControlStencils() {
  // Every point a patch refers to, numbered as the patch table numbers them:
  // the adaptive hierarchy's vertices level after level, then the patches'
  // local points. Refined vertices are recorded from OpenSubdiv's own
  // refinement one level at a time (each row reads the level above or rows
  // before it); flattening them to the cage with Far::StencilTableFactory
  // costs seconds on cages with many extraordinary vertices.
  const int levels = adaptive->GetNumLevels();
  std::vector<int> levelOffset(levels + 1, 0);
  for (int l = 0; l < levels; ++l) levelOffset[l + 1] = levelOffset[l] + adaptive->GetLevel(l).GetNumVertices();
  Recorder rec;
  {
    std::vector<std::vector<RecordedVertex>> vs(levels);
    for (int l = 0; l < levels; ++l) {
      vs[l].resize(adaptive->GetLevel(l).GetNumVertices());
      for (std::size_t i = 0; i < vs[l].size(); ++i) vs[l][i] = {levelOffset[l] + static_cast<int>(i), &rec};
    }
    Far::PrimvarRefinerReal<double> primvar(*adaptive);
    for (int l = 1; l < levels; ++l) {
      RecordedVertex* src = vs[l - 1].data();
      RecordedVertex* dst = vs[l].data();
      primvar.Interpolate(l, src, dst);
    }
    rec.offsets.push_back(static_cast<int>(rec.src.size()));
  }
  tables.cpDst = rec.dst;
  tables.cpOffsets = rec.offsets;
  tables.cpIndices = rec.src;
  tables.cpWeights = rec.weights;
  if (tables.cpOffsets.empty()) tables.cpOffsets.assign(1, 0);
  if (const auto* local = patches->GetLocalPointStencilTable<double>()) {
    const auto& sizes = local->GetSizes();
    const auto& idx = local->GetControlIndices();
    const auto& w = local->GetWeights();
    const auto& off = local->GetOffsets();
    for (std::size_t s = 0; s < sizes.size(); ++s) {
      for (int e = 0; e < sizes[s]; ++e) {
        tables.cpIndices.push_back(idx[off[s] + e]);
        tables.cpWeights.push_back(w[off[s] + e]);
      }
      tables.cpDst.push_back(levelOffset[levels] + static_cast<int>(s));
      tables.cpOffsets.push_back(static_cast<int>(tables.cpIndices.size()));
    }
  }
  tables.controlPoints = levelOffset[levels] + patches->GetNumLocalPoints();
  if (static_cast<int>(tables.cpDst.size()) != tables.controlPoints - cageVertices)
    throw std::logic_error("refiner: " + std::to_string(tables.cpDst.size()) + " control stencils for " +
                           std::to_string(tables.controlPoints - cageVertices) + " points");
}

void Refiner::Impl::build(const Cage& cage) {
  const RefinerOptions& o = options;
  if (o.level < 0 || o.level > kMaxLevel)
    fail("level " + std::to_string(o.level) + " out of range (0.." + std::to_string(kMaxLevel) + ")");
  if (o.adaptiveIsolation < 0 || o.adaptiveIsolation > kMaxIsolation)
    fail("adaptiveIsolation " + std::to_string(o.adaptiveIsolation) + " out of range (0.." +
         std::to_string(kMaxIsolation) + ")");
  if (o.threads < 1 || o.threads > kMaxThreads)
    fail("threads " + std::to_string(o.threads) + " out of range (1.." + std::to_string(kMaxThreads) + ")");
  if (cage.restPositions.rows() != cage.vertexCount()) fail("rest positions do not match the vertex count");

  scheme = cage.scheme;
  level = o.level;
  cageVertices = cage.vertexCount();
  tables.limit = o.limit;
  tables.cageVertices = cageVertices;
  const int L = level;
  const std::int32_t S = 1 << L;

  // --- limit patches (also used by refined output: regular patches there are
  // exactly the B-spline patches whose subdivision is the refinement) ---
  adaptive = detail::makeTopologyRefiner(cage);
  Far::PatchTableFactory::Options po(static_cast<unsigned>(o.adaptiveIsolation));
  po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  po.useInfSharpPatch = true;                  // as Bfr: sharp creases are regular boundaries
  po.generateLegacySharpCornerPatches = false;  // as Bfr: smooth corners stay smooth
  po.generateVaryingTables = false;
  po.SetPatchPrecision<double>();
  adaptive->RefineAdaptive(po.GetRefineAdaptiveOptions());
  patches.reset(Far::PatchTableFactory::Create(*adaptive, po));
  if (!patches) fail("OpenSubdiv could not build limit patches for the cage");
  patchMap = std::make_unique<Far::PatchMap>(*patches);
  buildControlStencils();

  const Far::TopologyLevel& base = adaptive->GetLevel(0);
  const int nf = base.GetNumFaces();
  const int regularSize = scheme == Scheme::Loop ? 3 : 4;
  {
    Far::PtexIndices ptex(*adaptive);
    ptexBase.resize(nf);
    faceSize.resize(nf);
    for (int f = 0; f < nf; ++f) {
      ptexBase[f] = ptex.GetFaceId(f);
      faceSize[f] = base.GetFaceVertices(f).size();
      const int count = faceSize[f] == regularSize ? 1 : faceSize[f];
      for (int s = 0; s < count; ++s) {
        ptexFace.push_back(f);
        ptexSub.push_back(s);
      }
    }
  }

  // --- uniform refinement: output topology and OpenSubdiv's level-L order ---
  std::unique_ptr<Far::TopologyRefiner> uniform = detail::makeTopologyRefiner(cage);
  {
    Far::TopologyRefiner::UniformOptions uo(L);
    uo.fullTopologyInLastLevel = true;
    uniform->RefineUniform(uo);
  }
  const Far::TopologyLevel& last = uniform->GetLevel(L);
  outputVertices = last.GetNumVertices();

  // Corner locations of every face, level by level, exact in units of 2^-L.
  std::vector<int> cornerOffset;
  std::vector<Loc> corners;
  {
    const Far::TopologyLevel& l0 = uniform->GetLevel(0);
    cornerOffset.assign(1, 0);
    for (int f = 0; f < nf; ++f) {
      const int n = l0.GetFaceVertices(f).size();
      for (int j = 0; j < n; ++j) {
        Loc c;
        if (n == regularSize) {
          c.ptex = ptexBase[f];
          c.a = (regularSize == 4 ? (j == 1 || j == 2) : j == 1) ? S : 0;
          c.b = regularSize == 4 ? ((j == 2 || j == 3) ? S : 0) : (j == 2 ? S : 0);
        } else {
          c.ptex = ptexBase[f] + j;  // corner j is the origin of sub-face j
        }
        corners.push_back(c);
      }
      cornerOffset.push_back(static_cast<int>(corners.size()));
    }
    for (int l = 0; l < L; ++l) {
      const Far::TopologyLevel& pl = uniform->GetLevel(l);
      const Far::TopologyLevel& cl = uniform->GetLevel(l + 1);
      std::vector<Loc> next(static_cast<std::size_t>(cl.GetNumFaceVertices()));
      std::vector<int> nextOffset(cl.GetNumFaces() + 1, 0);
      for (int f = 0; f < cl.GetNumFaces(); ++f) nextOffset[f + 1] = nextOffset[f] + cl.GetFaceVertices(f).size();
      for (int pf = 0; pf < pl.GetNumFaces(); ++pf) {
        auto pv = pl.GetFaceVertices(pf);
        auto pe = pl.GetFaceEdges(pf);
        const int n = pv.size();
        const Loc* pc = corners.data() + cornerOffset[pf];
        const bool root = l == 0 && n != regularSize;  // children are the sub-faces
        // Loop splits triangles into triangles: there is no face-child vertex.
        const Far::Index faceChild = scheme == Scheme::Loop ? Far::INDEX_INVALID : pl.GetFaceChildVertex(pf);
        auto kids = pl.GetFaceChildFaces(pf);
        for (int ci = 0; ci < kids.size(); ++ci) {
          const int cf = kids[ci];
          auto cv = cl.GetFaceVertices(cf);
          int sub = -1;
          if (root) {
            for (int x = 0; x < cv.size() && sub < 0; ++x)
              for (int j = 0; j < n; ++j)
                if (cv[x] == pl.GetVertexChildVertex(pv[j])) sub = j;
            if (sub < 0) fail("unsupported topology around face " + std::to_string(pf));
          }
          for (int x = 0; x < cv.size(); ++x) {
            Loc c;
            bool found = false;
            if (root) {
              c.ptex = ptexBase[pf] + sub;
              const int prev = (sub + n - 1) % n;
              if (cv[x] == pl.GetVertexChildVertex(pv[sub])) {
                c.a = 0, c.b = 0, found = true;
              } else if (cv[x] == pl.GetEdgeChildVertex(pe[sub])) {
                c.a = S, c.b = 0, found = true;
              } else if (cv[x] == faceChild) {
                c.a = S, c.b = S, found = true;
              } else if (cv[x] == pl.GetEdgeChildVertex(pe[prev])) {
                c.a = 0, c.b = S, found = true;
              }
            } else {
              c.ptex = pc[0].ptex;
              // Child ci sits at corner ci; try its own corner and edges first so a
              // face with a repeated vertex (a collapsed edge) still maps right.
              for (int jj = 0; jj < n && !found; ++jj) {
                const int j = (ci + (jj == 0 ? 0 : (jj == 1 ? n - 1 : jj - 1))) % n;
                if (cv[x] == pl.GetVertexChildVertex(pv[j])) {
                  c.a = pc[j].a, c.b = pc[j].b, found = true;
                } else if (cv[x] == pl.GetEdgeChildVertex(pe[j])) {
                  const Loc& q = pc[(j + 1) % n];
                  c.a = (pc[j].a + q.a) / 2, c.b = (pc[j].b + q.b) / 2, found = true;
                }
              }
              if (!found && faceChild != Far::INDEX_INVALID && cv[x] == faceChild) {
                std::int32_t sa = 0, sb = 0;
                for (int j = 0; j < n; ++j) sa += pc[j].a, sb += pc[j].b;
                c.a = sa / n, c.b = sb / n, found = true;
              }
            }
            if (!found) fail("unsupported topology around face " + std::to_string(pf));
            next[nextOffset[cf] + x] = c;
          }
        }
      }
      corners = std::move(next);
      cornerOffset = std::move(nextOffset);
    }
  }

  // --- output faces: level-L faces that are not holes and have a limit surface ---
  const int nfL = last.GetNumFaces();
  std::vector<char> isOutputFace(nfL, 0);
  std::vector<char> used(outputVertices, 0);
  vertexLoc.assign(outputVertices, Loc{});
  std::vector<int> nativeFaces;
  int nativeSize = 0;
  bool mixed = false;
  for (int f = 0; f < nfL; ++f) {
    if (last.IsFaceHole(f)) continue;
    auto fv = last.GetFaceVertices(f);
    const Loc* c = corners.data() + cornerOffset[f];
    const int n = fv.size();
    bool samePtex = true;
    double ca = 0, cb = 0;
    for (int j = 0; j < n; ++j) {
      samePtex = samePtex && c[j].ptex == c[0].ptex;
      ca += c[j].a;
      cb += c[j].b;
    }
    const double s = static_cast<double>(S);
    const auto* h = samePtex ? patchMap->FindPatch(c[0].ptex, ca / n / s, cb / n / s)
                             : patchMap->FindPatch(c[0].ptex, 0.5, 0.5);
    if (!h) continue;
    isOutputFace[f] = 1;
    if (nativeSize == 0) nativeSize = n;
    mixed = mixed || n != nativeSize;
    for (int j = 0; j < n; ++j) {
      nativeFaces.push_back(fv[j]);
      if (!used[fv[j]]) {
        used[fv[j]] = 1;
        vertexLoc[fv[j]] = c[j];
      }
    }
    nativeFaces.push_back(-1);  // separator, faces may differ in size at level 0
  }
  // Faces as the caller sees them.
  {
    mixed = mixed || (nativeSize != 3 && nativeSize != 4 && nativeSize != 0);
    const bool tri = o.triangulate || mixed || nativeSize == 3;
    verticesPerFace = tri ? 3 : 4;
    faces.clear();
    std::size_t i = 0;
    while (i < nativeFaces.size()) {
      std::size_t j = i;
      while (nativeFaces[j] >= 0) ++j;
      const int n = static_cast<int>(j - i);
      if (!tri) {
        faces.insert(faces.end(), nativeFaces.begin() + static_cast<std::ptrdiff_t>(i),
                     nativeFaces.begin() + static_cast<std::ptrdiff_t>(j));
      } else {
        for (int k = 1; k + 1 < n; ++k) {
          faces.push_back(nativeFaces[i]);
          faces.push_back(nativeFaces[i + k]);
          faces.push_back(nativeFaces[i + k + 1]);
        }
      }
      i = j + 1;
    }
  }

  // --- who writes each output vertex ---
  std::vector<char> needsRow(outputVertices, 0);     // refined value from stencil rows
  std::vector<char> needsFaceNormal(outputVertices, 0);
  std::vector<int> gridOfPatch(patches->GetNumPatchesTotal(), -1);
  std::vector<int> order;  // vertices in first-use order, so ownership is deterministic
  order.reserve(outputVertices);
  {
    std::vector<char> seen(outputVertices, 0);
    for (int v : nativeFaces)
      if (v >= 0 && !seen[v]) seen[v] = 1, order.push_back(v);
  }
  for (int v = 0; v < outputVertices; ++v) {
    if (!used[v]) {
      needsRow[v] = 1;
      tables.zeroNormal.push_back(v);
    }
  }
  tables.genOffsets.assign(1, 0);
  const bool catmark = scheme == Scheme::CatmullClark;
  for (int v : order) {
    const Loc& l = vertexLoc[v];
    const auto* h = find(l);
    if (!h) {  // cannot happen for a corner of a face that has a patch; stay safe
      needsRow[v] = 1;
      tables.zeroNormal.push_back(v);
      continue;
    }
    const Far::PatchParam param = patches->GetPatchParam(*h);
    const auto type = patches->GetPatchDescriptor(*h).GetType();
    const double s = static_cast<double>(S);
    double u = l.a / s, w = l.b / s;
    // Grid patch: a regular B-spline patch whose domain holds a whole block of
    // level-L vertices.
    const int k = L - param.GetDepth();
    if (catmark && type == Far::PatchDescriptor::REGULAR && k >= 0 && k <= detail::kMaxGridDepth) {
      double ps = u, pt = w;
      param.Normalize(ps, pt);
      const int n = 1 << k;
      const double fi = ps * n, fj = pt * n;
      const int i = static_cast<int>(std::lround(fi)), j = static_cast<int>(std::lround(fj));
      if (std::abs(fi - i) < 1e-9 && std::abs(fj - j) < 1e-9 && i >= 0 && j >= 0 && i <= n && j <= n) {
        int& g = gridOfPatch[h->patchIndex];
        if (g < 0) {
          g = static_cast<int>(tables.grids.size());
          detail::GridPatch gp{};
          auto cvs = patches->GetPatchVertices(*h);
          for (int q = 0; q < 16; ++q) gp.cv[q] = cvs[q];
          gp.k = static_cast<std::uint8_t>(k);
          const int bnd = param.GetBoundary();
          gp.ufold = static_cast<std::uint8_t>(((bnd >> 3) & 1) | (((bnd >> 1) & 1) << 1));
          gp.vfold = static_cast<std::uint8_t>((bnd & 1) | (((bnd >> 2) & 1) << 1));
          gp.owned = static_cast<int>(tables.gridOwned.size());
          tables.gridOwned.resize(tables.gridOwned.size() + static_cast<std::size_t>((n + 1) * (n + 1)), -1);
          tables.grids.push_back(gp);
        }
        const detail::GridPatch& gp = tables.grids[g];
        tables.gridOwned[gp.owned + j * (n + 1) + i] = v;
        if (!o.limit) {
          // The grid sees the 4 faces around a vertex on its border only when no
          // boundary or sharp edge is there and all 4 are output faces.
          const int bnd = param.GetBoundary();
          bool local = true;
          if (j == 0 && (bnd & 1)) local = false;
          if (i == n && (bnd & 2)) local = false;
          if (j == n && (bnd & 4)) local = false;
          if (i == 0 && (bnd & 8)) local = false;
          if (i == 0 || j == 0 || i == n || j == n) {
            auto vf = last.GetVertexFaces(v);
            if (last.IsVertexBoundary(v) || vf.size() != 4) local = false;
            for (int q = 0; q < vf.size() && local; ++q)
              if (!isOutputFace[vf[q]]) local = false;
          }
          if (!local) needsFaceNormal[v] = 1;
        }
        continue;
      }
    }
    if (o.limit) {
      double wp[20], wu[20], wv[20];
      patches->EvaluateBasis<double>(*h, u, w, wp, wu, wv);
      auto cvs = patches->GetPatchVertices(*h);
      for (int q = 0; q < cvs.size(); ++q) {
        tables.genIndices.push_back(cvs[q]);
        tables.genWeights.push_back(wp[q]);
        tables.genWeights.push_back(wu[q]);
        tables.genWeights.push_back(wv[q]);
      }
      tables.genOut.push_back(v);
      tables.genOffsets.push_back(static_cast<int>(tables.genIndices.size()));
    } else {
      needsRow[v] = 1;
      needsFaceNormal[v] = 1;
    }
  }

  // --- refined stencil rows for what the grids do not cover ---
  tables.rowOffsets.assign(1, 0);
  tables.scratchPoints = 0;
  if (std::find(needsRow.begin(), needsRow.end(), 1) != needsRow.end()) {
    std::vector<int> levelOffset(L + 2, 0);
    for (int l = 0; l <= L; ++l) levelOffset[l + 1] = levelOffset[l] + uniform->GetLevel(l).GetNumVertices();
    Recorder rec;
    // About 5 entries per refined vertex; growing the arrays instead costs more
    // than the recording itself.
    const std::size_t refinedVertices = static_cast<std::size_t>(levelOffset[L + 1] - levelOffset[1]);
    rec.dst.reserve(refinedVertices);
    rec.offsets.reserve(refinedVertices + 1);
    rec.src.reserve(6 * refinedVertices);
    rec.weights.reserve(6 * refinedVertices);
    std::vector<std::vector<RecordedVertex>> vs(L + 1);
    for (int l = 0; l <= L; ++l) {
      vs[l].resize(uniform->GetLevel(l).GetNumVertices());
      for (std::size_t i = 0; i < vs[l].size(); ++i) vs[l][i] = {levelOffset[l] + static_cast<int>(i), &rec};
    }
    Far::PrimvarRefinerReal<double> primvar(*uniform);
    for (int l = 1; l <= L; ++l) {
      RecordedVertex* src = vs[l - 1].data();
      RecordedVertex* dst = vs[l].data();
      primvar.Interpolate(l, src, dst);
    }
    rec.offsets.push_back(static_cast<int>(rec.src.size()));
    vs.clear();
    // Keep only rows that lead to a needed output vertex.
    const int totalIds = levelOffset[L + 1];
    std::vector<char> need(totalIds, 0);
    for (int v = 0; v < outputVertices; ++v)
      if (needsRow[v]) need[levelOffset[L] + v] = 1;
    const int rows = static_cast<int>(rec.dst.size());
    std::vector<char> keep(rows, 0);
    for (int r = rows - 1; r >= 0; --r) {
      if (!need[rec.dst[r]]) continue;
      keep[r] = 1;
      for (int e = rec.offsets[r]; e < rec.offsets[r + 1]; ++e) need[rec.src[e]] = 1;
    }
    std::vector<int> slot(totalIds, -1);
    int nextSlot = tables.controlPoints;
    auto encode = [&](int id) -> int {
      if (id < levelOffset[1]) return id;  // cage vertex, first in the point buffer
      // A level-L vertex goes to the output only if the rows own it; one a grid
      // writes is recomputed privately, so each output has exactly one writer.
      if (id >= levelOffset[L] && needsRow[id - levelOffset[L]]) return -1 - (id - levelOffset[L]);
      if (slot[id] < 0) slot[id] = nextSlot++;
      return slot[id];
    };
    for (int r = 0; r < rows; ++r) {
      if (!keep[r]) continue;
      for (int e = rec.offsets[r]; e < rec.offsets[r + 1]; ++e) {
        if (rec.weights[e] == 0.0) continue;
        tables.rowSrc.push_back(encode(rec.src[e]));
        tables.rowWeights.push_back(rec.weights[e]);
      }
      tables.rowDst.push_back(encode(rec.dst[r]));
      tables.rowOffsets.push_back(static_cast<int>(tables.rowSrc.size()));
    }
    tables.scratchPoints = nextSlot - tables.controlPoints;
  }

  // --- normals from incident faces ---
  tables.facesPerNormal = nativeSize == 3 ? 3 : 4;
  tables.nrmOffsets.assign(1, 0);
  if (!mixed) {
    for (int v = 0; v < outputVertices; ++v) {
      if (!needsFaceNormal[v] || !used[v]) continue;
      auto vf = last.GetVertexFaces(v);
      for (int q = 0; q < vf.size(); ++q) {
        if (!isOutputFace[vf[q]]) continue;
        auto fv = last.GetFaceVertices(vf[q]);
        for (int x = 0; x < fv.size(); ++x) tables.nrmFaces.push_back(fv[x]);
      }
      tables.nrmOut.push_back(v);
      tables.nrmOffsets.push_back(static_cast<int>(tables.nrmFaces.size()) / tables.facesPerNormal);
    }
  } else {
    // Level 0 with mixed face sizes: the fan triangles stand in for the faces.
    tables.facesPerNormal = 3;
    std::vector<std::vector<int>> incident(outputVertices);
    for (std::size_t f = 0; f < faces.size() / 3; ++f)
      for (int x = 0; x < 3; ++x) incident[faces[3 * f + x]].push_back(static_cast<int>(f));
    for (int v = 0; v < outputVertices; ++v) {
      if (!needsFaceNormal[v] || !used[v]) continue;
      for (int f : incident[v])
        for (int x = 0; x < 3; ++x) tables.nrmFaces.push_back(faces[3 * f + x]);
      tables.nrmOut.push_back(v);
      tables.nrmOffsets.push_back(static_cast<int>(tables.nrmFaces.size()) / 3);
    }
  }

  // --- work split ---
  const int T = o.threads;
  const double rowCost = 0.4 * static_cast<double>(tables.rowSrc.size());
  {
    std::vector<double> cost(tables.grids.size());
    for (std::size_t g = 0; g < cost.size(); ++g) {
      const double n = (1 << tables.grids[g].k) + (o.limit ? 1 : 3);
      cost[g] = n * n * (o.limit ? 12.0 : 8.0) + 64.0;
    }
    tables.gridSplit = splitByCost(cost, T, rowCost);
  }
  {
    std::vector<double> cost(tables.genOut.size());
    for (std::size_t g = 0; g < cost.size(); ++g) cost[g] = tables.genOffsets[g + 1] - tables.genOffsets[g];
    tables.genSplit = splitByCost(cost, T, 0.0);
  }
  tables.nrmSplit = splitEven(static_cast<int>(tables.nrmOut.size()), T);
  tables.basis.build();

  points.assign(static_cast<std::size_t>(tables.controlPoints + tables.scratchPoints) * 3, 0.0);
  gridScratch.assign(T, std::vector<float>(detail::gridScratchFloats(), 0.0f));
  pool = std::make_unique<detail::WorkerPool>(T);
}

Refiner::Refiner(const Cage& cage, const RefinerOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->build(cage);
}

Refiner::~Refiner() = default;
Refiner::Refiner(Refiner&&) noexcept = default;
Refiner& Refiner::operator=(Refiner&&) noexcept = default;

const RefinerOptions& Refiner::options() const { return impl_->options; }
int Refiner::cageVertexCount() const { return impl_->cageVertices; }
int Refiner::outputVertexCount() const { return impl_->outputVertices; }
int Refiner::outputVerticesPerFace() const { return impl_->verticesPerFace; }
const std::vector<int>& Refiner::outputFaceIndices() const { return impl_->faces; }

std::size_t Refiner::tableBytes() const {
  const Impl& m = *impl_;
  std::size_t b = m.tables.bytes() + m.faces.size() * sizeof(int) + m.vertexLoc.size() * sizeof(Loc) +
                  m.points.size() * sizeof(double);
  for (const auto& s : m.gridScratch) b += s.size() * sizeof(float);
  // The patch table kept for evaluateLimitAt(): its indices and parameters.
  for (int a = 0; a < m.patches->GetNumPatchArrays(); ++a)
    b += m.patches->GetPatchArrayVertices(a).size() * sizeof(int) +
         static_cast<std::size_t>(m.patches->GetNumPatches(a)) * sizeof(Far::PatchParam);
  return b;
}

void Refiner::evaluate(const Eigen::Ref<const Points3d>& cagePositions, Eigen::Ref<Points3f> positions,
                       Eigen::Ref<Points3f> normals) const {
  const Impl& m = *impl_;
  // Contract violations are programming errors (the sizes are known up front).
  if (cagePositions.rows() != m.cageVertices || positions.rows() != m.outputVertices ||
      normals.rows() != m.outputVertices)
    throw std::invalid_argument("Refiner::evaluate: array sizes do not match the refiner");
  std::lock_guard<std::mutex> lock(m.mutex);
  const Tables& t = m.tables;
  double* pts = m.points.data();
  const detail::OutView out{positions.data(), positions.outerStride(), normals.data(), normals.outerStride()};
  const double* cage = cagePositions.data();
  const std::ptrdiff_t cageStride = cagePositions.outerStride();

  // Control points are few (only around irregular features) and each row may
  // read the rows before it, so the caller computes them alone.
  detail::copyCage(t, cage, cageStride, Range{0, t.cageVertices}, pts);
  detail::runControlStencils(t, pts);
  auto mainPhase = [&](int th) {
    if (th == 0) detail::runRows(t, pts, out);
    detail::runGrids(t, t.gridSplit[th], pts, out, m.gridScratch[th].data());
    detail::runGeneric(t, t.genSplit[th], pts, out);
  };
  m.pool->run(mainPhase);
  if (!t.nrmOut.empty() || !t.zeroNormal.empty()) {
    auto normalPhase = [&](int th) {
      if (th == 0) detail::runZeroNormals(t, out);
      detail::runFaceNormals(t, t.nrmSplit[th], out);
    };
    m.pool->run(normalPhase);
  }
}

std::vector<SurfaceSample> Refiner::outputVertexSamples() const {
  const Impl& m = *impl_;
  const Osd::Sdc::SchemeType sdc = detail::sdcScheme(m.scheme);
  std::vector<SurfaceSample> samples(m.outputVertices);
  const double s = static_cast<double>(1 << m.level);
  for (int v = 0; v < m.outputVertices; ++v) {
    const Loc& l = m.vertexLoc[v];
    if (l.ptex < 0) {
      samples[v].face = -1;
      continue;
    }
    const int f = m.ptexFace[l.ptex];
    const double st[2] = {l.a / s, l.b / s};
    Osd::Bfr::Parameterization param(sdc, m.faceSize[f]);
    double uv[2] = {st[0], st[1]};
    if (param.HasSubFaces()) param.ConvertNormalizedSubFaceToCoord(m.ptexSub[l.ptex], st, uv);
    samples[v] = {f, uv[0], uv[1]};
  }
  return samples;
}

void Refiner::evaluateLimitAt(const Eigen::Ref<const Points3d>& cagePositions,
                              std::span<const SurfaceSample> samples, Eigen::Ref<Points3d> positions,
                              Eigen::Ref<Points3d> normals) const {
  const Impl& m = *impl_;
  if (cagePositions.rows() != m.cageVertices)
    throw std::invalid_argument("Refiner::evaluateLimitAt: cage positions do not match the refiner");
  if (positions.rows() != static_cast<Eigen::Index>(samples.size()) ||
      normals.rows() != static_cast<Eigen::Index>(samples.size()))
    throw std::invalid_argument("Refiner::evaluateLimitAt: outputs must have one row per sample");
  const Osd::Sdc::SchemeType sdc = detail::sdcScheme(m.scheme);
  const int nf = static_cast<int>(m.ptexBase.size());
  const double eps = 1e-9;

  // Control points in double, from the same stencils evaluate() uses.
  const Tables& t = m.tables;
  std::vector<double> cp(static_cast<std::size_t>(t.controlPoints) * 3);
  for (int v = 0; v < m.cageVertices; ++v)
    for (int c = 0; c < 3; ++c) cp[3 * v + c] = cagePositions(v, c);
  for (std::size_t r = 0; r < t.cpDst.size(); ++r) {
    double acc[3] = {0, 0, 0};
    for (int e = t.cpOffsets[r]; e < t.cpOffsets[r + 1]; ++e)
      for (int c = 0; c < 3; ++c) acc[c] += t.cpWeights[e] * cp[3 * t.cpIndices[e] + c];
    for (int c = 0; c < 3; ++c) cp[3 * t.cpDst[r] + c] = acc[c];
  }

  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& smp = samples[i];
    if (smp.face < 0 || smp.face >= nf)
      fail("sample " + std::to_string(i) + ": face " + std::to_string(smp.face) + " out of range (0.." +
           std::to_string(nf - 1) + ")");
    if (!std::isfinite(smp.u) || !std::isfinite(smp.v))
      fail("sample " + std::to_string(i) + ": (u,v) is not finite");
    Osd::Bfr::Parameterization param(sdc, m.faceSize[smp.face]);
    const double uv[2] = {smp.u, smp.v};
    double st[2] = {smp.u, smp.v};
    int ptex = m.ptexBase[smp.face];
    bool inside = true;
    if (param.HasSubFaces()) {
      const int sub = param.ConvertCoordToNormalizedSubFace(uv, st);
      inside = sub >= 0 && sub < m.faceSize[smp.face] && smp.u >= -eps && smp.v >= -eps;
      ptex += sub;
    } else if (param.GetType() == Osd::Bfr::Parameterization::TRI) {
      inside = smp.u >= -eps && smp.v >= -eps && smp.u + smp.v <= 1.0 + eps;
    }
    inside = inside && st[0] >= -eps && st[0] <= 1.0 + eps && st[1] >= -eps && st[1] <= 1.0 + eps;
    if (!inside)
      fail("sample " + std::to_string(i) + ": (u,v) = (" + std::to_string(smp.u) + ", " + std::to_string(smp.v) +
           ") is outside face " + std::to_string(smp.face));
    st[0] = std::clamp(st[0], 0.0, 1.0);
    st[1] = std::clamp(st[1], 0.0, 1.0);
    const auto* h = m.patchMap->FindPatch(ptex, st[0], st[1]);
    if (!h) fail("sample " + std::to_string(i) + ": face " + std::to_string(smp.face) + " has no limit surface (hole)");
    double wp[20], wu[20], wv[20];
    m.patches->EvaluateBasis<double>(*h, st[0], st[1], wp, wu, wv);
    auto cvs = m.patches->GetPatchVertices(*h);
    double p[3] = {0, 0, 0}, du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
    for (int q = 0; q < cvs.size(); ++q)
      for (int c = 0; c < 3; ++c) {
        const double x = cp[3 * cvs[q] + c];
        p[c] += wp[q] * x;
        du[c] += wu[q] * x;
        dv[c] += wv[q] * x;
      }
    const double nx = du[1] * dv[2] - du[2] * dv[1], ny = du[2] * dv[0] - du[0] * dv[2],
                 nz = du[0] * dv[1] - du[1] * dv[0];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    for (int c = 0; c < 3; ++c) positions(static_cast<Eigen::Index>(i), c) = p[c];
    if (len > 0.0) {
      normals(static_cast<Eigen::Index>(i), 0) = nx / len;
      normals(static_cast<Eigen::Index>(i), 1) = ny / len;
      normals(static_cast<Eigen::Index>(i), 2) = nz / len;
    } else {
      normals.row(static_cast<Eigen::Index>(i)).setZero();
    }
  }
}

}  // namespace squashpose::cage
