#pragma once
// The names of a pose space's dimensions, spelled once for the reader, the
// rig and every output that labels them (CSV columns, inspect, the viewer).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace squashpose::scene {

/// What a pose space without features is told, after its path, wherever it is refused.
inline constexpr std::string_view kNoFeaturesMessage = "a pose space needs at least one feature";

/// The dimensions one feature adds, in x, y, z order whatever order its mask
/// was written in: "position.x", "velocity.y", "direction.z", "speed", or the
/// channel's name. A vector feature with an empty mask adds none.
std::vector<std::string> featureDimensionNames(const Feature& feature);

/// A feature that repeats a dimension of an earlier one (two features sharing
/// an axis, two speeds, one channel twice): which feature, which dimension,
/// and the earlier feature that has it. Feature indices are into `features`.
struct RepeatedDimension {
  int feature = 0;
  int earlier = 0;
  std::string dimension;
};

/// The first repeated dimension of `features`, if any.
std::optional<RepeatedDimension> firstRepeatedDimension(const std::vector<Feature>& features);

/// "repeats dimension "position.x" of features[0] (each pose dimension can
/// appear once: ...)": the message that follows a feature's path.
std::string repeatedDimensionMessage(const RepeatedDimension& repeated);

}  // namespace squashpose::scene
