#include "deformer/weight_mode.h"

#include <algorithm>

namespace squashpose::deformer {

void applyWeightMode(scene::WeightMode mode, Eigen::Ref<Eigen::VectorXd> alpha) {
  switch (mode) {
    case scene::WeightMode::Exact:
      return;
    case scene::WeightMode::Clamped:
      alpha = alpha.cwiseMax(0.0).cwiseMin(1.0);
      return;
    case scene::WeightMode::Normalised: {
      alpha = alpha.cwiseMax(0.0);
      const double sum = alpha.sum();
      if (sum > 1.0) alpha /= sum;
      return;
    }
  }
}

}  // namespace squashpose::deformer
