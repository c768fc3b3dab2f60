#pragma once
// Internal: what a Refiner holds once built. refiner_build.cpp fills it from
// OpenSubdiv's topology (step by step, see Refiner::Impl::build);
// refiner.cpp evaluates with it. OpenSubdiv types stay out of refiner.h.
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "base/huge_page_allocator.h"
#include "base/parallel.h"
#include "subdiv/refiner.h"
#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv {

namespace detail {

namespace Far = OpenSubdiv::OPENSUBDIV_VERSION::Far;

/// A level-L face corner on the limit surface: ptex face and (a, b) / 2^L.
struct Loc {
  int ptex = -1;
  std::int32_t a = 0;
  std::int32_t b = 0;
};

/// The corners of every face of one refinement level: face f's corners are
/// corners[offset[f] .. offset[f + 1]).
struct FaceCorners {
  HugePageVector<int> offset;
  HugePageVector<Loc> corners;
  const Loc* of(int face) const { return corners.data() + offset[face]; }
};

/// The corner locations of every level-`level` face of `uniform` (refined
/// uniformly to `level` with full topology), exact in units of 2^-level.
/// Throws InputError on topology it cannot follow, naming the first face
/// that fails. Runs on `pool`'s threads; the result does not depend on
/// their number. In refiner_corners.cpp.
FaceCorners levelFaceCorners(const Far::TopologyRefiner& uniform, const std::vector<int>& ptexBase, cage::Scheme scheme,
                             int level, ThreadPool& pool);

struct OutputBuild;  // the build's intermediate state (refiner_build.cpp)

}  // namespace detail

struct Refiner::Impl {
  RefinerOptions options;
  cage::Scheme scheme = cage::Scheme::CatmullClark;
  int cageVertices = 0;
  int outputVertices = 0;
  int level = 0;
  int verticesPerFace = 4;
  std::vector<int> faces;

  // Kept for evaluateLimitAt(): the limit patches and their lookup.
  std::unique_ptr<detail::Far::TopologyRefiner> adaptive;
  std::unique_ptr<detail::Far::PatchTable> patches;
  std::unique_ptr<detail::Far::PatchMap> patchMap;
  std::vector<int> ptexBase;           ///< per base face, first ptex face
  std::vector<int> ptexFace;           ///< per ptex face, base face
  std::vector<int> ptexSub;            ///< per ptex face, sub-face within the base face
  std::vector<int> faceSize;           ///< per base face
  std::vector<detail::Loc> vertexLoc;  ///< per output vertex (ptex -1: in no output face)

  detail::Tables tables;
  mutable std::vector<double> points;
  mutable std::vector<std::vector<float>> gridScratch;
  mutable std::mutex mutex;
  std::unique_ptr<ThreadPool> pool;  ///< options.threads threads: the build's and every evaluate()'s

  /// Everything above from the cage and `options`. Throws InputError.
  void build(const cage::Cage& cage);

  const detail::Far::PatchTable::PatchHandle* find(const detail::Loc& l) const {
    const double s = static_cast<double>(1 << level);
    return patchMap->FindPatch(l.ptex, l.a / s, l.b / s);
  }

 private:
  // The steps of build(), in order (refiner_build.cpp).
  void buildLimitPatches(const cage::Cage& cage);
  void buildControlStencils();
  void buildPtexTables();
  void collectOutputFaces(detail::OutputBuild& b);
  void buildCallerFaces(detail::OutputBuild& b);
  void assignVertexWriters(detail::OutputBuild& b);
  bool writeByGrid(detail::OutputBuild& b, int v, const detail::Far::PatchTable::PatchHandle& h);
  void writeByBasis(int v, const detail::Far::PatchTable::PatchHandle& h);
  void packGridOwned(const detail::OutputBuild& b);
  void buildRefinedRows(const detail::OutputBuild& b);
  void buildCageCopyRows(const detail::OutputBuild& b);
  void buildNormals(const detail::OutputBuild& b);
  void splitWork();
};

}  // namespace squashpose::subdiv
