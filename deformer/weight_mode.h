#pragma once
// The layer's weight mode applied to the solved instance weights α
// (docs/scene-format.md, `weights`). The Rig calls this in the one place it computes α, so
// the deformed cage, the exporters' weights and every report agree.
#include <Eigen/Core>

#include "scene/scene.h"

namespace squashpose::deformer {

/// In place: Exact leaves α as solved; Clamped limits each α_i to [0, 1];
/// Normalised cuts negatives to 0, then divides by max(1, Σα), so the weights
/// sum to at most 1 (a blend never exceeds the sculpts it mixes). The sum runs
/// over every enabled instance, null ones included: a null instance's weight
/// dilutes the others as it pins the deformation towards zero. Allocation-free.
void applyWeightMode(scene::WeightMode mode, Eigen::Ref<Eigen::VectorXd> alpha);

}  // namespace squashpose::deformer
