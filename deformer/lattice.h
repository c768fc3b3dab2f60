#pragma once
// Lattice carrier: free-form deformation (Sederberg–Parry) of the cage by an
// l×m×n grid of points. Its weights depend only on the rest cage and the
// lattice spec, so they are computed once; a deformed lattice then moves the
// cage by one sparse product, and a lattice delta maps to a cage delta the same way.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

#include "cage/cage.h"
#include "scene/scene.h"

namespace squashpose::deformer {

using cage::Points3d;

struct Lattice {
  scene::LatticeSpec spec;
  Eigen::Vector3d boxMin;   ///< the parametric box (rest bbox + padding): (s,t,u) = 0 here
  Eigen::Vector3d boxSize;  ///< its extent; (s,t,u) = 1 at boxMin + boxSize
  /// #P by 3 rest positions, object-local. Point (i,j,k) is row i + l·(j + m·k)
  /// (x fastest). Bernstein: a regular grid spanning the box exactly. B-spline:
  /// a regular grid with one extra cell on every side, so that the box is
  /// exactly the valid span of the uniform cubic basis (no clamped knots: each
  /// cage vertex sees its 4×4×4 nearest points with the classic uniform weights).
  Points3d restPoints;
  /// #V by #P: cage vertex j (rest) = Σ_p weights(j,p) · restPoints(p). Each row sums to 1.
  Eigen::SparseMatrix<double, Eigen::RowMajor> weights;

  int pointCount() const { return static_cast<int>(restPoints.rows()); }
  int index(int i, int j, int k) const { return i + spec.points[0] * (j + spec.points[1] * k); }
};

/// 1-D basis of `count` points at s ∈ [0,1] (clamped to it): Bernstein of degree
/// count−1, or uniform cubic B-spline over count−3 spans. Writes `count` weights.
void latticeBasis1d(scene::LatticeBasis basis, int count, double s, double* out);

/// Builds the lattice around `restCage` (#V by 3). Throws InputError, prefixed by
/// `where`, for fewer than 2 points per axis (4 for B-spline), more than 64,
/// a negative or non-finite padding, or a cage with no extent.
Lattice buildLattice(const Points3d& restCage, const scene::LatticeSpec& spec, const std::string& where);

/// weights · latticeValues: #P by 3 lattice positions (or deltas) to #V by 3 cage
/// positions (or deltas).
Points3d applyLattice(const Lattice& lattice, const Points3d& latticeValues);

}  // namespace squashpose::deformer
