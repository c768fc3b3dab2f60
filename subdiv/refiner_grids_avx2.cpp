// The kernels of refiner_grids_avx512.cpp for AVX2, for every grid. The
// limit one evaluates a grid's owned points in output order
// (Tables::gridOrderPoint), so that the output goes out as the planned stores
// (Tables::storePieces) rather than as 4 stores per point, and the points
// other grids own are not evaluated. A block of 16 list entries is two
// registers of 8 here; each of its 16-float pieces is two 8-float stores,
// masked unless whole. AVX2 has no two-register permute, so a first-pass row of 2^k + 1
// points is its entries in registers of 8 and the last entry broadcast in
// one more; a lane's entry is a permute of each and a blend. Up to k = 4 (one
// to three registers) the sequence is fixed; rows of 33 and 65 (k = 5, 6) are
// 5 and 9 registers, and a block permutes only those its lanes read. The
// refined one keeps each row of the extended grid in 2 to 10 registers and
// normalises 8 normals at a time.
//
// The arithmetic is the generic kernels', operation for operation and in the
// same order (no fused multiply-add), so the bytes are the same.
#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>

#include "subdiv/refiner_avx2_rows.h"
#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

#define SQUASHPOSE_AVX2 gnu::target("avx2")

// ((w0 a0 + w1 a1) + w2 a2) + w3 a3: the generic kernel's order.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline __m256 dot4(__m256 w0, __m256 a0, __m256 w1, __m256 a1, __m256 w2,
                                                           __m256 a2, __m256 w3, __m256 a3) {
  return _mm256_add_ps(
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w0, a0), _mm256_mul_ps(w1, a1)), _mm256_mul_ps(w2, a2)),
      _mm256_mul_ps(w3, a3));
}

/// A row of a limit grid's first pass, or of its v weights, as the permutes
/// read it: entries 0-7, 8-15, ... in registers of 8 (one up to k = 3, 2^k / 8
/// from k = 3), and for k >= 3 the last entry, 2^k, in every lane of one more.
template <int K>
struct Row {
  static constexpr int kFull = K <= 2 ? 1 : (1 << K) / 8;
  static constexpr int kRegisters = K <= 2 ? 1 : kFull + 1;
  __m256 r[kRegisters];
};

/// Entries at..at + 7 of a planar table's 4 planes (`W` floats apart) times the control row p.
template <int W>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline __m256 eightOf(const float* t, int at, const float p[4]) {
  return dot4(_mm256_loadu_ps(t + at), _mm256_set1_ps(p[0]), _mm256_loadu_ps(t + W + at), _mm256_set1_ps(p[1]),
              _mm256_loadu_ps(t + 2 * W + at), _mm256_set1_ps(p[2]), _mm256_loadu_ps(t + 3 * W + at),
              _mm256_set1_ps(p[3]));
}

/// A planar table's 4 planes (`W` floats apart) times the control row p:
/// entry i is ((t0[i] p0 + t1[i] p1) + t2[i] p2) + t3[i] p3.
template <int K, int W>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline Row<K> firstPass(const float* t, const float p[4]) {
  Row<K> row;
  for (int a = 0; a < Row<K>::kFull; ++a) row.r[a] = eightOf<W>(t, 8 * a, p);
  if constexpr (K >= 3) {
    constexpr int last = 1 << K;
    const float v = ((t[last] * p[0] + t[W + last] * p[1]) + t[2 * W + last] * p[2]) + t[3 * W + last] * p[3];
    row.r[Row<K>::kFull] = _mm256_set1_ps(v);
  }
  return row;
}

template <int K>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline Row<K> loadRow(const float* from) {
  Row<K> row;
  for (int a = 0; a < Row<K>::kFull; ++a) row.r[a] = _mm256_loadu_ps(from + 8 * a);
  if constexpr (K >= 3) row.r[Row<K>::kFull] = _mm256_set1_ps(from[1 << K]);
  return row;
}

/// Up to this k a row's entries are gathered by a fixed sequence of permutes
/// and blends (EntriesOf), beyond it over the registers a block reads (WindowOf).
constexpr int kMaxFixedGatherDepth = 4;

/// Which of a row's registers each lane reads: past entry 7, past entry 15.
struct Lanes {
  __m256i index;
  __m256 past7, past15;
};

