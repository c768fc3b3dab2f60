// The grid kernels of refiner_grids.cpp written out for AVX-512, for every
// grid. The generic limit kernel copies each row of the first pass once per
// grid row, so that its second pass is a flat loop; here a row is in
// registers (one up to k = 3, two for k = 4, three and five for k = 5 and 6),
// and a permute of each puts each point's entry in its lane instead. The limit kernel takes
// the grid's owned points in output order, so that each run of consecutive
// output rows goes out in whole-vector stores and the points another grid
// owns are not evaluated. The refined kernel keeps each row of the extended
// grid in 1 to 5 registers, and normalises 16 normals at a time where the
// generic one does each alone; its output goes out with 3-lane masked stores
// instead of six scalar ones per point.
//
// The arithmetic is the generic kernel's, operation for operation and in the
// same order (no fused multiply-add), so the bytes are the same.

// GCC 12's _mm512_undefined_ps() (the pass-through of unmasked intrinsics)
// trips -Wmaybe-uninitialized inside its own header (GCC bug 105593).
#if !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

#define SQUASHPOSE_AVX512 gnu::target("avx512f,avx512vl,avx512bw,avx512dq")

// ((w0 a0 + w1 a1) + w2 a2) + w3 a3: the generic kernel's order.
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline __m512 dot4(__m512 w0, __m512 a0, __m512 w1, __m512 a1, __m512 w2,
                                                             __m512 a2, __m512 w3, __m512 a3) {
  return _mm512_add_ps(
      _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(w0, a0), _mm512_mul_ps(w1, a1)), _mm512_mul_ps(w2, a2)),
      _mm512_mul_ps(w3, a3));
}

/// 16 points' (x, y, z) as 4 registers: register k holds, in its 128-bit lane
/// q, point 4q + k as (x, y, z, z).
struct Transposed {
  __m512 r[4];
};

[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Transposed transpose(__m512 x, __m512 y, __m512 z) {
  const __m512 xyLo = _mm512_unpacklo_ps(x, y), xyHi = _mm512_unpackhi_ps(x, y);  // x0 y0 x1 y1 | x2 y2 x3 y3
  const __m512 zLo = _mm512_unpacklo_ps(z, z), zHi = _mm512_unpackhi_ps(z, z);    // z0 z0 z1 z1 | z2 z2 z3 z3
  return {{_mm512_shuffle_ps(xyLo, zLo, _MM_SHUFFLE(1, 0, 1, 0)), _mm512_shuffle_ps(xyLo, zLo, _MM_SHUFFLE(3, 2, 3, 2)),
           _mm512_shuffle_ps(xyHi, zHi, _MM_SHUFFLE(1, 0, 1, 0)),
           _mm512_shuffle_ps(xyHi, zHi, _MM_SHUFFLE(3, 2, 3, 2))}};
}

/// 16 points' x, y and z, a register each.
struct Planes {
  __m512 c[3];
};

/// normaliseInto's arithmetic on 16 vectors: x, y, z / |(x, y, z)|, or zero
/// where the length is zero or not finite.
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Planes normalised(__m512 x, __m512 y, __m512 z) {
  const __m512 len2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(x, x), _mm512_mul_ps(y, y)), _mm512_mul_ps(z, z));
  const __m512 inv = _mm512_div_ps(_mm512_set1_ps(1.0f), _mm512_sqrt_ps(len2));
  // Positive finite floats are the bit patterns 1..0x7f7fffff.
  const __mmask16 keep = _mm512_cmplt_epu32_mask(_mm512_sub_epi32(_mm512_castps_si512(len2), _mm512_set1_epi32(1)),
                                                 _mm512_set1_epi32(0x7f7fffff));
  return {{_mm512_maskz_mul_ps(keep, x, inv), _mm512_maskz_mul_ps(keep, y, inv), _mm512_maskz_mul_ps(keep, z, inv)}};
}

