#pragma once
// Every enumerated name of the scene file, spelled once. The reader, the
// writer, the CLI, the viewer's panels and the documentation test all read
// these tables, so a name cannot be spelled two ways. docs/scene-format.md
// lists the same names. Scheme names are the cage library's (cage/scheme_names.h).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/name_table.h"
#include "cage/scheme_names.h"
#include "scene/scene.h"

namespace squashpose::scene {

inline constexpr std::array<Named<Interpolation>, 5> kInterpolationNames = {{
    {"step", Interpolation::Step},
    {"linear", Interpolation::Linear},
    {"catmull-rom", Interpolation::CatmullRom},
    {"bezier", Interpolation::Bezier},
    {"monotone", Interpolation::Monotone},
}};

/// A layer's `weights`: what is done with α after the solve.
inline constexpr std::array<Named<WeightMode>, 3> kWeightModeNames = {{
    {"exact", WeightMode::Exact},
    {"clamped", WeightMode::Clamped},
    {"normalised", WeightMode::Normalised},
}};
inline std::string weightModeName(WeightMode mode) { return std::string(nameOf(kWeightModeNames, mode)); }

/// How a tracker is written: "origin", {"vertex": N}, {"centroid": [N, ...]} or {"joint": "NAME"}.
inline constexpr std::array<Named<TrackerKind>, 4> kTrackerNames = {{
    {"origin", TrackerKind::Origin},
    {"vertex", TrackerKind::Vertex},
    {"centroid", TrackerKind::Centroid},
    {"joint", TrackerKind::Joint},
}};

/// The named normalisations; Explicit is written as an array of scales instead.
inline constexpr std::array<Named<Normalisation>, 3> kNormalisationNames = {{
    {"stddev", Normalisation::StdDev},
    {"none", Normalisation::None},
    {"instances", Normalisation::Instances},
}};

/// A pose space's `difference`: how velocity (and so speed and direction) is taken.
inline constexpr std::array<Named<VelocityDifference>, 3> kDifferenceNames = {{
    {"central", VelocityDifference::Central},
    {"backward", VelocityDifference::Backward},
    {"forward", VelocityDifference::Forward},
}};

/// A carrier is written "cage" or {"lattice": {...}}.
inline constexpr std::array<Named<CarrierKind>, 2> kCarrierNames = {{
    {"cage", CarrierKind::Cage},
    {"lattice", CarrierKind::Lattice},
}};

inline constexpr std::array<Named<LatticeBasis>, 2> kLatticeBasisNames = {{
    {"bernstein", LatticeBasis::Bernstein},
    {"bspline", LatticeBasis::BSpline},
}};

/// The key an instance's shape is given under: "null": true, "sculpt": FILE or "deltas": [...].
inline constexpr std::array<Named<InstanceShape>, 3> kInstanceShapeNames = {{
    {"null", InstanceShape::Null},
    {"sculpt", InstanceShape::Sculpt},
    {"deltas", InstanceShape::Delta},
}};

/// A pose feature kind, and how it uses the feature's "mask".
struct FeatureKindName {
  std::string_view name;
  FeatureKind value;
  bool takesMask;  ///< "mask" allowed: the feature reads the masked tracker motion
  bool perAxis;    ///< one pose dimension per masked axis (else exactly one dimension)
};

/// Speed takes a mask (the speed of the masked velocity: "xz" is ground speed)
/// but is one dimension; a channel takes none.
inline constexpr std::array<FeatureKindName, 6> kFeatureKindNames = {{
    {"position", FeatureKind::Position, true, true},
    {"velocity", FeatureKind::Velocity, true, true},
    {"acceleration", FeatureKind::Acceleration, true, true},
    {"speed", FeatureKind::Speed, true, false},
    {"direction", FeatureKind::Direction, true, true},
    {"channel", FeatureKind::Channel, false, false},
}};

/// The output formats a bake writes, in the order of the docs.
inline constexpr std::array<std::string_view, 4> kOutputFormatNames = {"glb", "obj", "csv", "png"};

/// The feature's name as the scene file spells it and pose dimensions are named.
constexpr std::string_view featureKindName(FeatureKind kind) { return nameOf(kFeatureKindNames, kind); }
constexpr bool featureTakesMask(FeatureKind kind) { return rowOf(kFeatureKindNames, kind).takesMask; }

/// The pose dimensions `feature` contributes: one per masked axis, or one.
inline int featureDimensions(const Feature& feature) {
  if (!rowOf(kFeatureKindNames, feature.kind).perAxis) return 1;
  return static_cast<int>(feature.mask[0]) + feature.mask[1] + feature.mask[2];
}

/// "position, velocity, acceleration, speed and direction": the kinds that take a mask.
std::string maskedFeatureList();
std::vector<std::string> outputFormatNames();
bool isOutputFormat(std::string_view name);

}  // namespace squashpose::scene
