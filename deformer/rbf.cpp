#include "deformer/rbf.h"

#include <Eigen/Cholesky>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/error.h"

namespace squashpose::deformer {
namespace {

std::atomic<std::uint64_t> gFactorisations{0};

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string label(const RbfLabel& l) {
  return "instances[" + std::to_string(l.index) + "] \"" + l.name + "\" (frame " +
         std::to_string(l.frame) + ")";
}

}  // namespace

namespace detail {
std::uint64_t rbfFactorisationCount() { return gFactorisations.load(); }
}  // namespace detail

double suggestSigma(const Eigen::Ref<const Eigen::MatrixXd>& poses) {
  const Eigen::Index n = poses.rows();
  if (n < 2) return 1.0;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) best = std::min(best, (poses.row(i) - poses.row(j)).norm());
    sum += best;
  }
  const double s = sum / static_cast<double>(n);
  return s > 0 && std::isfinite(s) ? s : 1.0;
}

GaussianRbf::GaussianRbf(const Eigen::MatrixXd& poses, double sigma, double lambda,
                         const std::vector<RbfLabel>& labels, const std::string& where)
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
      msg += label(labels[static_cast<std::size_t>(a)]) + " and " +
             label(labels[static_cast<std::size_t>(b)]) +
             (distances_(a, b) == 0 ? " have the same pose" : " have nearly the same pose") +
             " (distance " + num(distances_(a, b)) + " in normalised pose units, sigma " +
             num(sigma) + "), so the RBF system is singular (condition " +
             (std::isfinite(condition_) ? num(condition_) : std::string("infinite")) +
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
  if (!inverse_.allFinite())
    throw InputError(where + ": the RBF solve produced non-finite values; set lambda > 0");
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
