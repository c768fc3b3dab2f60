#include "scene/pose_dimensions.h"

#include <map>

namespace squashpose::scene {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};

}  // namespace

std::vector<std::string> featureDimensionNames(const Feature& feature) {
  switch (feature.kind) {
    case FeatureKind::Speed:
      return {featureKindName(feature.kind)};
    case FeatureKind::Channel:
      return {feature.channel};
    case FeatureKind::Position:
    case FeatureKind::Velocity:
    case FeatureKind::Acceleration:
    case FeatureKind::Direction:
      break;
  }
  std::vector<std::string> names;
  for (int axis = 0; axis < 3; ++axis)
    if (feature.mask[static_cast<std::size_t>(axis)])
      names.push_back(std::string(featureKindName(feature.kind)) + "." + kAxisNames[axis]);
  return names;
}

std::optional<RepeatedDimension> firstRepeatedDimension(const std::vector<Feature>& features) {
  std::map<std::string, int> owner;
  for (std::size_t i = 0; i < features.size(); ++i)
    for (const std::string& name : featureDimensionNames(features[i])) {
      const auto [it, added] = owner.emplace(name, static_cast<int>(i));
      if (!added) return RepeatedDimension{static_cast<int>(i), it->second, name};
    }
  return std::nullopt;
}

std::string repeatedDimensionMessage(const RepeatedDimension& repeated) {
  return "repeats dimension \"" + repeated.dimension + "\" of features[" + std::to_string(repeated.earlier) +
         "] (each pose dimension can appear once: drop the axis from one mask, or the feature)";
}

}  // namespace squashpose::scene