[[SQUASHPOSE_AVX2, gnu::always_inline]] inline Lanes lanesOf(__m256i index) {
  return {index, _mm256_castsi256_ps(_mm256_cmpgt_epi32(index, _mm256_set1_epi32(7))),
          _mm256_castsi256_ps(_mm256_cmpgt_epi32(index, _mm256_set1_epi32(15)))};
}

/// Each lane's entry of a row, lane l taking entry index[l], for k <= 4.
/// `TakesLast`: whether a lane may take the row's last entry, 2^k (most
/// blocks of 8 take none, and then need no blend for it).
template <int K, bool TakesLast>
struct EntriesOf {
  static_assert(K <= kMaxFixedGatherDepth);
  Lanes at;
  [[SQUASHPOSE_AVX2, gnu::always_inline]] __m256 of(const Row<K>& row) const {
    // The permute reads the index's low 3 bits: entry 8 + i of the second register is its lane i.
    __m256 v = _mm256_permutevar8x32_ps(row.r[0], at.index);
    if constexpr (K == 3 && TakesLast) v = _mm256_blendv_ps(v, row.r[1], at.past7);
    if constexpr (K == 4) {
      v = _mm256_blendv_ps(v, _mm256_permutevar8x32_ps(row.r[1], at.index), at.past7);
      if constexpr (TakesLast) v = _mm256_blendv_ps(v, row.r[2], at.past15);
    }
    return v;
  }
};

/// The least of 8 integers.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline int leastOf(__m256i x) {
  __m256i m = _mm256_min_epi32(x, _mm256_permute2x128_si256(x, x, 1));
  m = _mm256_min_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm256_cvtsi256_si32(_mm256_min_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(2, 3, 0, 1))));
}

/// The greatest of 8 integers.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline int greatestOf(__m256i x) {
  __m256i m = _mm256_max_epi32(x, _mm256_permute2x128_si256(x, x, 1));
  m = _mm256_max_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm256_cvtsi256_si32(_mm256_max_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(2, 3, 0, 1))));
}

/// Each lane's entry of a row, for k = 5 and 6, whose rows are 5 and 9
/// registers: only the registers from the lowest lane's to the highest's
/// are permuted and blended (a block's 8 points are close together in the
/// grid, so most blocks read one or two).
template <int K>
struct WindowOf {
  static_assert(K > kMaxFixedGatherDepth);
  __m256i index;
  int lo, hi;
  __m256 from[Row<K>::kRegisters];  ///< from[a], lo < a <= hi: the lanes whose entry is in register a or above
  [[SQUASHPOSE_AVX2, gnu::always_inline]] explicit WindowOf(__m256i entry)
      : index(entry), lo(leastOf(entry) / 8), hi(greatestOf(entry) / 8) {
    for (int a = lo + 1; a <= hi; ++a)
      from[a] = _mm256_castsi256_ps(_mm256_cmpgt_epi32(entry, _mm256_set1_epi32(8 * a - 1)));
  }
  [[SQUASHPOSE_AVX2, gnu::always_inline]] __m256 of(const Row<K>& row) const {
    __m256 v = _mm256_permutevar8x32_ps(row.r[lo], index);
    for (int a = lo + 1; a <= hi; ++a) v = _mm256_blendv_ps(v, _mm256_permutevar8x32_ps(row.r[a], index), from[a]);
    return v;
  }
};

/// Whether any lane takes a row's last entry, 2^k.
template <int K>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline bool takesLast(const Lanes& at) {
  if constexpr (K <= 2) return false;
  return _mm256_movemask_ps(K == 3 ? at.past7 : at.past15) != 0;
}

/// 8 points' x, y and z, a register each.
struct Planes {
  __m256 c[3];
};

/// normaliseInto's arithmetic on 8 vectors: x, y, z / |(x, y, z)|, or zero
/// where the length is zero or not finite.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline Planes normalised(__m256 x, __m256 y, __m256 z) {
  const __m256 len2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(x, x), _mm256_mul_ps(y, y)), _mm256_mul_ps(z, z));
  const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(len2));
  // Positive finite floats are the bit patterns 1..0x7f7fffff: an unsigned
  // compare, made signed by flipping the top bit of both sides.
  const __m256i flip = _mm256_set1_epi32(static_cast<int>(0x80000000u));
  const __m256i below = _mm256_xor_si256(_mm256_sub_epi32(_mm256_castps_si256(len2), _mm256_set1_epi32(1)), flip);
  const __m256 keep =
      _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_xor_si256(_mm256_set1_epi32(0x7f7fffff), flip), below));
  return {{_mm256_and_ps(_mm256_mul_ps(x, inv), keep), _mm256_and_ps(_mm256_mul_ps(y, inv), keep),
           _mm256_and_ps(_mm256_mul_ps(z, inv), keep)}};
}

