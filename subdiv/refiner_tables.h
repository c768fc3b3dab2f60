#pragma once
// Internal: the precomputed tables evaluate() runs on, and the kernels that run
// on them. Built once by refiner_build.cpp from OpenSubdiv's topology; nothing here
// refers to OpenSubdiv, so the per-frame code is plain loops over arrays.
//
// Per frame, evaluate() does:
//  1. control points: the cage (as float) followed by every point the limit
//     patches need that is not a cage vertex (adaptively refined vertices and
//     Gregory local points), each a flat stencil over the cage;
//  2. grid patches: for each regular bicubic B-spline patch whose domain is a
//     whole level-d face with d <= L, the (2^(L-d)+1)^2 output vertices inside it
//     come out of two passes of a shared 1D table (limit basis and derivative,
//     or the 1D subdivision matrix for refined output), boundary masks folded in;
//  3. generic points: every other limit vertex from its own precomputed patch
//     basis weights; every other refined vertex from level-by-level stencil rows
//     recorded from OpenSubdiv's own refinement (pruned to what is needed);
//  4. refined normals that the grid cannot see whole (near boundaries, irregular
//     vertices) from the incident level-L faces.
// Every output vertex has exactly one writer per quantity, so the output does not
// depend on how the work is split between threads.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace squashpose::subdiv::detail {

constexpr int kMaxGridDepth = 6;  // 2^6+1 vertices per side; matches the level limit

/// Floats per row of the planar tables: `count` rounded up to 16, so that a
/// grid's first pass and its row copies are whole vectors of every width.
constexpr int padded(int count) { return (count + 15) / 16 * 16; }
constexpr int paddedRow(int k) { return padded((1 << k) + 1); }        ///< a limit grid's row
constexpr int paddedRefineRow(int k) { return padded((1 << k) + 3); }  ///< a refined grid's extended row

/// 1D tables indexed [k][fold], fold bit 0: phantom before the first control
/// point, bit 1: phantom after the last.
struct Basis1D {
  std::array<std::array<std::vector<float>, 4>, kMaxGridDepth + 1>
      refine;  ///< (2^k+3) rows of 4 weights: 1D subdivision, positions -1..2^k+1
  /// The cubic B-spline basis B(i/2^k) and its derivative B'(i/2^k), i = 0..2^k,
  /// as the limit grid's first pass reads them: 8 planes of paddedRow(k)
  /// floats, plane s < 4 the value weight of control point s at i, plane
  /// 4 + s its derivative, zero past 2^k + 1.
  std::array<std::array<std::vector<float>, 4>, kMaxGridDepth + 1> planar;
  /// refine transposed likewise: 4 planes of paddedRefineRow(k) floats.
  std::array<std::array<std::vector<float>, 4>, kMaxGridDepth + 1> planarRefine;
  /// The limit grid's v weights spread over its (2^k+1)^2 points, so that its
  /// second pass is one loop over all of them rather than 2^k+1 short ones:
  /// 8 planes of (2^k+1)^2, plane r < 4 the value weight of control row r at
  /// point j (2^k+1) + i, plane 4 + r its derivative. Empty for a k no grid has.
  std::array<std::array<std::vector<float>, 4>, kMaxGridDepth + 1> spread;
  void build();
  void buildSpread(int k);  ///< spread[k] from planar[k]
};

/// One store of the AVX-512 limit kernel's output (two for AVX2's, a half
/// register each): the lanes `mask` of register q (0..2) of a block's 16
/// points interleaved as 48 floats, to the rows of the grid's run `run`,
/// shifted so that each float lands on its row: lane l goes to float
/// 3 runVertex[run] + offset + l of the output (runVertex: the run's first
/// vertex, Tables::gridRunVertex). A block's pieces cover its floats in
/// order, each within one run and one register; `last` ends the block's
/// list. They depend only on where the grid's runs start, so grids with the
/// same runs share them (Tables::storePieces).
struct StorePiece {
  std::uint16_t mask;
  std::uint16_t run;
  std::int16_t offset;
  std::uint8_t q : 2;
  std::uint8_t last : 1;
};

