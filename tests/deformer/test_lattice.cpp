#include <gtest/gtest.h>

#include "base/error.h"
#include "base/memory_limit.h"
#include "deformer/lattice.h"

using namespace squashpose;
using namespace squashpose::deformer;
using namespace squashpose::scene;

namespace {

Points3d cloud() {
  Points3d p = Points3d::Random(200, 3);
  p.col(0) *= 2.0;
  p.col(2) *= 0.3;
  p.col(1).array() += 5.0;
  return p;
}

LatticeSpec spec(LatticeBasis basis, std::array<int, 3> n, double padding = 0.1) {
  LatticeSpec s;
  s.basis = basis;
  s.points = n;
  s.padding = padding;
  return s;
}

class LatticeBases : public ::testing::TestWithParam<LatticeBasis> {};

}  // namespace

TEST_P(LatticeBases, UndeformedIsIdentityAndWeightsSumToOne) {
  const Points3d p = cloud();
  for (auto n : {std::array<int, 3>{4, 4, 4}, std::array<int, 3>{5, 6, 7}}) {
    const Lattice lat = buildLattice(p, spec(GetParam(), n), "l");
    EXPECT_EQ(lat.pointCount(), n[0] * n[1] * n[2]);
    const Points3d same = applyLattice(lat, lat.restPoints);
    EXPECT_LT((same - p).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::VectorXd sums = lat.weights * Eigen::VectorXd::Ones(lat.pointCount());
    EXPECT_LT((sums.array() - 1).abs().maxCoeff(), 1e-13);
    EXPECT_GE(lat.weights.coeffs().minCoeff(), 0.0);
  }
}

TEST_P(LatticeBases, ReproducesAffineMapsOfTheLatticePoints) {
  const Points3d p = cloud();
  const Lattice lat = buildLattice(p, spec(GetParam(), {4, 5, 6}), "l");
  Eigen::Matrix3d a;
  a << 1.2, 0.3, -0.1, 0.0, 0.7, 0.4, 0.2, -0.5, 1.5;
  const Eigen::RowVector3d t(3, -1, 0.5);
  const Points3d mapped = (lat.restPoints * a.transpose()).rowwise() + t;
  const Points3d expect = (p * a.transpose()).rowwise() + t;
  EXPECT_LT((applyLattice(lat, mapped) - expect).cwiseAbs().maxCoeff(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Basis, LatticeBases, ::testing::Values(LatticeBasis::Bernstein, LatticeBasis::BSpline));

TEST(Lattice, BernsteinBoxSpansThePaddedBbox) {
  Points3d p(2, 3);
  p << 0, 0, 0, 2, 1, 1;
  const Lattice lat = buildLattice(p, spec(LatticeBasis::Bernstein, {2, 2, 2}, 0.25), "l");
  EXPECT_TRUE(lat.restPoints.row(0).isApprox(Eigen::RowVector3d(-0.5, -0.5, -0.5)));
  EXPECT_TRUE(lat.restPoints.row(lat.index(1, 1, 1)).isApprox(Eigen::RowVector3d(2.5, 1.5, 1.5)));
  // A 2×2×2 Bernstein lattice is trilinear: moving one corner moves the vertex
  // at that corner's parametric position by its trilinear weight.
  Points3d moved = lat.restPoints;
  moved(lat.index(1, 1, 1), 0) += 1.0;
  const Points3d out = applyLattice(lat, moved);
  const double s = 2.5 / 3, t = 1.5 / 2, u = 1.5 / 2;
  EXPECT_NEAR(out(1, 0) - 2, s * t * u, 1e-12);
}

TEST(Lattice, BSplineIsLocal) {
  const Points3d p = cloud();
  const Lattice lat = buildLattice(p, spec(LatticeBasis::BSpline, {8, 8, 8}), "l");
  for (Eigen::Index r = 0; r < lat.weights.rows(); ++r) EXPECT_LE(lat.weights.row(r).nonZeros(), 64);
}

TEST(Lattice, Errors) {
  const Points3d p = cloud();
  EXPECT_THROW(buildLattice(p, spec(LatticeBasis::Bernstein, {1, 4, 4}), "l"), InputError);
  EXPECT_THROW(buildLattice(p, spec(LatticeBasis::BSpline, {3, 4, 4}), "l"), InputError);
  EXPECT_THROW(buildLattice(p, spec(LatticeBasis::Bernstein, {4, 4, 4}, -1), "l"), InputError);
  EXPECT_THROW(buildLattice(Points3d::Zero(3, 3), spec(LatticeBasis::Bernstein, {4, 4, 4}), "l"), InputError);
  try {
    buildLattice(p, spec(LatticeBasis::BSpline, {4, 2, 4}), "layers[0] \"x\"");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "layers[0] \"x\": lattice.points[1]: must be 4..64 for a B-spline lattice, got 2");
  }
}

// A Bernstein lattice weighs every cage vertex by every point: 64³ points over
// 200 vertices is 52 million weights (1.47 GB), refused before they are made;
// the same lattice as a B-spline (64 weights a vertex) is 358 kB and built.
TEST(Lattice, ABernsteinLatticeOverTheMemoryLimitIsRefusedBeforeItsWeights) {
  const Points3d p = cloud();
  setMemoryLimit(100u << 20);
  try {
    buildLattice(p, spec(LatticeBasis::Bernstein, {64, 64, 64}), "layers[0]");
    ADD_FAILURE() << "accepted";
  } catch (const MemoryLimitError& e) {
    EXPECT_STREQ(e.what(),
                 "layers[0]: a lattice of 64x64x64 points over 200 cage vertices needs an estimated 1.47 GB of "
                 "memory, over the limit of 105 MB");
  }
  EXPECT_EQ(buildLattice(p, spec(LatticeBasis::BSpline, {64, 64, 64}), "l").weights.rows(), 200);
  setMemoryLimit(0);
}