/// Where float f of 8 interleaved points x0 y0 z0 x1 ... z7 comes from: it
/// is coordinate f % 3 of point f / 3, and since 3 and 8 are coprime each
/// coordinate's 8 floats fall on 8 different lanes (f % 8). So one permute
/// of each plane puts its floats on their lanes, and two blends per register
/// pick the coordinate.
struct InterleaveIndex {
  std::int32_t lane[3][8];  ///< plane c's permute: the point whose coordinate c lands on lane l
};

constexpr InterleaveIndex makeInterleaveIndex() {
  InterleaveIndex t{};
  for (int point = 0; point < 8; ++point)
    for (int c = 0; c < 3; ++c) t.lane[c][(3 * point + c) % 8] = point;
  return t;
}

alignas(32) constexpr InterleaveIndex kInterleave = makeInterleaveIndex();

/// Register q's blends: bit l set where lane l holds coordinate 1 (y), and
/// where it holds coordinate 2 (z).
constexpr int blendMask(int q, int coordinate) {
  int mask = 0;
  for (int l = 0; l < 8; ++l)
    if ((8 * q + l) % 3 == coordinate) mask |= 1 << l;
  return mask;
}

/// 8 points as 24 floats x0 y0 z0 x1 ... z7: the layout of 8 consecutive output rows.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void interleave(const Planes& p, float* to) {
  __m256 c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = _mm256_permutevar8x32_ps(p.c[k], _mm256_load_si256(reinterpret_cast<const __m256i*>(kInterleave.lane[k])));
  constexpr int y0 = blendMask(0, 1), z0 = blendMask(0, 2), y1 = blendMask(1, 1), z1 = blendMask(1, 2),
                y2 = blendMask(2, 1), z2 = blendMask(2, 2);
  _mm256_store_ps(to, _mm256_blend_ps(_mm256_blend_ps(c[0], c[1], y0), c[2], z0));
  _mm256_store_ps(to + 8, _mm256_blend_ps(_mm256_blend_ps(c[0], c[1], y1), c[2], z1));
  _mm256_store_ps(to + 16, _mm256_blend_ps(_mm256_blend_ps(c[0], c[1], y2), c[2], z2));
}

/// The 8 lanes of `bits` (bit l for lane l) as a maskstore's mask.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline __m256i laneMask(unsigned bits) {
  const __m256i lane = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), lane), lane);
}

/// A block's 48 interleaved floats written as its pieces (StorePiece), each
/// piece's 16 floats as two 8-float stores. Returns the next block's first
/// piece.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline const StorePiece* storePieces(const std::int32_t* runVertex,
                                                                             const StorePiece* piece, const float* pos,
                                                                             const float* nrm, const OutView& rows) {
  // Addresses as integers: a store's first lane may lie before the output's first row.
  const auto posAt = reinterpret_cast<std::uintptr_t>(rows.pos), nrmAt = reinterpret_cast<std::uintptr_t>(rows.nrm);
  for (;; ++piece) {
    const int q = piece->q;
    const std::uintptr_t shift = sizeof(float) * storeShift(runVertex, *piece);
    for (int half = 0; half < 2; ++half) {
      const unsigned bits = (piece->mask >> (8 * half)) & 0xffu;
      if (bits == 0) continue;
      const std::uintptr_t at = shift + sizeof(float) * 8 * static_cast<std::uintptr_t>(half);
      const int from = 16 * q + 8 * half;
      // A whole half is a plain store: masked ones are slower (level 3 of
      // the reference workload 2-5% faster so).
      if (bits == 0xffu) {
        _mm256_storeu_ps(reinterpret_cast<float*>(posAt + at), _mm256_load_ps(pos + from));
        _mm256_storeu_ps(reinterpret_cast<float*>(nrmAt + at), _mm256_load_ps(nrm + from));
        continue;
      }
      const __m256i mask = laneMask(bits);
      _mm256_maskstore_ps(reinterpret_cast<float*>(posAt + at), mask, _mm256_load_ps(pos + from));
      _mm256_maskstore_ps(reinterpret_cast<float*>(nrmAt + at), mask, _mm256_load_ps(nrm + from));
    }
    if (piece->last) return piece + 1;
  }
}