/// The pieces of the block of `valid` (1..16) entries from entry x0 of a
/// list whose entry e is in run runOf[e], which starts at entry
/// runStart[r], passed to `put` in order. Float f of the block is
/// 3 vertex[x0 + f / 3] + f % 3, and along run r vertex[e] = runVertex[r] + e
/// - runStart[r]. constexpr: the common pattern's pieces are made at compile
/// time too (kCommonPieces).
template <class RunOf, class RunStart, class Put>
constexpr void blockPieces(int x0, int valid, const RunOf& runOf, const RunStart& runStart, Put put) {
  // A piece starts at every run's first float and at each register's first.
  std::uint64_t cuts = (std::uint64_t{1} << 16) | (std::uint64_t{1} << 32) | 1u;
  for (int a = 1; a < valid; ++a)
    if (runOf[x0 + a] != runOf[x0 + a - 1]) cuts |= std::uint64_t{1} << (3 * a);
  const std::uint64_t end = std::uint64_t{1} << (3 * valid);
  cuts &= end - 1;
  while (cuts != 0) {
    const int f = __builtin_ctzll(cuts);
    cuts &= cuts - 1;
    const int g = __builtin_ctzll(cuts | end), q = f / 16, run = runOf[x0 + f / 3];
    StorePiece piece{};
    piece.mask =
        static_cast<std::uint16_t>((((std::uint64_t{1} << g) - 1) ^ ((std::uint64_t{1} << f) - 1)) >> (16 * q));
    piece.run = static_cast<std::uint16_t>(run);
    piece.offset = static_cast<std::int16_t>(3 * (x0 - runStart[run]) + 16 * q);
    piece.q = static_cast<std::uint8_t>(q & 3);
    piece.last = cuts == 0;
    put(piece);
  }
}

/// The run pattern of nearly every whole-face grid at level 3 (k = 3, 64
/// owned points: 9,594 of the 10,062 of the reference workload), whose
/// pieces the AVX2 and AVX-512 kernels store with constant masks, registers
/// and offsets: runs start at these entries.
inline constexpr int kCommonRunStarts[] = {0, 1, 2, 4, 8, 12, 16, 32, 48, 56};
inline constexpr int kCommonOrdered = 64, kCommonDepth = 3;

struct CommonPieces {
  StorePiece piece[32];
  int blockBegin[kCommonOrdered / 16 + 1];  ///< block b's pieces: blockBegin[b] .. blockBegin[b + 1]
};

constexpr CommonPieces makeCommonPieces() {
  int runOf[kCommonOrdered] = {};
  for (int e = 0, r = 0; e < kCommonOrdered; ++e) {
    if (r + 1 < static_cast<int>(std::size(kCommonRunStarts)) && kCommonRunStarts[r + 1] == e) ++r;
    runOf[e] = r;
  }
  CommonPieces c{};
  int n = 0;
  for (int b = 0; b < kCommonOrdered / 16; ++b) {
    c.blockBegin[b] = n;
    blockPieces(16 * b, 16, runOf, kCommonRunStarts, [&](const StorePiece& p) { c.piece[n++] = p; });
  }
  c.blockBegin[kCommonOrdered / 16] = n;
  return c;
}

inline constexpr CommonPieces kCommonPieces = makeCommonPieces();

/// Where `piece`'s lane 0 goes, in floats from the output's first (it may
/// lie before it: the address arithmetic wraps, as a store's does).
[[gnu::always_inline]] inline std::uintptr_t storeShift(const std::int32_t* runVertex, const StorePiece& piece) {
  return 3 * static_cast<std::uintptr_t>(static_cast<std::uint32_t>(runVertex[piece.run])) +
         static_cast<std::uintptr_t>(static_cast<std::intptr_t>(piece.offset));
}

/// The output vertex of each of a block's entries, from its pieces (for the
/// row-at-a-time stores of outputs whose rows are not 3 floats apart).
/// Returns the next block's first piece.
inline const StorePiece* blockVertices(const std::int32_t* runVertex, const StorePiece* piece,
                                       std::int32_t vertex[16]) {
  for (;; ++piece) {
    const std::int64_t first = 3 * std::int64_t{runVertex[piece->run]} + piece->offset;
    for (unsigned lanes = piece->mask; lanes != 0; lanes &= lanes - 1) {
      const int lane = __builtin_ctz(lanes), f = 16 * piece->q + lane;
      if (f % 3 == 0) vertex[f / 3] = static_cast<std::int32_t>((first + lane) / 3);  // its x
    }
    if (piece->last) return piece + 1;
  }
}

