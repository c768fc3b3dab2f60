// Per-frame kernels of Refiner::evaluate(). Float, contiguous, no allocation.
#include <cmath>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

// Phantom points outside a boundary edge are linear extrapolations
// (P0 = 2 P1 - P2), so folding them into the weights keeps everything separable.
void fold(double w[4], int f) {
  if (f & 1) {
    w[1] += 2.0 * w[0];
    w[2] -= w[0];
    w[0] = 0.0;
  }
  if (f & 2) {
    w[2] += 2.0 * w[3];
    w[1] -= w[3];
    w[3] = 0.0;
  }
}

void push(std::vector<float>& dst, double w[4], int f) {
  fold(w, f);
  for (int a = 0; a < 4; ++a) dst.push_back(static_cast<float>(w[a]));
}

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

constexpr int kMaxN = 1 << kMaxGridDepth;
constexpr int kMaxExt = kMaxN + 3;

}  // namespace

void Basis1D::build() {
  for (int k = 0; k <= kMaxGridDepth; ++k) {
    const int n = 1 << k;
    // 1D B-spline subdivision of control points at positions -1,0,1,2 (level-d
    // spacing): each step keeps the span whose points depend on these four only.
    // After k steps that span is positions -1..n+1 in level-L spacing.
    std::vector<std::array<double, 4>> pts(4);
    for (int i = 0; i < 4; ++i) pts[i] = {i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0, i == 3 ? 1.0 : 0.0};
    for (int s = 0; s < k; ++s) {
      std::vector<std::array<double, 4>> next;
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (i > 0) {  // vertex point at old point i: (1,6,1)/8
          std::array<double, 4> v{};
          for (int a = 0; a < 4; ++a) v[a] = (pts[i - 1][a] + 6.0 * pts[i][a] + pts[i + 1][a]) / 8.0;
          next.push_back(v);
        }
        std::array<double, 4> e{};  // edge point between i and i+1
        for (int a = 0; a < 4; ++a) e[a] = 0.5 * (pts[i][a] + pts[i + 1][a]);
        next.push_back(e);
      }
      pts = std::move(next);
    }
    for (int f = 0; f < 4; ++f) {
      auto& val = value[k][f];
      auto& der = deriv[k][f];
      auto& ref = refine[k][f];
      val.clear();
      der.clear();
      ref.clear();
      for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n, t2 = t * t, t3 = t2 * t, s = 1.0 - t;
        double w[4] = {s * s * s / 6.0, (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0, (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0,
                       t3 / 6.0};
        double d[4] = {-0.5 * s * s, 1.5 * t2 - 2.0 * t, -1.5 * t2 + t + 0.5, 0.5 * t2};
        push(val, w, f);
        push(der, d, f);
      }
      for (std::size_t i = 0; i < pts.size(); ++i) {
        double w[4] = {pts[i][0], pts[i][1], pts[i][2], pts[i][3]};
        push(ref, w, f);
      }
    }
  }
}

std::size_t gridScratchFloats() {
  // R: 3 x 4 x kMaxExt, E: 3 x kMaxExt^2, cell area vectors: 3 x (kMaxExt-1)^2
  return static_cast<std::size_t>(3 * 4 * kMaxExt + 3 * kMaxExt * kMaxExt + 3 * (kMaxExt - 1) * (kMaxExt - 1));
}

void copyCage(const Tables&, const double* cage, std::ptrdiff_t stride, Range r, double* points) {
  for (int i = r.begin; i < r.end; ++i) {
    const double* s = cage + i * stride;
    double* d = points + 3 * i;
    d[0] = s[0];
    d[1] = s[1];
    d[2] = s[2];
  }
}

void runControlStencils(const Tables& t, double* points) {
  const int rows = static_cast<int>(t.cpDst.size());
  const int* off = t.cpOffsets.data();
  const int* idx = t.cpIndices.data();
  const double* w = t.cpWeights.data();
  for (int row = 0; row < rows; ++row) {
    double x = 0.0, y = 0.0, z = 0.0;
    for (int e = off[row]; e < off[row + 1]; ++e) {
      const double* p = points + 3 * idx[e];
      x += w[e] * p[0];
      y += w[e] * p[1];
      z += w[e] * p[2];
    }
    double* d = points + 3 * t.cpDst[row];
    d[0] = x;
    d[1] = y;
    d[2] = z;
  }
}

void runRows(const Tables& t, double* points, const OutView& out) {
  const int rows = static_cast<int>(t.rowDst.size());
  const int* off = t.rowOffsets.data();
  const int* src = t.rowSrc.data();
  const double* w = t.rowWeights.data();
  for (int row = 0; row < rows; ++row) {
    double x = 0.0, y = 0.0, z = 0.0;
    for (int e = off[row]; e < off[row + 1]; ++e) {
      const int s = src[e];
      if (s >= 0) {
        const double* p = points + 3 * s;
        x += w[e] * p[0];
        y += w[e] * p[1];
        z += w[e] * p[2];
      } else {
        const float* p = out.pos + (-1 - s) * out.posStride;
        x += w[e] * p[0];
        y += w[e] * p[1];
        z += w[e] * p[2];
      }
    }
    const int dst = t.rowDst[row];
    if (dst >= 0) {
      double* d = points + 3 * dst;
      d[0] = x;
      d[1] = y;
      d[2] = z;
    } else {
      float* d = out.pos + (-1 - dst) * out.posStride;
      d[0] = static_cast<float>(x);
      d[1] = static_cast<float>(y);
      d[2] = static_cast<float>(z);
    }
  }
}