/// Piece I of kCommonPieces, its halves' masks, registers and offsets constants.
template <int I>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void storeCommonPiece(const std::int32_t* runVertex, const float* pos,
                                                                     const float* nrm, std::uintptr_t posAt,
                                                                     std::uintptr_t nrmAt) {
  constexpr StorePiece piece = kCommonPieces.piece[I];
  const std::uintptr_t shift = sizeof(float) * storeShift(runVertex, piece);
  for (int half = 0; half < 2; ++half) {
    const unsigned bits = (piece.mask >> (8 * half)) & 0xffu;
    if (bits == 0) continue;
    const std::uintptr_t at = shift + sizeof(float) * 8 * static_cast<std::uintptr_t>(half);
    const int from = 16 * piece.q + 8 * half;
    if (bits == 0xffu) {
      _mm256_storeu_ps(reinterpret_cast<float*>(posAt + at), _mm256_load_ps(pos + from));
      _mm256_storeu_ps(reinterpret_cast<float*>(nrmAt + at), _mm256_load_ps(nrm + from));
    } else {
      const __m256i mask = laneMask(bits);
      _mm256_maskstore_ps(reinterpret_cast<float*>(posAt + at), mask, _mm256_load_ps(pos + from));
      _mm256_maskstore_ps(reinterpret_cast<float*>(nrmAt + at), mask, _mm256_load_ps(nrm + from));
    }
  }
}

template <int Block, int... I>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void storeCommonPieces(const std::int32_t* runVertex, const float* pos,
                                                                      const float* nrm, const OutView& rows,
                                                                      std::integer_sequence<int, I...>) {
  const auto posAt = reinterpret_cast<std::uintptr_t>(rows.pos), nrmAt = reinterpret_cast<std::uintptr_t>(rows.nrm);
  (storeCommonPiece<kCommonPieces.blockBegin[Block] + I>(runVertex, pos, nrm, posAt, nrmAt), ...);
}

/// Block `block` of a grid with the common run pattern, its pieces as
/// constants (the AVX-512 kernel's storeCommonBlock).
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void storeCommonBlock(int block, const std::int32_t* runVertex,
                                                                     const float* pos, const float* nrm,
                                                                     const OutView& rows) {
  constexpr auto& b = kCommonPieces.blockBegin;
  switch (block) {
    case 0:
      storeCommonPieces<0>(runVertex, pos, nrm, rows, std::make_integer_sequence<int, b[1] - b[0]>{});
      break;
    case 1:
      storeCommonPieces<1>(runVertex, pos, nrm, rows, std::make_integer_sequence<int, b[2] - b[1]>{});
      break;
    case 2:
      storeCommonPieces<2>(runVertex, pos, nrm, rows, std::make_integer_sequence<int, b[3] - b[2]>{});
      break;
    default:
      storeCommonPieces<3>(runVertex, pos, nrm, rows, std::make_integer_sequence<int, b[4] - b[3]>{});
      break;
  }
}

/// A block's `valid` points row by row, for outputs whose rows are not 3 floats apart.
inline void storeRows(const std::int32_t* vertex, int valid, const float* pos, const float* nrm, const OutView& rows) {
  for (int a = 0; a < valid; ++a) {
    const std::ptrdiff_t v = vertex[a];
    std::memcpy(rows.pos + v * rows.posStride, pos + 3 * a, 3 * sizeof(float));
    std::memcpy(rows.nrm + v * rows.nrmStride, nrm + 3 * a, 3 * sizeof(float));
  }
}

/// Up to 8 list entries' grid points (u in the low byte, v in the high one), zero past `count`.
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline __m256i loadPoints(const std::uint16_t* at, int count) {
  if (count >= 8) return _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(at)));
  alignas(16) std::uint16_t some[8] = {};
  std::memcpy(some, at, sizeof(std::uint16_t) * static_cast<std::size_t>(count));
  return _mm256_cvtepu16_epi32(_mm_load_si128(reinterpret_cast<const __m128i*>(some)));
}