struct GridPatch {
  std::int32_t cv[16];     ///< control point indices, row-major, row = v
  std::int32_t owned;      ///< offset of its (2^k+1)^2 points in Tables::gridOwned
  std::int32_t runs;       ///< offset of its runs' first vertices in Tables::gridRunVertex
  std::int32_t points;     ///< offset of its owned points' grid points in Tables::gridOrderPoint (shared)
  std::int32_t pieces;     ///< offset of its blocks' StorePieces in Tables::storePieces (shared)
  std::uint16_t ordered;   ///< how many owned points (0 for a refined grid)
  std::uint16_t runCount;  ///< how many runs of consecutive output vertices they make
  std::uint8_t k;          ///< L - patch depth
  std::uint8_t ufold;      ///< phantom folds along u
  std::uint8_t vfold;      ///< phantom folds along v
};

/// A grid's 16 control points as float offsets from the first, which they are
/// close to; `origin` gets the first. Every build of the grid kernels starts
/// from these same floats.
[[gnu::always_inline]] inline void loadRelative(const GridPatch& g, const double* points, float P[16][3],
                                                double origin[3]) {
  const double* o = points + 3 * g.cv[0];
  origin[0] = o[0];
  origin[1] = o[1];
  origin[2] = o[2];
  for (int q = 0; q < 16; ++q) {
    const double* p = points + 3 * g.cv[q];
    P[q][0] = static_cast<float>(p[0] - origin[0]);
    P[q][1] = static_cast<float>(p[1] - origin[1]);
    P[q][2] = static_cast<float>(p[2] - origin[2]);
  }
}

constexpr std::size_t kPrefetchAboveBytes = std::size_t{32} << 20;  // positions + normals
constexpr int kPrefetchStride = 8;  // grid points; an output row is 12 bytes, a cache line 64

/// The builds of the grid kernels: the generic kernels compiled for the
/// baseline x86-64, and the AVX2 and AVX-512 kernels written with their
/// intrinsics (refiner_grids_avx2.cpp, refiner_grids_avx512.cpp). All give
/// the same bytes: the same operations in the same order, no fused
/// multiply-add in any (-ffp-contract=off), IEEE square roots and divisions.
enum class GridKernel { Baseline, Avx2, Avx512 };

struct GridKernelName {
  GridKernel kernel;
  const char* name;
};
inline constexpr GridKernelName kGridKernelNames[] = {
    {GridKernel::Baseline, "baseline"}, {GridKernel::Avx2, "avx2"}, {GridKernel::Avx512, "avx512"}};
const char* gridKernelName(GridKernel k);

/// Half-open range per thread.
struct Range {
  int begin = 0;
  int end = 0;
};

struct Tables {
  bool limit = false;
  int cageVertices = 0;
  int controlPoints = 0;  ///< cage + stencil points
  int scratchPoints = 0;  ///< refined intermediate points after the control points

  // 1. control point rows, in order: point cpDst[r] = sum w * point[idx], where
  // idx is a cage vertex or the destination of an earlier row.
  std::vector<int> cpDst;
  std::vector<int> cpOffsets;  ///< rows + 1
  std::vector<int> cpIndices;
  std::vector<double> cpWeights;

  // 2. grid patches
  Basis1D basis;
  std::vector<GridPatch> grids;
  /// Per grid point, its output vertex, or -1 where another writer owns it.
  /// 32 bits: 16-bit codes over a few bases per grid (the indices of one grid
  /// fall in short runs) read 1.2 MB less per frame on the reference workload,
  /// but decoding them cost more time than the bytes saved (docs/design.md §6).
  std::vector<std::int32_t> gridOwned;
  /// A limit grid's owned points once more, sorted by output vertex, for the
  /// AVX2 and AVX-512 kernels, which evaluate them in that order: the output comes in
  /// runs of consecutive vertices (OpenSubdiv numbers the children of a face,
  /// of an edge, of a vertex together), each written with whole-vector
  /// stores, and the points other grids own are not evaluated at all.
  /// gridRunVertex: the first vertex of each run (the store pieces give the
  /// rest); gridOrderPoint: each point's place in the grid, u in the low
  /// byte, v in the high one, once for all the grids with the same list (30
  /// distinct lists for the 10,266 grids of level 3 of the reference
  /// workload, and as many for 16 times the faces).
  std::vector<std::int32_t> gridRunVertex;
  std::vector<std::uint16_t> gridOrderPoint;
  /// The stores of the ordered grids' blocks, once for each distinct run
  /// pattern (15 at level 3 of the reference workload, 140 pieces): computing them
  /// per block in the kernel took as long as all its arithmetic (docs/design.md §6.2).
  std::vector<StorePiece> storePieces;
  /// Where the common pattern's pieces (kCommonPieces) are in storePieces,
  /// -1 if no grid has it: the grids whose `pieces` is this have it.
  std::int32_t commonPieces = -1;

