#pragma once
// Comparing a limit table against a golden: per sample, the distance between
// the positions and the angle between the normals, each against a tolerance.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "base/name_table.h"
#include "regression/limit_table.h"
#include "regression/sample_file.h"

namespace squashpose::regression {

/// What the position tolerance is measured in.
enum class ToleranceScale {
  BoundingBox,  ///< a fraction of the diagonal of the golden positions' bounding box, per frame
  Absolute,     ///< scene units
};

/// The names `--relative-to`, the Python module and the JSON report use; the default first.
inline constexpr std::array<Named<ToleranceScale>, 2> kToleranceScaleNames = {{
    {"bbox", ToleranceScale::BoundingBox},
    {"absolute", ToleranceScale::Absolute},
}};
inline const char* toleranceScaleName(ToleranceScale scale) { return nameOf(kToleranceScaleNames, scale).data(); }

struct Tolerance {
  /// Default 1e-6 of the bounding box: above float rounding (a float keeps about
  /// 6e-8 of a coordinate), far below any edit an artist or a rig change makes.
  double position = 1e-6;
  ToleranceScale relativeTo = ToleranceScale::BoundingBox;
  /// Angle between the normals, in degrees. Default 1e-3°: float normals are
  /// within about 1e-5° of the double ones.
  double normalDegrees = 1e-3;
};

struct SampleDifference {
  std::optional<int> frame;  ///< absent for a bare cage
  std::size_t index = 0;     ///< in the sample set
  SurfaceSample sample;
  Eigen::Vector3d expectedPosition, actualPosition;
  Eigen::Vector3d expectedNormal, actualNormal;
  double positionError = 0.0;       ///< |actual - expected|, scene units
  double normalErrorDegrees = 0.0;  ///< angle between the normals; 180 when only one is zero
  bool withinTolerance = true;
};

struct FrameTolerance {
  std::optional<int> frame;
  double position = 0.0;  ///< in scene units, after the scale
};

struct Comparison {
  std::string samplesName;  ///< the sample set's name
  Tolerance tolerance;
  std::vector<FrameTolerance> frames;         ///< one per compared frame, in order
  std::vector<SampleDifference> differences;  ///< frame by frame, each in sample order
  std::size_t failures = 0;                   ///< differences beyond tolerance
  std::size_t worstPosition = 0;              ///< index into differences (0 when empty)
  std::size_t worstNormal = 0;                ///< index into differences (0 when empty)

  bool passed() const { return failures == 0; }
};

/// Compares `actual` with `expected`, frame by frame and sample by sample.
/// They must hold the same frames, each with one row per sample; otherwise
/// (a golden of other frames or another sample set) an InputError naming
/// `expectedName`. A negative or non-finite tolerance is an InputError.
Comparison compareLimitTables(const LimitTable& expected, const LimitTable& actual, const SampleSet& samples,
                              const Tolerance& tolerance, const std::string& expectedName);

/// Angle between two vectors in degrees, accurate for tiny angles
/// (atan2(|a×b|, a·b)); 0 for two zero vectors, 180 when only one is zero.
double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace squashpose::regression
