// The grid kernels of Refiner::evaluate() (refiner_tables.h, step 2): every
// regular B-spline patch's output vertices from two passes of a table shared
// by all patches of its depth and boundary (refiner_basis.cpp), float, no
// allocation. The generic kernels here are the baseline x86-64 build; the
// AVX2 and AVX-512 builds have their own (refiner_grids_avx2.cpp,
// refiner_grids_avx512.cpp), and the CPU chooses (gridKernel).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstring>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

constexpr int kMaxExt = (1 << kMaxGridDepth) + 3;

}  // namespace

std::size_t gridScratchFloats() {
  // The generic refined kernel's R: 3 x 4 x kMaxExt, E: 3 x kMaxExt^2, cell
  // area vectors: 3 x (kMaxExt-1)^2; the wide ones' planes, padded rows.
  const auto generic =
      static_cast<std::size_t>(3 * 4 * kMaxExt + 3 * kMaxExt * kMaxExt + 3 * (kMaxExt - 1) * (kMaxExt - 1));
  return std::max(generic, RefinePlanes<kMaxGridDepth>::kFloats);
}

namespace {

inline float masked(float v, std::uint32_t keep) {
  return std::bit_cast<float>(std::bit_cast<std::uint32_t>(v) & keep);
}

constexpr int kBlock = 128;  // limit grid points per block of whole rows

// The grid's points one block of whole rows at a time, as flat loops over the
// block's points (they vectorise; loops over one row of 2^k+1 points barely do).
// K is the grid's k, a constant so that the loops' lengths are.
template <int K>
[[gnu::always_inline]] inline void gridLimit(const Tables& t, const GridPatch& g, const double* points,
                                             const OutView& out) {
  constexpr int n = 1 << K, m = n + 1, all = m * m, w = paddedRow(K);
  const float* bu = t.basis.planar[K][g.ufold].data();
  const float* du = bu + 4 * w;
  const float* spread = t.basis.spread[K][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  // Basis weights sum to one, so offsets in, offsets out.
  const float o[3] = {static_cast<float>(origin[0]), static_cast<float>(origin[1]), static_cast<float>(origin[2])};
  // First pass along u for each of the 4 control rows: value Q and
  // u-derivative dQ, in planes per coordinate, padded to whole vectors.
  float Q[3][4][w], dQ[3][4][w];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      const float p0 = P[4 * r][c], p1 = P[4 * r + 1][c], p2 = P[4 * r + 2][c], p3 = P[4 * r + 3][c];
      float* q = Q[c][r];
      float* dq = dQ[c][r];
      for (int i = 0; i < w; ++i) {
        q[i] = bu[i] * p0 + bu[w + i] * p1 + bu[2 * w + i] * p2 + bu[3 * w + i] * p3;
        dq[i] = du[i] * p0 + du[w + i] * p1 + du[2 * w + i] * p2 + du[3 * w + i] * p3;
      }
    }
  const std::int32_t* owned = t.gridOwned.data() + g.owned;
  constexpr int rowsPerBlock = std::max(1, kBlock / m);
  // Each row copy writes w >= m floats, the next one overwrites the tail.
  float Qb[3][4][kBlock + w], dQb[3][4][kBlock + w];
  float p[3][kBlock], pu[3][kBlock], pv[3][kBlock], nrm[3][kBlock];
  for (int j0 = 0; j0 < m; j0 += rowsPerBlock) {
    const int count = std::min(rowsPerBlock, m - j0) * m, first = j0 * m;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 4; ++r)
        for (int at = 0; at < count; at += m) {
          std::memcpy(&Qb[c][r][at], Q[c][r], sizeof(float) * w);
          std::memcpy(&dQb[c][r][at], dQ[c][r], sizeof(float) * w);
        }
    const float* b0 = spread + first;
    const float *b1 = b0 + all, *b2 = b1 + all, *b3 = b2 + all;
    const float *d0 = b3 + all, *d1 = d0 + all, *d2 = d1 + all, *d3 = d2 + all;
    for (int c = 0; c < 3; ++c) {
      const float *q0 = Qb[c][0], *q1 = Qb[c][1], *q2 = Qb[c][2], *q3 = Qb[c][3];
      const float *e0 = dQb[c][0], *e1 = dQb[c][1], *e2 = dQb[c][2], *e3 = dQb[c][3];
      const float oc = o[c];
      for (int x = 0; x < count; ++x) {
        p[c][x] = (b0[x] * q0[x] + b1[x] * q1[x] + b2[x] * q2[x] + b3[x] * q3[x]) + oc;
        pu[c][x] = b0[x] * e0[x] + b1[x] * e1[x] + b2[x] * e2[x] + b3[x] * e3[x];
        pv[c][x] = d0[x] * q0[x] + d1[x] * q1[x] + d2[x] * q2[x] + d3[x] * q3[x];
      }
    }
    // normaliseInto's arithmetic, computed for every point and then masked to
    // zero where the length is zero or not finite, so that the loop has no
    // branch and vectorises (float compares and selects do not: they may trap).
    for (int x = 0; x < count; ++x) {
      const float nx = pu[1][x] * pv[2][x] - pu[2][x] * pv[1][x];
      const float ny = pu[2][x] * pv[0][x] - pu[0][x] * pv[2][x];
      const float nz = pu[0][x] * pv[1][x] - pu[1][x] * pv[0][x];
      const float len2 = nx * nx + ny * ny + nz * nz;
      const float inv = 1.0f / std::sqrt(len2);
      // Positive finite floats are the bit patterns 1..0x7f7fffff.
      const std::uint32_t keep = 0u - static_cast<std::uint32_t>(std::bit_cast<std::uint32_t>(len2) - 1u < 0x7f7fffffu);
      nrm[0][x] = masked(nx * inv, keep);
      nrm[1][x] = masked(ny * inv, keep);
      nrm[2][x] = masked(nz * inv, keep);
    }
    const std::int32_t* own = owned + first;
    for (int x = 0; x < count; ++x) {
      const std::ptrdiff_t v = own[x];
      if (v < 0) continue;
      float* dp = out.pos + v * out.posStride;
      dp[0] = p[0][x];
      dp[1] = p[1][x];
      dp[2] = p[2][x];
      float* dn = out.nrm + v * out.nrmStride;
      dn[0] = nrm[0][x];
      dn[1] = nrm[1][x];
      dn[2] = nrm[2][x];
    }
  }
}

