#include "deformer/rbf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "base/error.h"
#include "base/number_text.h"
#include "base/problem_list.h"

namespace squashpose::deformer {
namespace {

std::atomic<std::uint64_t> gFactorisations{0};

std::string label(const RbfLabel& l) {
  return "instances[" + std::to_string(l.index) + "] \"" + l.name + "\" (frame " + std::to_string(l.frame) + ")";
}

/// Exact interpolation of two coinciding poses asks for two values at one
/// point: whatever σ, Φ is singular to rounding (and a suggested σ would be
/// the rounding itself), so the scene is refused, every pair named.
void refuseCoincidentPoses(const Eigen::MatrixXd& poses, const std::vector<RbfLabel>& labels,
                           const std::string& where) {
  const std::vector<std::pair<int, int>> pairs = coincidentPoses(poses);
  if (pairs.empty()) return;
  std::string msg = where + ": ";
  for (std::size_t p = 0; p < pairs.size() && p < kMaxListedProblems; ++p) {
    const auto [j, k] = pairs[p];
    const double d = (poses.row(j) - poses.row(k)).norm();
    msg += (p ? "; " : "") + label(labels[static_cast<std::size_t>(j)]) + " and " +
           label(labels[static_cast<std::size_t>(k)]) + " have the same pose" +
           (d == 0 ? std::string() : " to rounding (distance " + readableNumber(d) + " in normalised pose units)");
  }
  if (pairs.size() > kMaxListedProblems) msg += "; " + moreProblemsText(pairs.size(), "pairs");
  msg += pairs.size() > 1 ? ", so the RBF system is singular: remove one of each pair"
                          : ", so the RBF system is singular: remove one of them";
  msg += ", add a pose dimension that tells them apart, or set lambda > 0 (e.g. 1e-6)";
  throw InputError(msg);
}

}  // namespace

namespace detail {
std::uint64_t rbfFactorisationCount() { return gFactorisations.load(); }
}  // namespace detail

std::vector<std::pair<int, int>> coincidentPoses(const Eigen::Ref<const Eigen::MatrixXd>& poses) {
  const Eigen::Index n = poses.rows();
  double scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) scale = std::max(scale, poses.row(i).norm());
  const double tolerance = kCoincidentRelative * scale;
  std::vector<std::pair<int, int>> pairs;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index k = j + 1; k < n; ++k)
      if ((poses.row(j) - poses.row(k)).norm() <= tolerance)
        pairs.emplace_back(static_cast<int>(j), static_cast<int>(k));
  return pairs;
}

double suggestSigma(const Eigen::Ref<const Eigen::MatrixXd>& poses) {
  const Eigen::Index n = poses.rows();
  if (n < 2) return 1.0;
  Eigen::MatrixXi coincide = Eigen::MatrixXi::Zero(n, n);
  for (const auto& [j, k] : coincidentPoses(poses)) coincide(j, k) = coincide(k, j) = 1;
  double sum = 0.0;
  int counted = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i && !coincide(i, j)) best = std::min(best, (poses.row(i) - poses.row(j)).norm());
    if (std::isfinite(best)) sum += best, ++counted;
  }
  const double s = counted > 0 ? sum / counted : 0.0;
  return s > 0 && std::isfinite(s) ? s : 1.0;
}

GaussianRbf::GaussianRbf(const Eigen::MatrixXd& poses, double sigma, double lambda, const std::vector<RbfLabel>& labels,
                         const std::string& where)
    : poses_(poses), sigma_(sigma), lambda_(lambda) {
  const Eigen::Index n = poses.rows();
  distances_.resize(n, n);
  Eigen::MatrixXd system(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index k = 0; k < n; ++k) {
      const double r2 = (poses.row(j) - poses.row(k)).squaredNorm();
      distances_(j, k) = std::sqrt(r2);
      system(j, k) = gaussian(r2, sigma) + (j == k ? lambda : 0.0);
    }
  if (n == 0) return;
  if (lambda == 0) refuseCoincidentPoses(poses, labels, where);

  ++gFactorisations;
  Eigen::LLT<Eigen::MatrixXd> llt(system);
  const double rcond = llt.info() == Eigen::Success ? llt.rcond() : 0.0;
  condition_ = rcond > 0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  if (!(rcond >= 1e-12)) {
    // Name the pair most responsible: the closest two poses.
    Eigen::Index a = 0, b = n > 1 ? 1 : 0;
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = j + 1; k < n; ++k)
        if (distances_(j, k) < distances_(a, b)) a = j, b = k;
    std::string msg = where + ": ";
    if (n > 1) {
      msg += label(labels[static_cast<std::size_t>(a)]) + " and " + label(labels[static_cast<std::size_t>(b)]) +
             (distances_(a, b) == 0 ? " have the same pose" : " have nearly the same pose") + " (distance " +
             readableNumber(distances_(a, b)) + " in normalised pose units, sigma " + readableNumber(sigma) +
             "), so the RBF system is singular (condition " +
             (std::isfinite(condition_) ? readableNumber(condition_) : std::string("infinite")) +
             "): remove one of them, add a pose dimension that tells them apart, or set "
             "lambda > 0 (e.g. 1e-6)";
    } else {
      msg += "the RBF system is singular; set lambda >= 0 and sigma > 0";
    }
    throw InputError(msg);
  }
  inverse_ = llt.solve(Eigen::MatrixXd::Identity(n, n));
  // Symmetrise: rounding makes the two triangles differ by ~eps, and the
  // inverse of a symmetric matrix is symmetric.
  inverse_ = (0.5 * (inverse_ + inverse_.transpose())).eval();
  if (!inverse_.allFinite()) throw InputError(where + ": the RBF solve produced non-finite values; set lambda > 0");
}

void GaussianRbf::alphas(const double* pose, Eigen::Ref<Eigen::VectorXd> out) const {
  const Eigen::Index n = poses_.rows(), d = poses_.cols();
  out.setZero();
  for (Eigen::Index k = 0; k < n; ++k) {
    double r2 = 0.0;
    for (Eigen::Index c = 0; c < d; ++c) {
      const double diff = pose[c] - poses_(k, c);
      r2 += diff * diff;
    }
    out += gaussian(r2, sigma_) * inverse_.col(k);
  }
}

}  // namespace squashpose::deformer
