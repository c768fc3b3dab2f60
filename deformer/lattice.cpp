#include "deformer/lattice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "base/error.h"
#include "base/memory_limit.h"

namespace squashpose::deformer {

void latticeBasis1d(scene::LatticeBasis basis, int count, double s, double* out) {
  s = std::clamp(s, 0.0, 1.0);
  std::fill(out, out + count, 0.0);
  if (basis == scene::LatticeBasis::Bernstein) {
    // B_i(s) = C(n,i) s^i (1-s)^(n-i), built by de Casteljau-style recurrence,
    // which stays accurate for the degrees allowed here.
    const int n = count - 1;
    out[0] = 1.0;
    for (int d = 1; d <= n; ++d) {
      double carry = 0.0;
      for (int i = 0; i < d; ++i) {
        const double b = out[i];
        out[i] = carry + (1 - s) * b;
        carry = s * b;
      }
      out[d] = carry;
    }
    return;
  }
  const int spans = count - 3;
  const double x = s * spans;
  const int k = std::min(static_cast<int>(std::floor(x)), spans - 1);
  const double u = x - k, u2 = u * u, u3 = u2 * u;
  out[k + 0] = (1 - u) * (1 - u) * (1 - u) / 6;
  out[k + 1] = (3 * u3 - 6 * u2 + 4) / 6;
  out[k + 2] = (-3 * u3 + 3 * u2 + 3 * u + 1) / 6;
  out[k + 3] = u3 / 6;
}

Lattice buildLattice(const Points3d& restCage, const scene::LatticeSpec& spec, const std::string& where) {
  const int minPoints = spec.basis == scene::LatticeBasis::BSpline ? 4 : 2;
  for (int a = 0; a < 3; ++a) {
    const int n = spec.points[static_cast<std::size_t>(a)];
    if (n < minPoints || n > 64)
      throw InputError(where + ": lattice.points[" + std::to_string(a) + "]: must be " + std::to_string(minPoints) +
                       ".." + "64" + (spec.basis == scene::LatticeBasis::BSpline ? " for a B-spline lattice" : "") +
                       ", got " + std::to_string(n));
  }
  if (!(spec.padding >= 0) || !std::isfinite(spec.padding))
    throw InputError(where + ": lattice.padding: must be a finite number >= 0, got " + std::to_string(spec.padding));
  if (restCage.rows() == 0) throw InputError(where + ": lattice: the cage has no vertices");

  Lattice lat;
  lat.spec = spec;
  const Eigen::Vector3d lo = restCage.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = restCage.colwise().maxCoeff().transpose();
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0)) throw InputError(where + ": lattice: the rest cage has no extent");
  const double pad = spec.padding * extent;
  lat.boxMin = lo.array() - pad;
  lat.boxSize = (hi - lo).array() + 2 * pad;

  const int l = spec.points[0], m = spec.points[1], n = spec.points[2];
  const bool bspline = spec.basis == scene::LatticeBasis::BSpline;
  auto coord = [&](int axis, int i) {
    const int count = spec.points[static_cast<std::size_t>(axis)];
    // Bernstein: i/(count-1) over the box; B-spline: grid of count-3 cells over the box,
    // extended by one cell each side (Greville points of the uniform basis).
    const double s = bspline ? (i - 1.0) / (count - 3) : double(i) / (count - 1);
    return lat.boxMin[axis] + s * lat.boxSize[axis];
  };
  lat.restPoints.resize(l * m * n, 3);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < l; ++i) lat.restPoints.row(lat.index(i, j, k)) << coord(0, i), coord(1, j), coord(2, k);

  const Eigen::Index nv = restCage.rows();
  // Every weight is a triplet while the matrix is built (16 bytes) and an entry
  // of it after (12). A Bernstein lattice weighs each vertex by every point, so
  // a large one over a large cage is refused here, before either is made.
  const std::uint64_t weightsPerVertex = bspline ? 64 : static_cast<std::uint64_t>(l) * m * n;
  checkMemoryEstimate(where + ": a lattice of " + std::to_string(l) + "x" + std::to_string(m) + "x" +
                          std::to_string(n) + " points over " + std::to_string(nv) + " cage vertices",
                      saturatingMulAdd(static_cast<std::uint64_t>(nv), weightsPerVertex * 28));
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(nv) * 64);
  std::vector<double> bs(l), bt(m), bu(n);
  for (Eigen::Index v = 0; v < nv; ++v) {
    double st[3];
    for (int a = 0; a < 3; ++a) st[a] = lat.boxSize[a] > 0 ? (restCage(v, a) - lat.boxMin[a]) / lat.boxSize[a] : 0.0;
    latticeBasis1d(spec.basis, l, st[0], bs.data());
    latticeBasis1d(spec.basis, m, st[1], bt.data());
    latticeBasis1d(spec.basis, n, st[2], bu.data());
    for (int k = 0; k < n; ++k) {
      if (bu[k] == 0) continue;
      for (int j = 0; j < m; ++j) {
        if (bt[j] == 0) continue;
        for (int i = 0; i < l; ++i)
          if (bs[i] != 0) triplets.emplace_back(static_cast<int>(v), lat.index(i, j, k), bs[i] * bt[j] * bu[k]);
      }
    }
  }
  lat.weights.resize(nv, lat.pointCount());
  lat.weights.setFromTriplets(triplets.begin(), triplets.end());
  return lat;
}

Points3d applyLattice(const Lattice& lattice, const Points3d& latticeValues) {
  Points3d out = lattice.weights * latticeValues;
  return out;
}

}  // namespace squashpose::deformer