template <int K>
[[gnu::always_inline]] inline void gridRefined(const Tables& t, const GridPatch& g, const double* points,
                                               const OutView& out, float* scratch) {
  constexpr int n = 1 << K, m = n + 1, e = n + 3, ce = e - 1;
  const float* mu = t.basis.refine[g.k][g.ufold].data();
  const float* mv = t.basis.refine[g.k][g.vfold].data();
  // Planes per coordinate (x, y, z) so the loops over a row are contiguous and
  // vectorise: R[c][r][i] rows refined along u, E[c][j][i] the extended grid of
  // level-L points, C[c][j][i] the area vectors of its cells.
  float* R = scratch;                    // 3 x 4 x e
  float* E = R + 3 * 4 * kMaxExt;        // 3 x e x e
  float* C = E + 3 * kMaxExt * kMaxExt;  // 3 x ce x ce
  const int rs = 4 * e, es = e * e, cs = ce * ce;
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  const float ox = static_cast<float>(origin[0]), oy = static_cast<float>(origin[1]),
              oz = static_cast<float>(origin[2]);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      const float p0 = P[4 * r][c], p1 = P[4 * r + 1][c], p2 = P[4 * r + 2][c], p3 = P[4 * r + 3][c];
      float* d = R + c * rs + r * e;
      for (int i = 0; i < e; ++i) d[i] = mu[4 * i] * p0 + mu[4 * i + 1] * p1 + mu[4 * i + 2] * p2 + mu[4 * i + 3] * p3;
    }
  for (int c = 0; c < 3; ++c) {
    const float* r0 = R + c * rs;
    const float* r1 = r0 + e;
    const float* r2 = r1 + e;
    const float* r3 = r2 + e;
    for (int j = 0; j < e; ++j) {
      const float b0 = mv[4 * j], b1 = mv[4 * j + 1], b2 = mv[4 * j + 2], b3 = mv[4 * j + 3];
      float* d = E + c * es + j * e;
      for (int i = 0; i < e; ++i) d[i] = b0 * r0[i] + b1 * r1[i] + b2 * r2[i] + b3 * r3[i];
    }
  }
  // Area vector of each level-L quad (a, b, c, d counter-clockwise from (i, j)):
  // cross of its diagonals c - a and d - b.
  const float* ex = E;
  const float* ey = E + es;
  const float* ez = E + 2 * es;
  for (int j = 0; j < ce; ++j) {
    float* cx = C + j * ce;
    float* cy = cx + cs;
    float* cz = cy + cs;
    const int r0 = j * e, r1 = (j + 1) * e;
    for (int i = 0; i < ce; ++i) {
      const float d1x = ex[r1 + i + 1] - ex[r0 + i], d1y = ey[r1 + i + 1] - ey[r0 + i],
                  d1z = ez[r1 + i + 1] - ez[r0 + i];
      const float d2x = ex[r1 + i] - ex[r0 + i + 1], d2y = ey[r1 + i] - ey[r0 + i + 1],
                  d2z = ez[r1 + i] - ez[r0 + i + 1];
      cx[i] = d1y * d2z - d1z * d2y;
      cy[i] = d1z * d2x - d1x * d2z;
      cz[i] = d1x * d2y - d1y * d2x;
    }
  }
  const std::int32_t* owned = t.gridOwned.data() + g.owned;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      const int o = owned[j * m + i];
      if (o < 0) continue;
      const int pe = (j + 1) * e + (i + 1);
      float* dp = out.pos + o * out.posStride;
      dp[0] = ex[pe] + ox;
      dp[1] = ey[pe] + oy;
      dp[2] = ez[pe] + oz;
      // The four cells around ext vertex (i+1, j+1) have lower corners (i..i+1, j..j+1).
      const int c00 = j * ce + i, c01 = c00 + ce;
      float sum[3];
      for (int c = 0; c < 3; ++c) {
        const float* cc = C + c * cs;
        sum[c] = cc[c00] + cc[c00 + 1] + cc[c01] + cc[c01 + 1];
      }
      normaliseInto(sum[0], sum[1], sum[2], out.nrm + o * out.nrmStride);
    }
  }
}