/// A grid's first pass: each control row's value Q and u-derivative dQ
/// along the grid's u, per coordinate, and the weights of control row r
/// along v, value B and derivative D.
template <int K>
struct GridRows {
  Row<K> Q[3][4], dQ[3][4], B[4], D[4];
};

/// Each lane's entry of four rows.
template <int K, class Entries>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void gatherFour(const Entries& at, const Row<K> (&rows)[4],
                                                               __m256 (&to)[4]) {
  for (int r = 0; r < 4; ++r) to[r] = at.of(rows[r]);
}

/// The second pass for 8 list entries, lane l at grid point (column[l],
/// row[l]): position p (plus the grid's origin o) and normal n.
template <int K, class Columns, class Rows>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void evaluateEight(const Columns& column, const Rows& row,
                                                                  const GridRows<K>& g, const __m256 o[3], Planes& p,
                                                                  Planes& n) {
  __m256 b[4], d[4];
  gatherFour<K>(row, g.B, b);
  gatherFour<K>(row, g.D, d);
  Planes pu, pv;
  for (int c = 0; c < 3; ++c) {
    __m256 q[4], e[4];
    gatherFour<K>(column, g.Q[c], q);
    gatherFour<K>(column, g.dQ[c], e);
    p.c[c] = _mm256_add_ps(dot4(b[0], q[0], b[1], q[1], b[2], q[2], b[3], q[3]), o[c]);
    pu.c[c] = dot4(b[0], e[0], b[1], e[1], b[2], e[2], b[3], e[3]);
    pv.c[c] = dot4(d[0], q[0], d[1], q[1], d[2], q[2], d[3], q[3]);
  }
  n = normalised(_mm256_sub_ps(_mm256_mul_ps(pu.c[1], pv.c[2]), _mm256_mul_ps(pu.c[2], pv.c[1])),
                 _mm256_sub_ps(_mm256_mul_ps(pu.c[2], pv.c[0]), _mm256_mul_ps(pu.c[0], pv.c[2])),
                 _mm256_sub_ps(_mm256_mul_ps(pu.c[0], pv.c[1]), _mm256_mul_ps(pu.c[1], pv.c[0])));
}

