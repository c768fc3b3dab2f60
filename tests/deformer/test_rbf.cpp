#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "base/error.h"
#include "deformer/rbf.h"

using namespace squashpose;
using namespace squashpose::deformer;

namespace {

std::vector<RbfLabel> labels(int n) {
  std::vector<RbfLabel> l;
  for (int i = 0; i < n; ++i) {
    std::string name = "i";  // appended, not "i" + …: GCC 12's -Wrestrict misfires on that
    name += std::to_string(i);
    l.push_back({i, name, 10 * i + 1});
  }
  return l;
}

Eigen::VectorXd alphasAt(const GaussianRbf& rbf, const Eigen::VectorXd& p) {
  Eigen::VectorXd a(rbf.size());
  rbf.alphas(p.data(), a);
  return a;
}

}  // namespace

TEST(Rbf, KernelIsTheTrueGaussian) {
  EXPECT_DOUBLE_EQ(gaussian(0.0, 0.7), 1.0);
  EXPECT_DOUBLE_EQ(gaussian(0.7 * 0.7, 0.7), std::exp(-0.5));  // r = σ
  EXPECT_DOUBLE_EQ(gaussian(4.0, 1.0), std::exp(-2.0));        // r = 2, not exp(-r/σ²)
}

TEST(Rbf, InterpolatesExactlyAtInstancePoses) {
  Eigen::MatrixXd poses(4, 2);
  poses << 0, 0, 1, 0, 0, 1, 2, 2;
  const GaussianRbf rbf(poses, 0.8, 0.0, labels(4), "layers[0] \"l\"");
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd a = alphasAt(rbf, poses.row(k).transpose());
    EXPECT_NEAR((a - Eigen::VectorXd::Unit(4, k)).cwiseAbs().maxCoeff(), 0, 1e-12);
  }
  // α = (Φ+λI)⁻¹ φ(p) equals the weight form: Σ_k w_k φ_k(p) with (Φ) w = d.
  Eigen::MatrixXd phi(4, 4);
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) phi(j, k) = gaussian((poses.row(j) - poses.row(k)).squaredNorm(), 0.8);
  const Eigen::Vector4d d(1, -2, 0.5, 3);
  const Eigen::Vector4d w = phi.ldlt().solve(d);
  const Eigen::Vector2d p(0.3, 0.6);
  Eigen::Vector4d phiP;
  for (int k = 0; k < 4; ++k) phiP[k] = gaussian((p - poses.row(k).transpose()).squaredNorm(), 0.8);
  EXPECT_NEAR(alphasAt(rbf, p).dot(d), w.dot(phiP), 1e-12);
  EXPECT_GE(rbf.conditionEstimate(), 1.0);
}

TEST(Rbf, LambdaSmoothsAndHandlesDuplicates) {
  Eigen::MatrixXd poses(2, 1);
  poses << 0, 0;  // identical
  EXPECT_THROW(GaussianRbf(poses, 1, 0, labels(2), "l"), InputError);
  const GaussianRbf rbf(poses, 1, 0.5, labels(2), "l");
  const Eigen::VectorXd a = alphasAt(rbf, Eigen::VectorXd::Zero(1));
  EXPECT_TRUE(a.allFinite());
  EXPECT_NEAR(a.sum(), 2.0 / 2.5, 1e-12);  // (J + λI)⁻¹ 1 = 1/(2+λ) each
}

