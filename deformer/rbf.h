#pragma once
// Gaussian radial basis interpolation in pose space (docs/design.md §3, "Kernel",
// "Solve", "Coefficient form"). Only the N×N system of the instance poses is
// factorised — once per layer — because Φ is shared by every degree of freedom;
// what is kept is the coefficient operator (Φ+λI)⁻¹, so that per frame
// α(p) = (Φ+λI)⁻¹ φ(p) and delta(p) = Σ α_i d_i. The two are the same result.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace squashpose::deformer {

/// φ(r) = exp(−r² / 2σ²), the true Gaussian (not exp(−r/σ²)).
inline double gaussian(double r2, double sigma) { return std::exp(-r2 / (2 * sigma * sigma)); }

/// Poses closer than this fraction of the pose space's own scale coincide: the
/// scale is the largest |pose| among the instance poses, because rounding in
/// the features is relative to their magnitude, whatever the units. Finite
/// differences of far-away positions lift that rounding well above 1e-16; two
/// poses this close are one pose to any σ the suggestion could give.
inline constexpr double kCoincidentRelative = 1e-8;

/// Every pair (j < k) of the poses (N by D) that coincide in the sense of
/// kCoincidentRelative, in row-major order. Exactly equal poses always do.
std::vector<std::pair<int, int>> coincidentPoses(const Eigen::Ref<const Eigen::MatrixXd>& poses);

/// A σ that suits the instance poses (N by D, normalised units): the mean
/// distance from each pose to its nearest neighbour that does not coincide with
/// it (coincidentPoses), so rounding-level distances never set it. A neighbour
/// then sits at φ = e^{-1/2} ≈ 0.61 — wide enough that the deformation blends
/// between neighbouring instances, narrow enough that Φ stays well conditioned.
/// With fewer than two poses, or all poses coincident: 1 (one standard deviation
/// under the default normalisation).
double suggestSigma(const Eigen::Ref<const Eigen::MatrixXd>& poses);

/// What suggestSigma is multiplied by when the pose space is scaled by the
/// instances' own spread (Normalisation::Instances, docs/design.md §3.9). In
/// those units the poses a shot passes through far from every sculpt (an apex:
/// no speed, only gravity's pull) sit by the null the recipe puts at rest, so
/// a kernel a little wider than the spacing blends between the sculpts without
/// reaching the air; a neighbour sits at φ = e^{-1/2.88} ≈ 0.71, and Φ stays
/// well conditioned for a few instances (condition ~15 on the first-shot ball).
/// With the starter pose space the first-shot ball passes every check for both
/// keyings from 1 to 4 times the spacing (0.9 fails the frame before a Bézier
/// contact); the wider the kernel, the more a fast mid-flight frame stretches,
/// so the factor sits near the low end with a margin.
inline constexpr double kInstanceUnitsSigmaFactor = 1.2;

/// How an instance is named in messages: `instances[2] "squash" (frame 12)`.
struct RbfLabel {
  int index = 0;  ///< index in the scene layer's instance list
  std::string name;
  int frame = 0;
};

class GaussianRbf {
 public:
  GaussianRbf() = default;

  /// poses: N by D (normalised). Factorises (Φ+λI) once (LLT) and keeps its inverse.
  /// Throws InputError, prefixed by `where`, naming every pair of instances and what
  /// to do, if λ = 0 and poses coincide (coincidentPoses), whatever σ; otherwise if
  /// the system is singular or nearly so (reciprocal condition below 1e-12), naming
  /// the closest pair. labels: N entries.
  GaussianRbf(const Eigen::MatrixXd& poses, double sigma, double lambda, const std::vector<RbfLabel>& labels,
              const std::string& where);

  int size() const { return static_cast<int>(poses_.rows()); }
  int dimensions() const { return static_cast<int>(poses_.cols()); }
  double sigma() const { return sigma_; }
  double lambda() const { return lambda_; }
  /// 1-norm condition estimate of (Φ+λI) from the factorisation; 1 when N <= 1.
  double conditionEstimate() const { return condition_; }
  const Eigen::MatrixXd& distances() const { return distances_; }          ///< N by N
  const Eigen::MatrixXd& coefficientOperator() const { return inverse_; }  ///< (Φ+λI)⁻¹

  /// out = (Φ+λI)⁻¹ φ(pose), φ_k = φ(‖pose − p_k‖). pose: D entries; out: N.
  /// Allocation-free.
  void alphas(const double* pose, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  Eigen::MatrixXd poses_;
  Eigen::MatrixXd distances_;
  Eigen::MatrixXd inverse_;
  double sigma_ = 1.0;
  double lambda_ = 0.0;
  double condition_ = 1.0;
};

namespace detail {
/// Number of N×N factorisations performed so far in this process (tests use it
/// to check that one layer costs one factorisation, whatever its dofs).
std::uint64_t rbfFactorisationCount();
}  // namespace detail

}  // namespace squashpose::deformer