// The AVX-512 kernel's scheme (gridLimitOrdered there): the first pass makes
// each control row's value and u-derivative along the grid's u; lane l of a
// block takes list entry l's u entry of those rows and its v weights, and the
// second pass sums them in the generic kernel's order.
// A function of its own for each k: inlined into one switch, the large
// grids' kernels took registers from the small ones' (2.4% more instructions
// at level 3).
template <int K>
[[SQUASHPOSE_AVX2, gnu::noinline]] void gridLimitOrdered(const Tables& t, const GridPatch& g, const double* points,
                                                         const OutView& out) {
  constexpr int w = paddedRow(K);
  const float* bu = t.basis.planar[K][g.ufold].data();
  const float* bv = t.basis.planar[K][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  GridRows<K> first;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      const float p[4] = {P[4 * r][c], P[4 * r + 1][c], P[4 * r + 2][c], P[4 * r + 3][c]};
      first.Q[c][r] = firstPass<K, w>(bu, p);
      first.dQ[c][r] = firstPass<K, w>(bu + 4 * w, p);
    }
  for (int r = 0; r < 4; ++r) {
    first.B[r] = loadRow<K>(bv + r * w);
    first.D[r] = loadRow<K>(bv + (4 + r) * w);
  }
  const __m256 o[3] = {_mm256_set1_ps(static_cast<float>(origin[0])), _mm256_set1_ps(static_cast<float>(origin[1])),
                       _mm256_set1_ps(static_cast<float>(origin[2]))};
  const std::int32_t* runVertex = t.gridRunVertex.data() + g.runs;
  const std::uint16_t* at = t.gridOrderPoint.data() + g.points;
  const bool rowsOf3 = out.posStride == 3 && out.nrmStride == 3;
  const bool common = K == kCommonDepth && rowsOf3 && g.pieces == t.commonPieces;
  const StorePiece* piece = t.storePieces.data() + g.pieces;
  alignas(32) float pos[48], nrm[48];
  for (int x0 = 0; x0 < g.ordered; x0 += 16) {
    const int valid = std::min(16, g.ordered - x0);
    for (int half = 0; 8 * half < valid; ++half) {
      const __m256i uv = loadPoints(at + x0 + 8 * half, valid - 8 * half);
      const __m256i u = _mm256_and_si256(uv, _mm256_set1_epi32(0xff)), v = _mm256_srli_epi32(uv, 8);
      Planes p, n;
      if constexpr (K <= kMaxFixedGatherDepth) {
        const Lanes column = lanesOf(u), row = lanesOf(v);
        const bool columnsTakeLast = takesLast<K>(column), rowsTakeLast = takesLast<K>(row);
        if (columnsTakeLast && rowsTakeLast)
          evaluateEight<K>(EntriesOf<K, true>{column}, EntriesOf<K, true>{row}, first, o, p, n);
        else if (columnsTakeLast)
          evaluateEight<K>(EntriesOf<K, true>{column}, EntriesOf<K, false>{row}, first, o, p, n);
        else if (rowsTakeLast)
          evaluateEight<K>(EntriesOf<K, false>{column}, EntriesOf<K, true>{row}, first, o, p, n);
        else
          evaluateEight<K>(EntriesOf<K, false>{column}, EntriesOf<K, false>{row}, first, o, p, n);
      } else {
        evaluateEight<K>(WindowOf<K>(u), WindowOf<K>(v), first, o, p, n);
      }
      interleave(p, pos + 24 * half);
      interleave(n, nrm + 24 * half);
    }
    if (common) {
      storeCommonBlock(x0 / 16, runVertex, pos, nrm, out);
    } else if (rowsOf3) {
      piece = storePieces(runVertex, piece, pos, nrm, out);
    } else {
      std::int32_t vertex[16];
      piece = blockVertices(runVertex, piece, vertex);
      storeRows(vertex, valid, pos, nrm, out);
    }
  }
}

/// Half h of a row of 8 H floats, moved by one point: lane l is the row's
/// point 8 h + l + 1 (zero past the row's end).
template <int H>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline __m256 shifted(const float* row, int h) {
  const float* from = row + 8 * h + 1;
  if (h + 1 < H) return _mm256_loadu_ps(from);
  return _mm256_maskload_ps(from, _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, -1, 0));
}

/// The `valid` first of 8 points into the rows `own` gives (-1: another grid's).
template <int... Lanes>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void storeLanes(const std::int32_t* own, int valid, const Transposed8& p,
                                                               const Transposed8& n, const OutView& out,
                                                               std::integer_sequence<int, Lanes...>) {
  (storeLane8<Lanes>(own, valid, p, n, out), ...);
}