// A grid's kernel with its k as a constant.
[[gnu::always_inline]] inline void limitGrid(const Tables& t, const GridPatch& g, const double* points,
                                             const OutView& out) {
  static_assert(kMaxGridDepth == 6);
  switch (g.k) {
    case 0:
      gridLimit<0>(t, g, points, out);
      break;
    case 1:
      gridLimit<1>(t, g, points, out);
      break;
    case 2:
      gridLimit<2>(t, g, points, out);
      break;
    case 3:
      gridLimit<3>(t, g, points, out);
      break;
    case 4:
      gridLimit<4>(t, g, points, out);
      break;
    case 5:
      gridLimit<5>(t, g, points, out);
      break;
    default:
      gridLimit<6>(t, g, points, out);
      break;
  }
}

[[gnu::always_inline]] inline void refinedGrid(const Tables& t, const GridPatch& g, const double* points,
                                               const OutView& out, float* scratch) {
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

// The output rows of a sample of grid g's points, prefetched for writing
// while the grid before it is computed (Tables::prefetchOutput).
[[gnu::always_inline]] inline void prefetchGridOutput(const Tables& t, int g, const OutView& out) {
  const GridPatch& grid = t.grids[g];
  const int m = (1 << grid.k) + 1;
  const std::int32_t* owned = t.gridOwned.data() + grid.owned;
  for (int x = 0; x < m * m; x += kPrefetchStride) {
    const std::ptrdiff_t v = owned[x];
    if (v < 0) continue;
    __builtin_prefetch(out.pos + v * out.posStride, 1);
    __builtin_prefetch(out.nrm + v * out.nrmStride, 1);
  }
}

// The generic kernels, as the baseline x86-64 build runs them; the AVX2 and
// AVX-512 builds have kernels of their own for every grid (gridsWithOwnKernels
// below), none with fused multiply-add, so that all round alike.
// gridKernel() chooses at run time.
void gridsBaseline(const Tables& t, Range r, const double* points, const OutView& out, float* scratch) {
  for (int g = r.begin; g < r.end; ++g) {
    if (t.prefetchOutput && g + 1 < r.end) prefetchGridOutput(t, g + 1, out);
    if (t.limit)
      limitGrid(t, t.grids[g], points, out);
    else
      refinedGrid(t, t.grids[g], points, out, scratch);
  }
}

// The same for a limit grid, whose points the AVX2 and AVX-512 kernels take
// in output order: the first two cache lines of each run of consecutive rows
// (6.4 rows of 12 bytes a run on average at level 3).
[[gnu::always_inline]] inline void prefetchOrderedOutput(const Tables& t, int g, const OutView& out) {
  const GridPatch& grid = t.grids[g];
  const std::int32_t* runVertex = t.gridRunVertex.data() + grid.runs;
  for (int r = 0; r < grid.runCount; ++r) {
    const std::ptrdiff_t v = runVertex[r];
    for (const std::ptrdiff_t line : {0, 16}) {
      __builtin_prefetch(out.pos + v * out.posStride + line, 1);
      __builtin_prefetch(out.nrm + v * out.nrmStride + line, 1);
    }
  }
}

using OwnLimitKernel = void (*)(const Tables&, const GridPatch&, const double*, const OutView&);
using OwnRefinedKernel = void (*)(const Tables&, const GridPatch&, const double*, const OutView&, float*);

// The grid loop of a build with kernels of its own (AVX2 and AVX-512).
template <OwnLimitKernel OwnLimit, OwnRefinedKernel OwnRefined>
[[gnu::always_inline]] inline void gridsWithOwnKernels(const Tables& t, Range r, const double* points,
                                                       const OutView& out, float* scratch) {
  for (int g = r.begin; g < r.end; ++g) {
    if (t.prefetchOutput && g + 1 < r.end) {
      if (t.grids[g + 1].ordered > 0)
        prefetchOrderedOutput(t, g + 1, out);
      else
        prefetchGridOutput(t, g + 1, out);
    }
    const GridPatch& grid = t.grids[g];
    if (t.limit)
      OwnLimit(t, grid, points, out);
    else
      OwnRefined(t, grid, points, out, scratch);
  }
}

[[gnu::target("avx512f,avx512vl,avx512bw,avx512dq")]] void gridsAvx512(const Tables& t, Range r, const double* points,
                                                                       const OutView& out, float* scratch) {
  gridsWithOwnKernels<limitGridAvx512, refinedGridAvx512>(t, r, points, out, scratch);
}

[[gnu::target("avx2")]] void gridsAvx2(const Tables& t, Range r, const double* points, const OutView& out,
                                       float* scratch) {
  gridsWithOwnKernels<limitGridAvx2, refinedGridAvx2>(t, r, points, out, scratch);
}

}  // namespace

void runGrids(const Tables& t, Range r, const double* points, const OutView& out, float* scratch) {
  switch (gridKernel()) {
    case GridKernel::Avx512:
      gridsAvx512(t, r, points, out, scratch);
      break;
    case GridKernel::Avx2:
      gridsAvx2(t, r, points, out, scratch);
      break;
    case GridKernel::Baseline:
      gridsBaseline(t, r, points, out, scratch);
      break;
  }
}

}  // namespace squashpose::subdiv::detail
