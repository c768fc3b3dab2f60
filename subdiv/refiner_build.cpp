// Refiner::Impl::build: all OpenSubdiv work happens here, once, turning the
// cage's topology into the flat tables of refiner_tables.h that evaluate()
// runs on. Each step is one function below, called in order by build().
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTable.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "subdiv/refiner_impl.h"
#include "subdiv/refiner_topology.h"

namespace squashpose::subdiv {

namespace detail {

/// What the steps after the limit patches hand each other; dropped when the
/// build ends.
struct OutputBuild {
  std::unique_ptr<Far::TopologyRefiner> uniform;  ///< refined uniformly to the level
  const Far::TopologyLevel* last = nullptr;       ///< its level L
  FaceCorners corners;                            ///< of level L's faces
  HugePageVector<char> isOutputFace;              ///< per level-L face
  HugePageVector<char> used;                      ///< per output vertex: in an output face
  HugePageVector<int> nativeFaces;                ///< output faces, each followed by -1
  int nativeSize = 0;                             ///< size of the first output face
  bool mixed = false;                             ///< output faces of several sizes
  std::vector<char> needsRow;                     ///< refined value from stencil rows
  std::vector<char> needsFaceNormal;              ///< normal from the incident faces
  std::vector<int> gridOfPatch;                   ///< per patch, its grid (-1: none)
  HugePageVector<int> gridOwned;                  ///< per grid point, its output vertex (-1: none)
};

}  // namespace detail

namespace {

using detail::Loc;
using detail::OutputBuild;
using detail::Range;
namespace Far = detail::Far;

constexpr int kMaxLevel = 6;
constexpr int kMaxIsolation = 10;
constexpr int kMaxThreads = 64;

[[noreturn]] void fail(const std::string& what) { throw InputError("refiner: " + what); }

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

/// The first id of each level's vertices when all levels are numbered in a
/// row, and after them the total.
std::vector<int> levelVertexOffsets(const Far::TopologyRefiner& refiner) {
  const int levels = refiner.GetNumLevels();
  std::vector<int> offset(levels + 1, 0);
  for (int l = 0; l < levels; ++l) offset[l + 1] = offset[l] + refiner.GetLevel(l).GetNumVertices();
  return offset;
}

/// Every refined vertex of `refiner` as a stencil row over the level above,
/// vertices numbered as levelVertexOffsets() numbers them.
Recorder recordRefinement(const Far::TopologyRefiner& refiner, const std::vector<int>& levelOffset) {
  const int levels = refiner.GetNumLevels();
  Recorder rec;
  // About 5 entries per refined vertex; growing the arrays instead costs more
  // than the recording itself.
  const std::size_t refinedVertices = static_cast<std::size_t>(levelOffset[levels] - levelOffset[1]);
  rec.dst.reserve(refinedVertices);
  rec.offsets.reserve(refinedVertices + 1);
  rec.src.reserve(6 * refinedVertices);
  rec.weights.reserve(6 * refinedVertices);
  std::vector<std::vector<RecordedVertex>> vs(levels);
  for (int l = 0; l < levels; ++l) {
    vs[l].resize(refiner.GetLevel(l).GetNumVertices());
    for (std::size_t i = 0; i < vs[l].size(); ++i) vs[l][i] = {levelOffset[l] + static_cast<int>(i), &rec};
  }
  Far::PrimvarRefinerReal<double> primvar(refiner);
  for (int l = 1; l < levels; ++l) {
    RecordedVertex* src = vs[l - 1].data();
    RecordedVertex* dst = vs[l].data();
    primvar.Interpolate(l, src, dst);
  }
  rec.offsets.push_back(static_cast<int>(rec.src.size()));
  return rec;
}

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

void checkOptions(const RefinerOptions& o, const cage::Cage& cage) {
  if (o.level < 0 || o.level > kMaxLevel)
    fail("level " + std::to_string(o.level) + " out of range (0.." + std::to_string(kMaxLevel) + ")");
  if (o.adaptiveIsolation < 0 || o.adaptiveIsolation > kMaxIsolation)
    fail("adaptiveIsolation " + std::to_string(o.adaptiveIsolation) + " out of range (0.." +
         std::to_string(kMaxIsolation) + ")");
  if (o.threads < 1 || o.threads > kMaxThreads)
    fail("threads " + std::to_string(o.threads) + " out of range (1.." + std::to_string(kMaxThreads) + ")");
  if (cage.restPositions.rows() != cage.vertexCount()) fail("rest positions do not match the vertex count");
}

/// `fullTopology`: also the last level's edges and vertex-face relations,
/// which only refined normals read (incident faces). Without them the last
/// level holds little more than its face-vertices, which saves most of the
/// memory and time of the refinement: the last level has 4x the faces of the
/// one above.
std::unique_ptr<Far::TopologyRefiner> refineUniformly(const cage::Cage& cage, int level, bool fullTopology) {
  std::unique_ptr<Far::TopologyRefiner> uniform = detail::makeTopologyRefiner(cage);
  Far::TopologyRefiner::UniformOptions uo(level);
  uo.fullTopologyInLastLevel = fullTopology;
  uniform->RefineUniform(uo);
  return uniform;
}

/// Whether a refined grid patch sees the 4 faces around its vertex (i, j) of
/// an n x n block: always inside, on its border only when no boundary or sharp
/// edge is there and all 4 are output faces.
bool gridSeesAllFaces(const OutputBuild& b, int v, int i, int j, int n, int boundary) {
  if (j == 0 && (boundary & 1)) return false;
  if (i == n && (boundary & 2)) return false;
  if (j == n && (boundary & 4)) return false;
  if (i == 0 && (boundary & 8)) return false;
  if (i == 0 || j == 0 || i == n || j == n) {
    auto vf = b.last->GetVertexFaces(v);
    if (b.last->IsVertexBoundary(v) || vf.size() != 4) return false;
    for (int q = 0; q < vf.size(); ++q)
      if (!b.isOutputFace[vf[q]]) return false;
  }
  return true;
}

/// The output's vertices in the order the output faces first use them, so
/// which writer owns a vertex does not depend on vertex numbering.
std::vector<int> firstUseOrder(const OutputBuild& b, int outputVertices) {
  std::vector<int> order;
  order.reserve(outputVertices);
  std::vector<char> seen(outputVertices, 0);
  for (int v : b.nativeFaces)
    if (v >= 0 && !seen[v]) seen[v] = 1, order.push_back(v);
  return order;
}

}  // namespace

void Refiner::Impl::build(const cage::Cage& cage) {
  checkOptions(options, cage);
  scheme = cage.scheme;
  level = options.level;
  cageVertices = cage.vertexCount();
  tables.limit = options.limit;
  tables.cageVertices = cageVertices;

  buildLimitPatches(cage);
  buildControlStencils();
  buildPtexTables();

  // Uniform refinement: the output topology and OpenSubdiv's level-L order.
  OutputBuild b;
  b.uniform = refineUniformly(cage, level, !options.limit);
  b.last = &b.uniform->GetLevel(level);
  outputVertices = b.last->GetNumVertices();
  pool = std::make_unique<ThreadPool>(options.threads);
  b.corners = detail::levelFaceCorners(*b.uniform, ptexBase, scheme, level, *pool);

  collectOutputFaces(b);
  b.corners = {};  // vertexLoc holds what is still needed
  buildCallerFaces(b);
  assignVertexWriters(b);
  packGridOwned(b);
  buildRefinedRows(b);
  buildNormals(b);
  splitWork();

  const int T = options.threads;
  points.assign(static_cast<std::size_t>(tables.controlPoints + tables.scratchPoints) * 3, 0.0);
  gridScratch.assign(T, std::vector<float>(detail::gridScratchFloats(), 0.0f));
}

// Limit patches, also used by refined output: regular patches there are
// exactly the B-spline patches whose subdivision is the refinement.
void Refiner::Impl::buildLimitPatches(const cage::Cage& cage) {
  adaptive = detail::makeTopologyRefiner(cage);
  Far::PatchTableFactory::Options po(static_cast<unsigned>(options.adaptiveIsolation));
  po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  po.useInfSharpPatch = true;                   // as Bfr: sharp creases are regular boundaries
  po.generateLegacySharpCornerPatches = false;  // as Bfr: smooth corners stay smooth
  po.generateVaryingTables = false;
  po.SetPatchPrecision<double>();
  adaptive->RefineAdaptive(po.GetRefineAdaptiveOptions());
  patches.reset(Far::PatchTableFactory::Create(*adaptive, po));
  if (!patches) fail("OpenSubdiv could not build limit patches for the cage");
  patchMap = std::make_unique<Far::PatchMap>(*patches);
}

void Refiner::Impl::buildControlStencils() {
  // Every point a patch refers to, numbered as the patch table numbers them:
  // the adaptive hierarchy's vertices level after level, then the patches'
  // local points. Refined vertices are recorded from OpenSubdiv's own
  // refinement one level at a time (each row reads the level above or rows
  // before it); flattening them to the cage with Far::StencilTableFactory
  // costs seconds on cages with many extraordinary vertices.
  const std::vector<int> levelOffset = levelVertexOffsets(*adaptive);
  const int levels = adaptive->GetNumLevels();
  Recorder rec = recordRefinement(*adaptive, levelOffset);
  tables.cpDst = std::move(rec.dst);
  tables.cpOffsets = std::move(rec.offsets);
  tables.cpIndices = std::move(rec.src);
  tables.cpWeights = std::move(rec.weights);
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

// Ptex faces: a regular base face is one, an irregular one has one per corner.
void Refiner::Impl::buildPtexTables() {
  const Far::TopologyLevel& base = adaptive->GetLevel(0);
  const int nf = base.GetNumFaces();
  const int regularSize = scheme == cage::Scheme::Loop ? 3 : 4;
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

// Output faces: level-L faces that are not holes and have a limit surface.
// Each output vertex takes its location from the first face that uses it.
void Refiner::Impl::collectOutputFaces(OutputBuild& b) {
  const Far::TopologyLevel& last = *b.last;
  const int nfL = last.GetNumFaces();
  b.isOutputFace.assign(nfL, 0);
  b.used.assign(outputVertices, 0);
  vertexLoc.assign(outputVertices, Loc{});
  b.nativeFaces.reserve(static_cast<std::size_t>(last.GetNumFaceVertices() + nfL));
  const double s = static_cast<double>(1 << level);
  for (int f = 0; f < nfL; ++f) {
    if (last.IsFaceHole(f)) continue;
    auto fv = last.GetFaceVertices(f);
    const Loc* c = b.corners.of(f);
    const int n = fv.size();
    bool samePtex = true;
    double ca = 0, cb = 0;
    for (int j = 0; j < n; ++j) {
      samePtex = samePtex && c[j].ptex == c[0].ptex;
      ca += c[j].a;
      cb += c[j].b;
    }
    const auto* h =
        samePtex ? patchMap->FindPatch(c[0].ptex, ca / n / s, cb / n / s) : patchMap->FindPatch(c[0].ptex, 0.5, 0.5);
    if (!h) continue;
    b.isOutputFace[f] = 1;
    if (b.nativeSize == 0) b.nativeSize = n;
    b.mixed = b.mixed || n != b.nativeSize;
    for (int j = 0; j < n; ++j) {
      b.nativeFaces.push_back(fv[j]);
      if (!b.used[fv[j]]) {
        b.used[fv[j]] = 1;
        vertexLoc[fv[j]] = c[j];
      }
    }
    b.nativeFaces.push_back(-1);  // separator, faces may differ in size at level 0
  }
}

// Faces as the caller sees them: quads, or triangles (fans) when asked for,
// when the faces are triangles or of several sizes.
void Refiner::Impl::buildCallerFaces(OutputBuild& b) {
  b.mixed = b.mixed || (b.nativeSize != 3 && b.nativeSize != 4 && b.nativeSize != 0);
  const bool tri = options.triangulate || b.mixed || b.nativeSize == 3;
  verticesPerFace = tri ? 3 : 4;
  const HugePageVector<int>& native = b.nativeFaces;
  std::size_t entries = 0;  // sized once: growing a level-6 face list costs twice its memory
  for (std::size_t i = 0, start = 0; i < native.size(); ++i)
    if (native[i] < 0) {
      const std::size_t n = i - start;
      entries += tri ? 3 * (n - 2) : n;
      start = i + 1;
    }
  faces.clear();
  faces.reserve(entries);
  std::size_t i = 0;
  while (i < native.size()) {
    std::size_t j = i;
    while (native[j] >= 0) ++j;
    const int n = static_cast<int>(j - i);
    if (!tri) {
      faces.insert(faces.end(), native.begin() + static_cast<std::ptrdiff_t>(i),
                   native.begin() + static_cast<std::ptrdiff_t>(j));
    } else {
      for (int k = 1; k + 1 < n; ++k) {
        faces.push_back(native[i]);
        faces.push_back(native[i + k]);
        faces.push_back(native[i + k + 1]);
      }
    }
    i = j + 1;
  }
}

// Who writes each output vertex: a grid patch, its own patch basis (limit),
// or the refined stencil rows; and who writes its normal.
void Refiner::Impl::assignVertexWriters(OutputBuild& b) {
  b.needsRow.assign(outputVertices, 0);
  b.needsFaceNormal.assign(outputVertices, 0);
  b.gridOfPatch.assign(patches->GetNumPatchesTotal(), -1);
  const std::vector<int> order = firstUseOrder(b, outputVertices);
  for (int v = 0; v < outputVertices; ++v) {
    if (!b.used[v]) {
      b.needsRow[v] = 1;
      tables.zeroNormal.push_back(v);
    }
  }
  tables.genOffsets.assign(1, 0);
  for (int v : order) {
    const auto* h = find(vertexLoc[v]);
    if (!h) {  // cannot happen for a corner of a face that has a patch; stay safe
      b.needsRow[v] = 1;
      tables.zeroNormal.push_back(v);
      continue;
    }
    if (writeByGrid(b, v, *h)) continue;
    if (options.limit) {
      writeByBasis(v, *h);
    } else {
      b.needsRow[v] = 1;
      b.needsFaceNormal[v] = 1;
    }
  }
}

// Grid patch: a regular B-spline patch whose domain holds a whole block of
// level-L vertices. Makes its grid own `v` if `v` is on that block.
bool Refiner::Impl::writeByGrid(OutputBuild& b, int v, const Far::PatchTable::PatchHandle& h) {
  const Far::PatchParam param = patches->GetPatchParam(h);
  const auto type = patches->GetPatchDescriptor(h).GetType();
  const int k = level - param.GetDepth();
  if (scheme != cage::Scheme::CatmullClark || type != Far::PatchDescriptor::REGULAR || k < 0 ||
      k > detail::kMaxGridDepth)
    return false;
  const Loc& l = vertexLoc[v];
  const double s = static_cast<double>(1 << level);
  double ps = l.a / s, pt = l.b / s;
  param.Normalize(ps, pt);
  const int n = 1 << k;
  const double fi = ps * n, fj = pt * n;
  const int i = static_cast<int>(std::lround(fi)), j = static_cast<int>(std::lround(fj));
  if (!(std::abs(fi - i) < 1e-9 && std::abs(fj - j) < 1e-9 && i >= 0 && j >= 0 && i <= n && j <= n)) return false;
  const int bnd = param.GetBoundary();
  int& g = b.gridOfPatch[h.patchIndex];
  if (g < 0) {
    g = static_cast<int>(tables.grids.size());
    detail::GridPatch gp{};
    auto cvs = patches->GetPatchVertices(h);
    for (int q = 0; q < 16; ++q) gp.cv[q] = cvs[q];
    gp.k = static_cast<std::uint8_t>(k);
    gp.ufold = static_cast<std::uint8_t>(((bnd >> 3) & 1) | (((bnd >> 1) & 1) << 1));
    gp.vfold = static_cast<std::uint8_t>((bnd & 1) | (((bnd >> 2) & 1) << 1));
    gp.owned = static_cast<int>(b.gridOwned.size());
    b.gridOwned.resize(b.gridOwned.size() + static_cast<std::size_t>((n + 1) * (n + 1)), -1);
    tables.grids.push_back(gp);
  }
  const detail::GridPatch& gp = tables.grids[g];
  b.gridOwned[static_cast<std::size_t>(gp.owned + j * (n + 1) + i)] = v;
  if (!options.limit && !gridSeesAllFaces(b, v, i, j, n, bnd)) b.needsFaceNormal[v] = 1;
  return true;
}

// Each grid's output indices as evaluate() reads them, and for a limit grid
// its owned points in output order, for the AVX2 and AVX-512 kernels: the
// runs' first vertices, the grid points and the store pieces (both shared by
// the grids that have the same).
void Refiner::Impl::packGridOwned(const OutputBuild& b) {
  tables.gridOwned.assign(b.gridOwned.begin(), b.gridOwned.end());
  if (!options.limit) return;
  std::vector<std::pair<std::int32_t, std::uint16_t>> owned;
  std::vector<std::int32_t> vertices;
  std::vector<std::uint16_t> points;
  detail::StorePieceTable pieces(tables.storePieces, tables.gridRunVertex);
  // A few dozen distinct lists of grid points at a level.
  std::map<std::vector<std::uint16_t>, std::int32_t> knownPoints;
  for (detail::GridPatch& g : tables.grids) {
    const int m = (1 << g.k) + 1;
    owned.clear();
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const std::int32_t v = tables.gridOwned[static_cast<std::size_t>(g.owned + j * m + i)];
        if (v >= 0) owned.emplace_back(v, static_cast<std::uint16_t>(i | (j << 8)));
      }
    std::sort(owned.begin(), owned.end());
    g.ordered = static_cast<std::uint16_t>(owned.size());
    vertices.clear();
    points.clear();
    for (const auto& [v, at] : owned) {
      vertices.push_back(v);
      points.push_back(at);
    }
    const auto [known, added] =
        knownPoints.try_emplace(points, static_cast<std::int32_t>(tables.gridOrderPoint.size()));
    if (added) tables.gridOrderPoint.insert(tables.gridOrderPoint.end(), points.begin(), points.end());
    g.points = known->second;
    pieces.add(g, vertices.data());
  }
  tables.gridRunVertex.shrink_to_fit();
  tables.commonPieces = pieces.commonPieces();
}

// A limit vertex from its own patch basis weights (value, d/du, d/dv).
void Refiner::Impl::writeByBasis(int v, const Far::PatchTable::PatchHandle& h) {
  const Loc& l = vertexLoc[v];
  const double s = static_cast<double>(1 << level);
  double wp[20], wu[20], wv[20];
  patches->EvaluateBasis<double>(h, l.a / s, l.b / s, wp, wu, wv);
  auto cvs = patches->GetPatchVertices(h);
  for (int q = 0; q < cvs.size(); ++q) {
    tables.genIndices.push_back(cvs[q]);
    tables.genWeights.push_back(wp[q]);
    tables.genWeights.push_back(wu[q]);
    tables.genWeights.push_back(wv[q]);
  }
  tables.genOut.push_back(v);
  tables.genOffsets.push_back(static_cast<int>(tables.genIndices.size()));
}

namespace {

/// Which rows of `rec` lead to a vertex marked in `need` (which it extends to
/// everything those rows read).
std::vector<char> rowsLeadingTo(const Recorder& rec, std::vector<char>& need) {
  const int rows = static_cast<int>(rec.dst.size());
  std::vector<char> keep(rows, 0);
  for (int r = rows - 1; r >= 0; --r) {
    if (!need[rec.dst[r]]) continue;
    keep[r] = 1;
    for (int e = rec.offsets[r]; e < rec.offsets[r + 1]; ++e) need[rec.src[e]] = 1;
  }
  return keep;
}

}  // namespace

// Refined stencil rows for the output vertices the grids do not cover,
// recorded from OpenSubdiv's uniform refinement and pruned to what they need.
void Refiner::Impl::buildRefinedRows(const OutputBuild& b) {
  tables.rowOffsets.assign(1, 0);
  tables.scratchPoints = 0;
  if (std::find(b.needsRow.begin(), b.needsRow.end(), 1) == b.needsRow.end()) return;
  if (level == 0) {
    buildCageCopyRows(b);
    return;
  }
  const int L = level;
  const std::vector<int> levelOffset = levelVertexOffsets(*b.uniform);
  const Recorder rec = recordRefinement(*b.uniform, levelOffset);
  const int totalIds = levelOffset[L + 1];
  std::vector<char> need(totalIds, 0);
  for (int v = 0; v < outputVertices; ++v)
    if (b.needsRow[v]) need[levelOffset[L] + v] = 1;
  const std::vector<char> keep = rowsLeadingTo(rec, need);
  std::vector<int> slot(totalIds, -1);
  int nextSlot = tables.controlPoints;
  auto encode = [&](int id) -> int {
    if (id < levelOffset[1]) return id;  // cage vertex, first in the point buffer
    // A level-L vertex goes to the output only if the rows own it; one a grid
    // writes is recomputed privately, so each output has exactly one writer.
    if (id >= levelOffset[L] && b.needsRow[id - levelOffset[L]]) return -1 - (id - levelOffset[L]);
    if (slot[id] < 0) slot[id] = nextSlot++;
    return slot[id];
  };
  for (std::size_t r = 0; r < keep.size(); ++r) {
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

// Level 0 has no refinement to record: each output vertex the rows own is its
// cage vertex, copied by a one-entry row.
void Refiner::Impl::buildCageCopyRows(const OutputBuild& b) {
  for (int v = 0; v < outputVertices; ++v) {
    if (!b.needsRow[v]) continue;
    tables.rowSrc.push_back(v);
    tables.rowWeights.push_back(1.0);
    tables.rowDst.push_back(-1 - v);
    tables.rowOffsets.push_back(static_cast<int>(tables.rowSrc.size()));
  }
}

// Normals from incident faces, for the vertices whose writer cannot see them
// whole: the level-L faces, or at level 0 with mixed face sizes the fan
// triangles standing in for them.
void Refiner::Impl::buildNormals(const OutputBuild& b) {
  tables.facesPerNormal = b.nativeSize == 3 ? 3 : 4;
  tables.nrmOffsets.assign(1, 0);
  if (!b.mixed) {
    for (int v = 0; v < outputVertices; ++v) {
      if (!b.needsFaceNormal[v] || !b.used[v]) continue;
      auto vf = b.last->GetVertexFaces(v);
      for (int q = 0; q < vf.size(); ++q) {
        if (!b.isOutputFace[vf[q]]) continue;
        auto fv = b.last->GetFaceVertices(vf[q]);
        for (int x = 0; x < fv.size(); ++x) tables.nrmFaces.push_back(fv[x]);
      }
      tables.nrmOut.push_back(v);
      tables.nrmOffsets.push_back(static_cast<int>(tables.nrmFaces.size()) / tables.facesPerNormal);
    }
    return;
  }
  // Each incident face counts whole, as all of its fan triangles: their area
  // vectors sum to the face's own, whichever triangle the vertex is in.
  tables.facesPerNormal = 3;
  std::vector<std::vector<int>> incident(outputVertices);  // first fan triangle of each incident face
  std::vector<int> fanSize;                                // per first fan triangle: triangles in its face
  int triangle = 0;
  for (std::size_t i = 0; i < b.nativeFaces.size(); ++i) {
    std::size_t j = i;
    while (b.nativeFaces[j] >= 0) ++j;
    const int n = static_cast<int>(j - i);
    for (std::size_t k = i; k < j; ++k) incident[b.nativeFaces[k]].push_back(triangle);
    fanSize.resize(static_cast<std::size_t>(triangle) + 1);
    fanSize[static_cast<std::size_t>(triangle)] = n - 2;
    triangle += n - 2;
    i = j;
  }
  for (int v = 0; v < outputVertices; ++v) {
    if (!b.needsFaceNormal[v] || !b.used[v]) continue;
    for (int first : incident[v])
      for (int f = first; f < first + fanSize[static_cast<std::size_t>(first)]; ++f)
        for (int x = 0; x < 3; ++x) tables.nrmFaces.push_back(faces[3 * f + x]);
    tables.nrmOut.push_back(v);
    tables.nrmOffsets.push_back(static_cast<int>(tables.nrmFaces.size()) / 3);
  }
}

// The work of each evaluate() phase split between the threads by estimated
// cost; thread 0 also runs the refined rows.
void Refiner::Impl::splitWork() {
  const int T = options.threads;
  const bool limit = options.limit;
  const double rowCost = 0.4 * static_cast<double>(tables.rowSrc.size());
  std::vector<double> gridCost(tables.grids.size());
  for (std::size_t g = 0; g < gridCost.size(); ++g) {
    const double n = (1 << tables.grids[g].k) + (limit ? 1 : 3);
    gridCost[g] = n * n * (limit ? 12.0 : 8.0) + 64.0;
  }
  tables.gridSplit = splitByCost(gridCost, T, rowCost);
  std::vector<double> genCost(tables.genOut.size());
  for (std::size_t g = 0; g < genCost.size(); ++g) genCost[g] = tables.genOffsets[g + 1] - tables.genOffsets[g];
  tables.genSplit = splitByCost(genCost, T, 0.0);
  tables.nrmSplit = splitEven(static_cast<int>(tables.nrmOut.size()), T);
  tables.prefetchOutput =
      2 * 3 * sizeof(float) * static_cast<std::size_t>(outputVertices) > detail::kPrefetchAboveBytes;
  tables.basis.build();
  if (limit) {
    std::array<bool, detail::kMaxGridDepth + 1> used{};
    for (const detail::GridPatch& g : tables.grids) used[g.k] = true;
    for (int k = 0; k <= detail::kMaxGridDepth; ++k)
      if (used[k]) tables.basis.buildSpread(k);
  }
}

}  // namespace squashpose::subdiv