  // 3a. generic limit points
  std::vector<int> genOut;         ///< output index per point
  std::vector<int> genOffsets;     ///< points + 1
  std::vector<int> genIndices;     ///< control point indices
  std::vector<double> genWeights;  ///< 3 per index: P, dP/du, dP/dv

  // 3b. refined stencil rows, in OpenSubdiv's order (a row may read rows above it).
  // Encoded point: >= 0 is a control/scratch point, < 0 is output vertex -1-x.
  std::vector<int> rowDst;
  std::vector<int> rowOffsets;  ///< rows + 1
  std::vector<int> rowSrc;
  std::vector<double> rowWeights;

  // 4. normals from incident faces
  int facesPerNormal = 4;       ///< vertices per incident face (4 quads, 3 triangles)
  std::vector<int> nrmOut;      ///< output vertex
  std::vector<int> nrmOffsets;  ///< entries + 1, in faces
  std::vector<int> nrmFaces;    ///< facesPerNormal vertex indices per face
  std::vector<int> zeroNormal;  ///< vertices in no output face

  /// Whether the grid kernels prefetch, for writing, a sample of the output
  /// rows of the grid after the one they write (every kPrefetchStride-th of
  /// its points). Only for outputs over kPrefetchAboveBytes: those no longer
  /// stay in the cache from one frame to the next, so each grid's scattered
  /// rows are read from memory before they are written, and the prefetch
  /// overlaps that with the grid before. A smaller output pays for the
  /// prefetch instructions and gains nothing (docs/design.md §6).
  bool prefetchOutput = false;

  // Work split, one range per thread (chosen once; output does not depend on it).
  std::vector<Range> gridSplit, genSplit, nrmSplit;

  std::size_t bytes() const;
  /// What evaluate() reads of these per frame when the grids run build
  /// `kernel`: bytes() but the grid and basis tables that build's kernels do
  /// not read.
  std::size_t frameBytes(GridKernel kernel) const;
};

/// Raw output views: row i at data + i * stride.
struct OutView {
  float* pos;
  std::ptrdiff_t posStride;
  float* nrm;
  std::ptrdiff_t nrmStride;
};

// Kernels; `points` is the control point buffer (controlPoints + scratchPoints by 3).
// It is double: control points of deeply isolated patches lie 2^-6 of a cage
// edge apart, closer than float resolves far from the origin, and their
// differences are the tangents. Grids convert their 16 points to float relative
// to the first, so the bulk of the work stays float.
void copyCage(const Tables& t, const double* cage, std::ptrdiff_t cageStride, Range r, double* points);
void runControlStencils(const Tables& t, double* points);
void runRows(const Tables& t, double* points, const OutView& out);
void runGrids(const Tables& t, Range r, const double* points, const OutView& out, float* scratch);
void runGeneric(const Tables& t, Range r, const double* points, const OutView& out);
void runFaceNormals(const Tables& t, Range r, const OutView& out);
void runZeroNormals(const Tables& t, const OutView& out);

/// x, y, z / |(x, y, z)| into dst, or zero when the length is zero or not finite.
inline void normaliseInto(float x, float y, float z, float* dst) {
  const float len2 = x * x + y * y + z * z;
  if (len2 > 0.0f && std::isfinite(len2)) {
    const float inv = 1.0f / std::sqrt(len2);
    dst[0] = x * inv;
    dst[1] = y * inv;
    dst[2] = z * inv;
  } else {
    dst[0] = dst[1] = dst[2] = 0.0f;
  }
}

