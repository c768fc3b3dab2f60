#pragma once
// 8 points' output rows written one at a time with AVX2, for the AVX2
// refined kernel, whose points are in grid order: the points transposed in
// registers and each row written with an 8-byte and a 4-byte store. Data
// movement only, so the bytes are those of the scalar loop it replaces.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

struct Transposed8 {
  __m256 r[4];  ///< register k, 128-bit lane h: point 4h + k as (x, y, z, z)
};

[[gnu::target("avx2"), gnu::always_inline]] inline Transposed8 transpose8(__m256 x, __m256 y, __m256 z) {
  const __m256 xyLo = _mm256_unpacklo_ps(x, y), xyHi = _mm256_unpackhi_ps(x, y);
  const __m256 zLo = _mm256_unpacklo_ps(z, z), zHi = _mm256_unpackhi_ps(z, z);
  return {{_mm256_shuffle_ps(xyLo, zLo, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(xyLo, zLo, _MM_SHUFFLE(3, 2, 3, 2)),
           _mm256_shuffle_ps(xyHi, zHi, _MM_SHUFFLE(1, 0, 1, 0)),
           _mm256_shuffle_ps(xyHi, zHi, _MM_SHUFFLE(3, 2, 3, 2))}};
}

template <int Lane>
[[gnu::target("avx2"), gnu::always_inline]] inline void storeRow(float* dst, const Transposed8& t) {
  const __m128 v = Lane < 4 ? _mm256_castps256_ps128(t.r[Lane % 4]) : _mm256_extractf128_ps(t.r[Lane % 4], 1);
  _mm_storel_pi(reinterpret_cast<__m64*>(dst), v);
  _mm_store_ss(dst + 2, _mm_movehl_ps(v, v));
}

/// Lane `Lane`'s position and normal into output row own[Lane], if it is
/// one of the `valid` lanes and owns a row (not -1).
template <int Lane>
[[gnu::target("avx2"), gnu::always_inline]] inline void storeLane8(const std::int32_t* own, int valid,
                                                                   const Transposed8& p, const Transposed8& n,
                                                                   OutView rows) {
  if (Lane >= valid) return;
  const std::ptrdiff_t v = own[Lane];
  if (v < 0) return;
  storeRow<Lane>(rows.pos + v * rows.posStride, p);
  storeRow<Lane>(rows.nrm + v * rows.nrmStride, n);
}

}  // namespace squashpose::subdiv::detail
