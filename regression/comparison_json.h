#pragma once
// The full report of a comparison as JSON, for a CI to archive: the settings,
// the outcome, each frame's tolerance and every sample's difference.
#include <string>

#include "regression/compare.h"

namespace squashpose::regression {

/// A JSON document (keys in a fixed order, numbers that read back exactly):
///   {"squashpose_limit_comparison": 1, "passed": false, "samples": "grid:3",
///    "count": 3456, "failures": 12,
///    "tolerance": {"position": 1e-06, "relative_to": "bbox", "normal_degrees": 0.001},
///    "frames": [{"frame": 12, "position_tolerance": 2.3e-06}, ...],
///    "worst_position": {<difference>}, "worst_normal": {<difference>},
///    "differences": [{"frame": 12, "sample": 0, "face": 17, "u": 0.5, "v": 0.5,
///                     "position_error": 0.0044, "normal_error_degrees": 0.2,
///                     "within_tolerance": false, "expected": [x, y, z], "actual": [x, y, z],
///                     "expected_normal": [...], "actual_normal": [...]}, ...]}
/// "frame" is null for a bare cage; the worst entries are null when nothing was compared.
std::string comparisonJson(const Comparison& comparison);

}  // namespace squashpose::regression