/// Whether this CPU runs build `k`.
bool gridKernelRuns(GridKernel k);
/// What SQUASHPOSE_SIMD=`asked` (not empty) makes of a CPU whose best build is
/// `best`: the build to run, and why the request is not followed (empty when it is).
struct GridKernelRequest {
  GridKernel kernel;
  std::string problem;
};
GridKernelRequest readGridKernelRequest(const char* asked, GridKernel best);
/// The build runGrids uses: the best this CPU runs, chosen once per process,
/// unless SQUASHPOSE_SIMD names a lower one (baseline, avx2). In refiner_simd.cpp.
GridKernel gridKernel();
/// For tests and benchmarks: makes runGrids use `k` from now on, in every
/// Refiner of the process. Throws std::invalid_argument if the CPU cannot run it.
void useGridKernel(GridKernel k);

/// The limit and refined kernels of one grid in AVX-512 intrinsics
/// (refiner_grids_avx512.cpp), for every grid; the refined one keeps the
/// grid in `scratch` (RefinePlanes). Only for a CPU that runs GridKernel::Avx512.
[[gnu::target("avx512f,avx512vl,avx512bw,avx512dq")]] void limitGridAvx512(const Tables& t, const GridPatch& g,
                                                                           const double* points, const OutView& out);
[[gnu::target("avx512f,avx512vl,avx512bw,avx512dq")]] void refinedGridAvx512(const Tables& t, const GridPatch& g,
                                                                             const double* points, const OutView& out,
                                                                             float* scratch);

/// The same two in AVX2 intrinsics (refiner_grids_avx2.cpp), for the same
/// grids; only for a CPU that runs GridKernel::Avx2.
[[gnu::target("avx2")]] void limitGridAvx2(const Tables& t, const GridPatch& g, const double* points,
                                           const OutView& out);
[[gnu::target("avx2")]] void refinedGridAvx2(const Tables& t, const GridPatch& g, const double* points,
                                             const OutView& out, float* scratch);

/// Builds Tables::storePieces: each ordered grid's pieces, shared by the
/// grids whose runs start at the same entries (refiner_store_pieces.cpp).
class StorePieceTable {
 public:
  StorePieceTable(std::vector<StorePiece>& pieces, std::vector<std::int32_t>& runVertex)
      : pieces_(pieces), runVertex_(runVertex) {}
  /// Where the pieces of the common pattern are (-1: no grid had it).
  std::int32_t commonPieces() const { return common_; }
  /// Sets g.pieces, g.runs and g.runCount for its ordered list `vertex`
  /// (g.ordered entries), appending its runs' first vertices to runVertex.
  void add(GridPatch& g, const std::int32_t* vertex);

 private:
  std::vector<StorePiece>& pieces_;
  std::vector<std::int32_t>& runVertex_;
  std::map<std::vector<std::uint64_t>, std::int32_t> known_;
  std::vector<StorePiece> scratch_;
  std::vector<int> runOf_, runStart_;
  std::int32_t common_ = -1;
};

/// Floats of per-thread scratch runGrids needs.
std::size_t gridScratchFloats();

/// The planes the AVX2 and AVX-512 refined kernels keep a grid in, in the
/// per-thread scratch: the extended grid, E[c][j] its row j of coordinate c,
/// and the area vectors of its cells, C[c][j] those between rows j and
/// j + 1; rows of paddedRefineRow(K) floats, 64-byte aligned. (On the stack
/// they would take 128 KB at k = 6.)
template <int K>
struct RefinePlanes {
  static constexpr int kRows = (1 << K) + 3, kWidth = paddedRefineRow(K);
  /// E and C, and 16 floats to align them.
  static constexpr std::size_t kFloats = 3 * static_cast<std::size_t>(2 * kRows - 1) * kWidth + 16;
  float (*E)[kRows][kWidth];
  float (*C)[kRows - 1][kWidth];
  explicit RefinePlanes(float* scratch) {
    auto* at = reinterpret_cast<float*>((reinterpret_cast<std::uintptr_t>(scratch) + 63) & ~std::uintptr_t{63});
    E = reinterpret_cast<float(*)[kRows][kWidth]>(at);
    C = reinterpret_cast<float(*)[kRows - 1][kWidth]>(at + 3 * kRows * kWidth);
  }
};

}  // namespace squashpose::subdiv::detail