TEST(Rbf, CoincidentPosesNameBothInstancesAndSayWhatToDo) {
  Eigen::MatrixXd poses(3, 2);
  poses << 0, 0, 5, 5, 1e-9, 0;
  try {
    GaussianRbf(poses, 1, 0, labels(3), "layers[1] \"wobble\"");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("layers[1] \"wobble\": instances[0] \"i0\" (frame 1) and instances[2] \"i2\" (frame 21)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("remove one"), std::string::npos) << m;
    EXPECT_NE(m.find("add a pose dimension"), std::string::npos) << m;
    EXPECT_NE(m.find("lambda"), std::string::npos) << m;
  }
}

TEST(Rbf, SmallSystems) {
  const GaussianRbf none(Eigen::MatrixXd(0, 3), 1, 0, {}, "l");
  EXPECT_EQ(none.size(), 0);
  Eigen::MatrixXd one(1, 1);
  one << 2;
  const GaussianRbf rbf(one, 1, 0, labels(1), "l");
  EXPECT_DOUBLE_EQ(alphasAt(rbf, Eigen::VectorXd::Constant(1, 3))[0], std::exp(-0.5));
  EXPECT_EQ(rbf.conditionEstimate(), 1.0);
}

TEST(Rbf, SuggestSigmaIsTheMeanNearestNeighbourDistance) {
  Eigen::MatrixXd poses(3, 1);
  poses << 0, 1, 4;  // nearest neighbours: 1, 1, 3
  EXPECT_DOUBLE_EQ(suggestSigma(poses), 5.0 / 3);
  EXPECT_EQ(suggestSigma(Eigen::MatrixXd(1, 2)), 1.0);
  EXPECT_EQ(suggestSigma(Eigen::MatrixXd::Zero(3, 2)), 1.0);
}

// Coincidence is relative to the poses' own scale: the same configuration in
// units a million times larger or smaller is judged the same, and two poses
// one rounding apart coincide while a real (small) difference does not.
TEST(Rbf, CoincidenceIsRelativeToThePoseScale) {
  for (double unit : {1e-6, 1.0, 1e6}) {
    SCOPED_TRACE("unit " + std::to_string(unit));
    Eigen::MatrixXd poses(4, 2);
    const double x = 2.4 * unit;
    poses << x, 0, std::nextafter(x, 0.0), 0, x, 1e-3 * unit, 7.2 * unit, 0;
    const auto pairs = coincidentPoses(poses);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0], std::make_pair(0, 1));
  }
  EXPECT_EQ(coincidentPoses(Eigen::MatrixXd::Zero(3, 2)).size(), 3u);
  EXPECT_TRUE(coincidentPoses(Eigen::MatrixXd(0, 2)).empty());
}

// The case: two pairs of instances, each pair one rounding apart
// (same velocity on one linear segment). The suggestion must come from the
// distance between the pairs, never from the rounding.
TEST(Rbf, SuggestedSigmaIgnoresRoundingLevelDistances) {
  Eigen::MatrixXd poses(4, 1);
  poses << 2.4000000000000004, 2.3999999999999995, 7.200000000000001, 7.199999999999996;
  EXPECT_NEAR(suggestSigma(poses), 4.8, 1e-12);
}

// With λ = 0, poses one rounding apart are refused whatever σ (a tiny σ once
// made the solve "succeed" with noise weights), every pair named.
TEST(Rbf, RoundingLevelPairsAreRefusedWhateverSigma) {
  Eigen::MatrixXd poses(4, 1);
  poses << 2.4000000000000004, 2.3999999999999995, 7.200000000000001, 7.199999999999996;
  for (double sigma : {1e-14, 1.0}) {
    try {
      GaussianRbf(poses, sigma, 0, labels(4), "layers[0] \"jump\"");
      FAIL() << "no error for sigma " << sigma;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("instances[0] \"i0\" (frame 1) and instances[1] \"i1\" (frame 11) have the same pose"),
                std::string::npos)
          << m;
      EXPECT_NE(m.find("instances[2] \"i2\" (frame 21) and instances[3] \"i3\" (frame 31) have the same pose"),
                std::string::npos)
          << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  const GaussianRbf regularised(poses, 1.0, 1e-6, labels(4), "l");  // λ > 0: allowed
  EXPECT_TRUE(regularised.coefficientOperator().allFinite());
}

TEST(Rbf, OneFactorisationPerSolve) {
  Eigen::MatrixXd poses = Eigen::MatrixXd::Random(30, 3) * 10;
  const auto before = detail::rbfFactorisationCount();
  const GaussianRbf rbf(poses, 1.0, 0.0, labels(30), "l");
  EXPECT_EQ(detail::rbfFactorisationCount() - before, 1u);
}