namespace {

// The 16 control points as float offsets from the first, which they are close to.
inline void loadRelative(const GridPatch& g, const double* points, float P[16][3], double origin[3]) {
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

void gridLimit(const Tables& t, const GridPatch& g, const double* points, const OutView& out) {
  const int n = 1 << g.k, m = n + 1;
  const float* bu = t.basis.value[g.k][g.ufold].data();
  const float* du = t.basis.deriv[g.k][g.ufold].data();
  const float* bv = t.basis.value[g.k][g.vfold].data();
  const float* dv = t.basis.deriv[g.k][g.vfold].data();
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  // Basis weights sum to one, so offsets in, offsets out.
  const float ox = static_cast<float>(origin[0]), oy = static_cast<float>(origin[1]), oz = static_cast<float>(origin[2]);
  // First pass along u for each of the 4 control rows: value Q and u-derivative
  // dQ, in planes per coordinate so the loops over i are contiguous.
  float Q[3][4][kMaxN + 1], dQ[3][4][kMaxN + 1];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r) {
      const float p0 = P[4 * r][c], p1 = P[4 * r + 1][c], p2 = P[4 * r + 2][c], p3 = P[4 * r + 3][c];
      float* q = Q[c][r];
      float* dq = dQ[c][r];
      for (int i = 0; i < m; ++i) {
        q[i] = bu[4 * i] * p0 + bu[4 * i + 1] * p1 + bu[4 * i + 2] * p2 + bu[4 * i + 3] * p3;
        dq[i] = du[4 * i] * p0 + du[4 * i + 1] * p1 + du[4 * i + 2] * p2 + du[4 * i + 3] * p3;
      }
    }
  const int* owned = t.gridOwned.data() + g.owned;
  float p[3][kMaxN + 1], pu[3][kMaxN + 1], pv[3][kMaxN + 1];
  for (int j = 0; j < m; ++j) {
    const float b0 = bv[4 * j], b1 = bv[4 * j + 1], b2 = bv[4 * j + 2], b3 = bv[4 * j + 3];
    const float d0 = dv[4 * j], d1 = dv[4 * j + 1], d2 = dv[4 * j + 2], d3 = dv[4 * j + 3];
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < m; ++i) {
        p[c][i] = b0 * Q[c][0][i] + b1 * Q[c][1][i] + b2 * Q[c][2][i] + b3 * Q[c][3][i];
        pu[c][i] = b0 * dQ[c][0][i] + b1 * dQ[c][1][i] + b2 * dQ[c][2][i] + b3 * dQ[c][3][i];
        pv[c][i] = d0 * Q[c][0][i] + d1 * Q[c][1][i] + d2 * Q[c][2][i] + d3 * Q[c][3][i];
      }
    for (int i = 0; i < m; ++i) {
      const int o = owned[j * m + i];
      if (o < 0) continue;
      float* dp = out.pos + o * out.posStride;
      dp[0] = p[0][i] + ox;
      dp[1] = p[1][i] + oy;
      dp[2] = p[2][i] + oz;
      normaliseInto(pu[1][i] * pv[2][i] - pu[2][i] * pv[1][i], pu[2][i] * pv[0][i] - pu[0][i] * pv[2][i],
                    pu[0][i] * pv[1][i] - pu[1][i] * pv[0][i], out.nrm + o * out.nrmStride);
    }
  }
}

void gridRefined(const Tables& t, const GridPatch& g, const double* points, const OutView& out, float* scratch) {
  const int n = 1 << g.k, m = n + 1, e = n + 3, ce = e - 1;
  const float* mu = t.basis.refine[g.k][g.ufold].data();
  const float* mv = t.basis.refine[g.k][g.vfold].data();
  // Planes per coordinate (x, y, z) so the loops over a row are contiguous and
  // vectorise: R[c][r][i] rows refined along u, E[c][j][i] the extended grid of
  // level-L points, C[c][j][i] the area vectors of its cells.
  float* R = scratch;                          // 3 x 4 x e
  float* E = R + 3 * 4 * kMaxExt;              // 3 x e x e
  float* C = E + 3 * kMaxExt * kMaxExt;        // 3 x ce x ce
  const int rs = 4 * e, es = e * e, cs = ce * ce;
  float P[16][3];
  double origin[3];
  loadRelative(g, points, P, origin);
  const float ox = static_cast<float>(origin[0]), oy = static_cast<float>(origin[1]), oz = static_cast<float>(origin[2]);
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
      const float d1x = ex[r1 + i + 1] - ex[r0 + i], d1y = ey[r1 + i + 1] - ey[r0 + i], d1z = ez[r1 + i + 1] - ez[r0 + i];
      const float d2x = ex[r1 + i] - ex[r0 + i + 1], d2y = ey[r1 + i] - ey[r0 + i + 1], d2z = ez[r1 + i] - ez[r0 + i + 1];
      cx[i] = d1y * d2z - d1z * d2y;
      cy[i] = d1z * d2x - d1x * d2z;
      cz[i] = d1x * d2y - d1y * d2x;
    }
  }
  const int* owned = t.gridOwned.data() + g.owned;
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

}  // namespace