// The refined kernel of refiner_grids_avx512.cpp (gridRefinedWide there), 8
// lanes wide: the extended grid of level-L points (2^K + 3 a side) as rows of
// registers, the area vectors of its cells, and for each output row its
// points and the normalised sums of the four cells around each, in the
// generic kernel's order of operations; each row written alone
// (refiner_avx2_rows.h), as the grid's points are in grid order.
template <int K>
[[SQUASHPOSE_AVX2, gnu::always_inline]] inline void gridRefined(const Tables& t, const GridPatch& g,
                                                                const double* points, const OutView& out,
                                                                float* scratch) {
  constexpr int m = (1 << K) + 1, e = m + 2, ce = e - 1, w = paddedRefineRow(K), H = w / 8;
  const float* mu = t.basis.planarRefine[K][g.ufold].data();
  const float* mv = t.basis.refine[K][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  const RefinePlanes<K> planes(scratch);
  const auto E = planes.E;
  const auto C = planes.C;
  for (int c = 0; c < 3; ++c) {
    __m256 R[4][H];
    for (int r = 0; r < 4; ++r) {
      const float p[4] = {P[4 * r][c], P[4 * r + 1][c], P[4 * r + 2][c], P[4 * r + 3][c]};
      for (int h = 0; h < H; ++h) R[r][h] = eightOf<w>(mu, 8 * h, p);
    }
    for (int j = 0; j < e; ++j) {
      const float* b = mv + 4 * j;
      for (int h = 0; h < H; ++h)
        _mm256_store_ps(E[c][j] + 8 * h, dot4(_mm256_set1_ps(b[0]), R[0][h], _mm256_set1_ps(b[1]), R[1][h],
                                              _mm256_set1_ps(b[2]), R[2][h], _mm256_set1_ps(b[3]), R[3][h]));
    }
  }
  // Area vector of each level-L quad: cross of its diagonals c - a and d - b.
  for (int j = 0; j < ce; ++j)
    for (int h = 0; h < H; ++h) {
      __m256 d1[3], d2[3];
      for (int c = 0; c < 3; ++c) {
        d1[c] = _mm256_sub_ps(shifted<H>(E[c][j + 1], h), _mm256_load_ps(E[c][j] + 8 * h));
        d2[c] = _mm256_sub_ps(_mm256_load_ps(E[c][j + 1] + 8 * h), shifted<H>(E[c][j], h));
      }
      _mm256_store_ps(C[0][j] + 8 * h, _mm256_sub_ps(_mm256_mul_ps(d1[1], d2[2]), _mm256_mul_ps(d1[2], d2[1])));
      _mm256_store_ps(C[1][j] + 8 * h, _mm256_sub_ps(_mm256_mul_ps(d1[2], d2[0]), _mm256_mul_ps(d1[0], d2[2])));
      _mm256_store_ps(C[2][j] + 8 * h, _mm256_sub_ps(_mm256_mul_ps(d1[0], d2[1]), _mm256_mul_ps(d1[1], d2[0])));
    }
  const std::int32_t* owned = t.gridOwned.data() + g.owned;
  for (int j = 0; j < m; ++j)
    for (int h = 0; 8 * h < m; ++h) {
      __m256 p[3], s[3];
      for (int c = 0; c < 3; ++c) {
        p[c] = _mm256_add_ps(shifted<H>(E[c][j + 1], h), _mm256_set1_ps(static_cast<float>(origin[c])));
        // The four cells around point (i, j), summed ((C[j][i] + C[j][i+1]) + C[j+1][i]) + C[j+1][i+1].
        s[c] = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_load_ps(C[c][j] + 8 * h), shifted<H>(C[c][j], h)),
                                           _mm256_load_ps(C[c][j + 1] + 8 * h)),
                             shifted<H>(C[c][j + 1], h));
      }
      const Planes n = normalised(s[0], s[1], s[2]);
      storeLanes(owned + j * m + 8 * h, std::min(8, m - 8 * h), transpose8(p[0], p[1], p[2]),
                 transpose8(n.c[0], n.c[1], n.c[2]), out, std::make_integer_sequence<int, 8>{});
    }
}

}  // namespace

[[SQUASHPOSE_AVX2]] void limitGridAvx2(const Tables& t, const GridPatch& g, const double* points, const OutView& out) {
  static_assert(kMaxGridDepth == 6);
  switch (g.k) {
    case 0:
      gridLimitOrdered<0>(t, g, points, out);
      break;
    case 1:
      gridLimitOrdered<1>(t, g, points, out);
      break;
    case 2:
      gridLimitOrdered<2>(t, g, points, out);
      break;
    case 3:
      gridLimitOrdered<3>(t, g, points, out);
      break;
    case 4:
      gridLimitOrdered<4>(t, g, points, out);
      break;
    case 5:
      gridLimitOrdered<5>(t, g, points, out);
      break;
    default:
      gridLimitOrdered<6>(t, g, points, out);
      break;
  }
}

[[SQUASHPOSE_AVX2]] void refinedGridAvx2(const Tables& t, const GridPatch& g, const double* points, const OutView& out,
                                         float* scratch) {
  static_assert(kMaxGridDepth == 6);
  switch (g.k) {
    case 0:
      gridRefined<0>(t, g, points, out, scratch);
      break;
    case 1:
      gridRefined<1>(t, g, points, out, scratch);
      break;
    case 2:
      gridRefined<2>(t, g, points, out, scratch);
      break;
    case 3:
      gridRefined<3>(t, g, points, out, scratch);
      break;
    case 4:
      gridRefined<4>(t, g, points, out, scratch);
      break;
    case 5:
      gridRefined<5>(t, g, points, out, scratch);
      break;
    default:
      gridRefined<6>(t, g, points, out, scratch);
      break;
  }
}

}  // namespace squashpose::subdiv::detail
