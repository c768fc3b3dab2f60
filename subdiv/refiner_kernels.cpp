// Per-frame kernels of Refiner::evaluate() other than the grids'
// (refiner_grids.cpp): control points, stencil rows, generic limit points and
// face normals. Contiguous, no allocation.
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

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

namespace {

template <class Vector>
std::size_t bytesOf(const Vector& v) {
  return v.size() * sizeof(v[0]);
}

// The basis tables by name, for counting which of them a frame reads.
enum BasisTable { kRefine, kPlanar, kPlanarRefine, kSpread, kBasisTables };
using BasisByK = std::array<std::array<std::vector<float>, 4>, kMaxGridDepth + 1>;  // [k][fold]
std::array<const BasisByK*, kBasisTables> basisTables(const Basis1D& b) {
  return {&b.refine, &b.planar, &b.planarRefine, &b.spread};
}

}  // namespace

std::size_t Tables::bytes() const {
  std::size_t b = bytesOf(cpDst) + bytesOf(cpOffsets) + bytesOf(cpIndices) + bytesOf(cpWeights) + bytesOf(grids) +
                  bytesOf(gridOwned) + bytesOf(genOut) + bytesOf(genOffsets) + bytesOf(genIndices) +
                  bytesOf(genWeights) + bytesOf(rowDst) + bytesOf(rowOffsets) + bytesOf(rowSrc) + bytesOf(rowWeights) +
                  bytesOf(nrmOut) + bytesOf(nrmOffsets) + bytesOf(nrmFaces) + bytesOf(zeroNormal);
  b += bytesOf(gridRunVertex) + bytesOf(gridOrderPoint) + bytesOf(storePieces);
  for (const BasisByK* table : basisTables(basis))
    for (const auto& byK : *table)
      for (const auto& v : byK) b += bytesOf(v);
  return b;
}

std::size_t Tables::frameBytes(GridKernel kernel) const {
  // Where the grids' points go: the AVX2 and AVX-512 limit kernels read the
  // ordered lists and store pieces, every other grid kernel gridOwned.
  const bool own = kernel != GridKernel::Baseline;
  const std::size_t orderedBytes = bytesOf(gridRunVertex) + bytesOf(gridOrderPoint) + bytesOf(storePieces);
  const std::size_t rowBytes = limit && own ? orderedBytes : bytesOf(gridOwned);
  // And each grid the basis tables of its k and folds that its kernel reads.
  std::array<std::array<std::array<char, 4>, kMaxGridDepth + 1>, kBasisTables> read{};
  for (const GridPatch& g : grids)
    for (const int fold : {g.ufold, g.vfold}) {
      if (limit) {
        read[kPlanar][g.k][fold] = 1;
        if (!own) read[kSpread][g.k][fold] = 1;
      } else {
        read[kRefine][g.k][fold] = 1;
        if (own) read[kPlanarRefine][g.k][fold] = 1;
      }
    }
  std::size_t basisBytes = 0, basisRead = 0;
  const auto tables = basisTables(basis);
  for (int table = 0; table < kBasisTables; ++table)
    for (int k = 0; k <= kMaxGridDepth; ++k)
      for (int fold = 0; fold < 4; ++fold) {
        const std::size_t b = bytesOf((*tables[table])[k][fold]);
        basisBytes += b;
        if (read[table][k][fold]) basisRead += b;
      }
  return bytes() - bytesOf(gridOwned) - orderedBytes - basisBytes + rowBytes + basisRead;
}

}  // namespace squashpose::subdiv::detail