[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Transposed transpose(const Planes& p) {
  return transpose(p.c[0], p.c[1], p.c[2]);
}

template <int Lane>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline __m128 pointOf(const Transposed& t) {
  return _mm512_extractf32x4_ps(t.r[Lane % 4], Lane / 4);
}

/// Lane `Lane`'s position and normal into their output rows, if it owns one.
/// The rows come by value: the masked stores take void*, so anything read
/// through a pointer after one of them would be read again.
template <int Lane>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void storeLane(__m512i owners, const Transposed& p,
                                                                const Transposed& n, OutView rows) {
  const std::ptrdiff_t v = _mm_extract_epi32(_mm512_extracti32x4_epi32(owners, Lane / 4), Lane % 4);
  if (v < 0) return;
  _mm_mask_storeu_ps(rows.pos + v * rows.posStride, 0x7, pointOf<Lane>(p));
  _mm_mask_storeu_ps(rows.nrm + v * rows.nrmStride, 0x7, pointOf<Lane>(n));
}

/// The lanes of `inside` whose owner is not -1, written out.
template <int... Lanes>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void storeLanes(const std::int32_t* owned, __mmask16 inside,
                                                                 const Transposed& p, const Transposed& n,
                                                                 const OutView& out,
                                                                 std::integer_sequence<int, Lanes...>) {
  const __m512i owners = _mm512_mask_loadu_epi32(_mm512_set1_epi32(-1), inside, owned);
  const OutView rows = out;
  (storeLane<Lanes>(owners, p, n, rows), ...);
}

/// A first-pass row of a limit grid in registers: one for up to 16 points
/// (k <= 3), two for 17 (k = 4), three for 33 and five for 65.
template <int Halves>
struct Row {
  __m512 half[Halves];
};

// ((w0 a0 + w1 a1) + w2 a2) + w3 a3 on each half, the planar table's rows
// `w` floats apart.
template <int Halves, int W>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Row<Halves> firstPass(const float* table, const float p[4]) {
  Row<Halves> row;
  for (int h = 0; h < Halves; ++h) {
    const float* t = table + 16 * h;
    row.half[h] =
        dot4(_mm512_loadu_ps(t), _mm512_set1_ps(p[0]), _mm512_loadu_ps(t + W), _mm512_set1_ps(p[1]),
             _mm512_loadu_ps(t + 2 * W), _mm512_set1_ps(p[2]), _mm512_loadu_ps(t + 3 * W), _mm512_set1_ps(p[3]));
  }
  return row;
}

/// Each lane's entry of `row`, lane l taking entry column[l].
template <int Halves>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline __m512 gather(__m512i column, const Row<Halves>& row) {
  static_assert(Halves == 1 || Halves == 2 || Halves == 3 || Halves == 5);
  if constexpr (Halves == 1) {
    return _mm512_permutexvar_ps(column, row.half[0]);
  } else if constexpr (Halves == 2) {
    return _mm512_permutex2var_ps(row.half[0], column, row.half[1]);
  } else {
    // Each permute reads the low bits of the entry; the blends pick the one
    // its registers hold (the masks are the same for every row of a block).
    const __m512 low = _mm512_permutex2var_ps(row.half[0], column, row.half[1]);
    const __mmask16 from32 = _mm512_cmpge_epi32_mask(column, _mm512_set1_epi32(32));
    if constexpr (Halves == 3) return _mm512_mask_blend_ps(from32, low, _mm512_permutexvar_ps(column, row.half[2]));
    const __m512 middle = _mm512_permutex2var_ps(row.half[2], column, row.half[3]);
    const __mmask16 from64 = _mm512_cmpge_epi32_mask(column, _mm512_set1_epi32(64));
    return _mm512_mask_blend_ps(from64, _mm512_mask_blend_ps(from32, low, middle),
                                _mm512_permutexvar_ps(column, row.half[4]));
  }
}

template <int Halves>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Row<Halves> loadRow(const float* from) {
  Row<Halves> row;
  for (int h = 0; h < Halves; ++h) row.half[h] = _mm512_loadu_ps(from + 16 * h);
  return row;
}

/// Where float f of 16 interleaved points x0 y0 z0 x1 ... z15 comes from: it
/// is coordinate f % 3 of point f / 3, and since 3 and 16 are coprime each
/// coordinate's 16 floats fall on 16 different lanes (f % 16). So one permute
/// of each plane puts its floats on their lanes, and two blends per register
/// pick the coordinate.
struct InterleaveIndex {
  std::int32_t lane[3][16];  ///< plane c's permute: the point whose coordinate c lands on lane l
};

constexpr InterleaveIndex makeInterleaveIndex() {
  InterleaveIndex t{};
  for (int point = 0; point < 16; ++point)
    for (int c = 0; c < 3; ++c) t.lane[c][(3 * point + c) % 16] = point;
  return t;
}

alignas(64) constexpr InterleaveIndex kInterleave = makeInterleaveIndex();

/// Register q's lanes that hold coordinate `coordinate`.
constexpr __mmask16 lanesOfCoordinate(int q, int coordinate) {
  unsigned mask = 0;
  for (int l = 0; l < 16; ++l)
    if ((16 * q + l) % 3 == coordinate) mask |= 1u << l;
  return static_cast<__mmask16>(mask);
}

/// 16 points as 48 floats x0 y0 z0 x1 ... z15, three registers: the layout
/// of 16 consecutive output rows.
struct Interleaved {
  __m512 r[3];
};

[[SQUASHPOSE_AVX512, gnu::always_inline]] inline Interleaved interleaved(const Planes& p) {
  __m512 c[3];
  for (int k = 0; k < 3; ++k) c[k] = _mm512_permutexvar_ps(_mm512_load_si512(kInterleave.lane[k]), p.c[k]);
  constexpr __mmask16 y0 = lanesOfCoordinate(0, 1), z0 = lanesOfCoordinate(0, 2), y1 = lanesOfCoordinate(1, 1),
                      z1 = lanesOfCoordinate(1, 2), y2 = lanesOfCoordinate(2, 1), z2 = lanesOfCoordinate(2, 2);
  return {{_mm512_mask_blend_ps(z0, _mm512_mask_blend_ps(y0, c[0], c[1]), c[2]),
           _mm512_mask_blend_ps(z1, _mm512_mask_blend_ps(y1, c[0], c[1]), c[2]),
           _mm512_mask_blend_ps(z2, _mm512_mask_blend_ps(y2, c[0], c[1]), c[2])}};
}

[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void interleave(const Planes& p, float* to) {
  const Interleaved v = interleaved(p);
  for (int q = 0; q < 3; ++q) _mm512_store_ps(to + 16 * q, v.r[q]);
}

/// Piece I of kCommonPieces: its mask, register and offset constants.
template <int I>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void storeCommonPiece(const std::int32_t* runVertex,
                                                                       const Interleaved& p, const Interleaved& n,
                                                                       std::uintptr_t posAt, std::uintptr_t nrmAt) {
  constexpr StorePiece piece = kCommonPieces.piece[I];
  const std::uintptr_t shift = sizeof(float) * storeShift(runVertex, piece);
  if constexpr (piece.mask == 0xffff) {
    _mm512_storeu_ps(reinterpret_cast<float*>(posAt + shift), p.r[piece.q]);
    _mm512_storeu_ps(reinterpret_cast<float*>(nrmAt + shift), n.r[piece.q]);
  } else {
    _mm512_mask_storeu_ps(reinterpret_cast<float*>(posAt + shift), piece.mask, p.r[piece.q]);
    _mm512_mask_storeu_ps(reinterpret_cast<float*>(nrmAt + shift), piece.mask, n.r[piece.q]);
  }
}

template <int Block, int... I>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void storeCommonPieces(const std::int32_t* runVertex,
                                                                        const Interleaved& p, const Interleaved& n,
                                                                        const OutView& rows,
                                                                        std::integer_sequence<int, I...>) {
  const auto posAt = reinterpret_cast<std::uintptr_t>(rows.pos), nrmAt = reinterpret_cast<std::uintptr_t>(rows.nrm);
  (storeCommonPiece<kCommonPieces.blockBegin[Block] + I>(runVertex, p, n, posAt, nrmAt), ...);
}

/// Block `block` of a grid with the common run pattern, its pieces as
/// constants: no piece to read, no mask to load, no branch.
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void storeCommonBlock(int block, const std::int32_t* runVertex,
                                                                       const Planes& p, const Planes& n,
                                                                       const OutView& rows) {
  const Interleaved ip = interleaved(p), in = interleaved(n);
  constexpr auto& b = kCommonPieces.blockBegin;
  switch (block) {
    case 0:
      storeCommonPieces<0>(runVertex, ip, in, rows, std::make_integer_sequence<int, b[1] - b[0]>{});
      break;
    case 1:
      storeCommonPieces<1>(runVertex, ip, in, rows, std::make_integer_sequence<int, b[2] - b[1]>{});
      break;
    case 2:
      storeCommonPieces<2>(runVertex, ip, in, rows, std::make_integer_sequence<int, b[3] - b[2]>{});
      break;
    default:
      storeCommonPieces<3>(runVertex, ip, in, rows, std::make_integer_sequence<int, b[4] - b[3]>{});
      break;
  }
}

/// A block of points sorted by output vertex, written as its pieces
/// (StorePiece: each run's floats within one register, one store of that
/// register at a shifted address, masked unless whole; rows 3 floats
/// apart). `runVertex`: the grid's runs' first vertices. Returns the next
/// block's first piece.
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline const StorePiece* storePieces(const std::int32_t* runVertex,
                                                                               const StorePiece* piece, const Planes& p,
                                                                               const Planes& n, OutView rows) {
  alignas(64) float pos[48], nrm[48];
  interleave(p, pos);
  interleave(n, nrm);
  // Addresses as integers: a store's first lane may lie before the output's first row.
  const auto posAt = reinterpret_cast<std::uintptr_t>(rows.pos), nrmAt = reinterpret_cast<std::uintptr_t>(rows.nrm);
  for (;; ++piece) {
    const int q = piece->q;
    const std::uintptr_t shift = sizeof(float) * storeShift(runVertex, *piece);
    // A whole register is a plain store: masked ones are slower (level 3 of
    // the reference workload 5% faster so on two cores).
    if (piece->mask == 0xffff) {
      _mm512_storeu_ps(reinterpret_cast<float*>(posAt + shift), _mm512_load_ps(pos + 16 * q));
      _mm512_storeu_ps(reinterpret_cast<float*>(nrmAt + shift), _mm512_load_ps(nrm + 16 * q));
    } else {
      _mm512_mask_storeu_ps(reinterpret_cast<float*>(posAt + shift), piece->mask, _mm512_load_ps(pos + 16 * q));
      _mm512_mask_storeu_ps(reinterpret_cast<float*>(nrmAt + shift), piece->mask, _mm512_load_ps(nrm + 16 * q));
    }
    if (piece->last) return piece + 1;
  }
}

// The limit kernel evaluates a grid's owned points in output order
// (Tables::gridOrderPoint), 16 at a time: lane l is grid point (u, v) of the
// list. The first pass makes each control row's value and u-derivative along
// the grid's u, a register a row; a permute gives each lane its u entry of
// those rows and its v weights (the same table along v), and the second pass
// sums them in the generic kernel's order.
// A function of its own for each k, as in the AVX2 kernel (inlined there
// into one switch, the large grids' kernels took registers from the small
// ones': 2.4% more instructions at level 3).
template <int K>
[[SQUASHPOSE_AVX512, gnu::noinline]] void gridLimitOrdered(const Tables& t, const GridPatch& g, const double* points,
                                                           const OutView& out) {
  constexpr int w = paddedRow(K), halves = w / 16;
  const float* bu = t.basis.planar[K][g.ufold].data();
  const float* bv = t.basis.planar[K][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  Row<halves> Q[3][4], dQ[3][4];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      const float p[4] = {P[4 * r][c], P[4 * r + 1][c], P[4 * r + 2][c], P[4 * r + 3][c]};
      Q[c][r] = firstPass<halves, w>(bu, p);
      dQ[c][r] = firstPass<halves, w>(bu + 4 * w, p);
    }
  Row<halves> B[4], D[4];  // the weights of control row r along v, value and derivative
  for (int r = 0; r < 4; ++r) {
    B[r] = loadRow<halves>(bv + r * w);
    D[r] = loadRow<halves>(bv + (4 + r) * w);
  }
  const __m512 o[3] = {_mm512_set1_ps(static_cast<float>(origin[0])), _mm512_set1_ps(static_cast<float>(origin[1])),
                       _mm512_set1_ps(static_cast<float>(origin[2]))};
  const std::int32_t* runVertex = t.gridRunVertex.data() + g.runs;
  const std::uint16_t* at = t.gridOrderPoint.data() + g.points;
  const bool rowsOf3 = out.posStride == 3 && out.nrmStride == 3;
  const bool common = K == kCommonDepth && rowsOf3 && g.pieces == t.commonPieces;
  const StorePiece* piece = t.storePieces.data() + g.pieces;
  for (int x0 = 0; x0 < g.ordered; x0 += 16) {
    const int valid = std::min(16, g.ordered - x0);
    const __mmask16 inside = static_cast<__mmask16>((1u << valid) - 1u);
    const __m512i uv = _mm512_cvtepu16_epi32(_mm256_maskz_loadu_epi16(inside, at + x0));
    const __m512i column = _mm512_and_si512(uv, _mm512_set1_epi32(0xff)), row = _mm512_srli_epi32(uv, 8);
    const __m512 b0 = gather(row, B[0]), b1 = gather(row, B[1]), b2 = gather(row, B[2]), b3 = gather(row, B[3]);
    const __m512 d0 = gather(row, D[0]), d1 = gather(row, D[1]), d2 = gather(row, D[2]), d3 = gather(row, D[3]);
    Planes p, pu, pv;
    for (int c = 0; c < 3; ++c) {
      const __m512 q0 = gather(column, Q[c][0]), q1 = gather(column, Q[c][1]), q2 = gather(column, Q[c][2]),
                   q3 = gather(column, Q[c][3]);
      const __m512 e0 = gather(column, dQ[c][0]), e1 = gather(column, dQ[c][1]), e2 = gather(column, dQ[c][2]),
                   e3 = gather(column, dQ[c][3]);
      p.c[c] = _mm512_add_ps(dot4(b0, q0, b1, q1, b2, q2, b3, q3), o[c]);
      pu.c[c] = dot4(b0, e0, b1, e1, b2, e2, b3, e3);
      pv.c[c] = dot4(d0, q0, d1, q1, d2, q2, d3, q3);
    }
    const Planes n = normalised(_mm512_sub_ps(_mm512_mul_ps(pu.c[1], pv.c[2]), _mm512_mul_ps(pu.c[2], pv.c[1])),
                                _mm512_sub_ps(_mm512_mul_ps(pu.c[2], pv.c[0]), _mm512_mul_ps(pu.c[0], pv.c[2])),
                                _mm512_sub_ps(_mm512_mul_ps(pu.c[0], pv.c[1]), _mm512_mul_ps(pu.c[1], pv.c[0])));
    if (common) {
      storeCommonBlock(x0 / 16, runVertex, p, n, out);
    } else if (rowsOf3) {
      piece = storePieces(runVertex, piece, p, n, out);
    } else {
      std::int32_t vertex[16];
      piece = blockVertices(runVertex, piece, vertex);
      storeLanes(vertex, inside, transpose(p), transpose(n), out, std::make_integer_sequence<int, 16>{});
    }
  }
}

/// Half h of a row of 16 H floats, moved by one point: lane l is the row's
/// point 16 h + l + 1 (zero past the row's end).
template <int H>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline __m512 shifted(const float* row, int h) {
  const float* from = row + 16 * h + 1;
  return h + 1 < H ? _mm512_loadu_ps(from) : _mm512_maskz_loadu_ps(0x7fff, from);
}

// The refined kernel: the extended grid of level-L points (2^K + 3 a side) in
// rows of registers (one up to k = 3, then two, three, five), the area
// vectors of its cells, and for each output row its points and the normalised
// sums of the four cells around each, in the generic kernel's order of
// operations.
template <int K>
[[SQUASHPOSE_AVX512, gnu::always_inline]] inline void gridRefinedWide(const Tables& t, const GridPatch& g,
                                                                      const double* points, const OutView& out,
                                                                      float* scratch) {
  constexpr int m = (1 << K) + 1, e = m + 2, ce = e - 1, w = paddedRefineRow(K), H = w / 16;
  const float* mu = t.basis.planarRefine[K][g.ufold].data();
  const float* mv = t.basis.refine[K][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  const RefinePlanes<K> planes(scratch);
  const auto E = planes.E;
  const auto C = planes.C;
  for (int c = 0; c < 3; ++c) {
    __m512 R[4][H];
    for (int r = 0; r < 4; ++r)
      for (int h = 0; h < H; ++h) {
        const float* u = mu + 16 * h;
        R[r][h] = dot4(_mm512_loadu_ps(u), _mm512_set1_ps(P[4 * r][c]), _mm512_loadu_ps(u + w),
                       _mm512_set1_ps(P[4 * r + 1][c]), _mm512_loadu_ps(u + 2 * w), _mm512_set1_ps(P[4 * r + 2][c]),
                       _mm512_loadu_ps(u + 3 * w), _mm512_set1_ps(P[4 * r + 3][c]));
      }
    for (int j = 0; j < e; ++j) {
      const float* b = mv + 4 * j;
      for (int h = 0; h < H; ++h)
        _mm512_store_ps(E[c][j] + 16 * h, dot4(_mm512_set1_ps(b[0]), R[0][h], _mm512_set1_ps(b[1]), R[1][h],
                                               _mm512_set1_ps(b[2]), R[2][h], _mm512_set1_ps(b[3]), R[3][h]));
    }
  }
  // Area vector of each level-L quad: cross of its diagonals c - a and d - b.
  for (int j = 0; j < ce; ++j)
    for (int h = 0; h < H; ++h) {
      __m512 d1[3], d2[3];
      for (int c = 0; c < 3; ++c) {
        d1[c] = _mm512_sub_ps(shifted<H>(E[c][j + 1], h), _mm512_load_ps(E[c][j] + 16 * h));
        d2[c] = _mm512_sub_ps(_mm512_load_ps(E[c][j + 1] + 16 * h), shifted<H>(E[c][j], h));
      }
      _mm512_store_ps(C[0][j] + 16 * h, _mm512_sub_ps(_mm512_mul_ps(d1[1], d2[2]), _mm512_mul_ps(d1[2], d2[1])));
      _mm512_store_ps(C[1][j] + 16 * h, _mm512_sub_ps(_mm512_mul_ps(d1[2], d2[0]), _mm512_mul_ps(d1[0], d2[2])));
      _mm512_store_ps(C[2][j] + 16 * h, _mm512_sub_ps(_mm512_mul_ps(d1[0], d2[1]), _mm512_mul_ps(d1[1], d2[0])));
    }
  const std::int32_t* owned = t.gridOwned.data() + g.owned;
  for (int j = 0; j < m; ++j)
    for (int h = 0; h < H; ++h) {
      __m512 p[3], s[3];
      for (int c = 0; c < 3; ++c) {
        p[c] = _mm512_add_ps(shifted<H>(E[c][j + 1], h), _mm512_set1_ps(static_cast<float>(origin[c])));
        // The four cells around point (i, j), summed ((C[j][i] + C[j][i+1]) + C[j+1][i]) + C[j+1][i+1].
        s[c] = _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(_mm512_load_ps(C[c][j] + 16 * h), shifted<H>(C[c][j], h)),
                                           _mm512_load_ps(C[c][j + 1] + 16 * h)),
                             shifted<H>(C[c][j + 1], h));
      }
      const Transposed pt = transpose(p[0], p[1], p[2]);
      const Transposed nt = transpose(normalised(s[0], s[1], s[2]));
      const int inRow = std::min(16, m - 16 * h);
      storeLanes(owned + j * m + 16 * h, static_cast<__mmask16>((1u << inRow) - 1u), pt, nt, out,
                 std::make_integer_sequence<int, 16>{});
    }
}

}  // namespace

[[SQUASHPOSE_AVX512]] void refinedGridAvx512(const Tables& t, const GridPatch& g, const double* points,
                                             const OutView& out, float* scratch) {
  static_assert(kMaxGridDepth == 6);
  switch (g.k) {
    case 0:
      gridRefinedWide<0>(t, g, points, out, scratch);
      break;
    case 1:
      gridRefinedWide<1>(t, g, points, out, scratch);
      break;
    case 2:
      gridRefinedWide<2>(t, g, points, out, scratch);
      break;
    case 3:
      gridRefinedWide<3>(t, g, points, out, scratch);
      break;
    case 4:
      gridRefinedWide<4>(t, g, points, out, scratch);
      break;
    case 5:
      gridRefinedWide<5>(t, g, points, out, scratch);
      break;
    default:
      gridRefinedWide<6>(t, g, points, out, scratch);
      break;
  }
}

[[SQUASHPOSE_AVX512]] void limitGridAvx512(const Tables& t, const GridPatch& g, const double* points,
                                           const OutView& out) {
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

}  // namespace squashpose::subdiv::detail

#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