void runGrids(const Tables& t, Range r, const double* points, const OutView& out, float* scratch) {
  if (t.limit) {
    for (int g = r.begin; g < r.end; ++g) gridLimit(t, t.grids[g], points, out);
  } else {
    for (int g = r.begin; g < r.end; ++g) gridRefined(t, t.grids[g], points, out, scratch);
  }
}

void runGeneric(const Tables& t, Range r, const double* points, const OutView& out) {
  const int* off = t.genOffsets.data();
  const int* idx = t.genIndices.data();
  const double* w = t.genWeights.data();
  for (int g = r.begin; g < r.end; ++g) {
    double p[3] = {0, 0, 0}, pu[3] = {0, 0, 0}, pv[3] = {0, 0, 0};
    for (int e = off[g]; e < off[g + 1]; ++e) {
      const double* x = points + 3 * idx[e];
      const double* we = w + 3 * e;
      for (int c = 0; c < 3; ++c) {
        p[c] += we[0] * x[c];
        pu[c] += we[1] * x[c];
        pv[c] += we[2] * x[c];
      }
    }
    const int o = t.genOut[g];
    float* dp = out.pos + o * out.posStride;
    dp[0] = static_cast<float>(p[0]);
    dp[1] = static_cast<float>(p[1]);
    dp[2] = static_cast<float>(p[2]);
    const double nx = pu[1] * pv[2] - pu[2] * pv[1], ny = pu[2] * pv[0] - pu[0] * pv[2],
                 nz = pu[0] * pv[1] - pu[1] * pv[0];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    float* dn = out.nrm + o * out.nrmStride;
    if (len > 0.0 && std::isfinite(len)) {
      dn[0] = static_cast<float>(nx / len);
      dn[1] = static_cast<float>(ny / len);
      dn[2] = static_cast<float>(nz / len);
    } else {
      dn[0] = dn[1] = dn[2] = 0.0f;
    }
  }
}

void runFaceNormals(const Tables& t, Range r, const OutView& out) {
  const int fpn = t.facesPerNormal;
  for (int k = r.begin; k < r.end; ++k) {
    float s[3] = {0, 0, 0};
    for (int f = t.nrmOffsets[k]; f < t.nrmOffsets[k + 1]; ++f) {
      const int* fv = t.nrmFaces.data() + f * fpn;
      const float* p0 = out.pos + fv[0] * out.posStride;
      const float* p1 = out.pos + fv[1] * out.posStride;
      const float* p2 = out.pos + fv[2] * out.posStride;
      float a[3], b[3];
      if (fpn == 4) {
        const float* p3 = out.pos + fv[3] * out.posStride;
        for (int c = 0; c < 3; ++c) {
          a[c] = p2[c] - p0[c];
          b[c] = p3[c] - p1[c];
        }
      } else {
        for (int c = 0; c < 3; ++c) {
          a[c] = p1[c] - p0[c];
          b[c] = p2[c] - p0[c];
        }
      }
      s[0] += a[1] * b[2] - a[2] * b[1];
      s[1] += a[2] * b[0] - a[0] * b[2];
      s[2] += a[0] * b[1] - a[1] * b[0];
    }
    normaliseInto(s[0], s[1], s[2], out.nrm + t.nrmOut[k] * out.nrmStride);
  }
}

void runZeroNormals(const Tables& t, const OutView& out) {
  for (int v : t.zeroNormal) {
    float* d = out.nrm + v * out.nrmStride;
    d[0] = d[1] = d[2] = 0.0f;
  }
}

std::size_t Tables::bytes() const {
  auto vb = [](const auto& v) { return v.size() * sizeof(v[0]); };
  std::size_t b = vb(cpDst) + vb(cpOffsets) + vb(cpIndices) + vb(cpWeights) + vb(grids) + vb(gridOwned) + vb(genOut) +
                  vb(genOffsets) + vb(genIndices) + vb(genWeights) + vb(rowDst) + vb(rowOffsets) + vb(rowSrc) +
                  vb(rowWeights) + vb(nrmOut) + vb(nrmOffsets) + vb(nrmFaces) + vb(zeroNormal);
  for (const auto& byK : basis.value)
    for (const auto& v : byK) b += vb(v);
  for (const auto& byK : basis.deriv)
    for (const auto& v : byK) b += vb(v);
  for (const auto& byK : basis.refine)
    for (const auto& v : byK) b += vb(v);
  return b;
}

}  // namespace squashpose::subdiv::detail
