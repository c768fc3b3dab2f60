#pragma once
// The short report of a comparison, as `squashpose limit --expect` prints it and
// a test prints on failure: how many samples, how many beyond tolerance, the
// worst position and normal errors with where they are, a histogram line, and
// the worst samples beyond tolerance.
#include <string>
#include <vector>

#include "regression/compare.h"

namespace squashpose::regression {

/// How many failing samples the summary lists (the JSON report lists all).
inline constexpr std::size_t kListedFailures = 10;

/// Lines ending in '\n', for example:
///   3456 samples (grid:3) over 24 frames: 12 beyond tolerance (position 1e-06 of the bounding box, normal 0.001 deg)
///   worst position error 0.0044 (4.4e+03 x tolerance) at frame 12 sample 40 (face 17 u 0.5 v 0.5)
///   worst normal error 1.2 deg at frame 12 sample 41 (face 18 u 0.17 v 0.5)
///   position error / tolerance: 0: 3000  <=0.001: 100  <=0.01: 200  <=0.1: 100  <=1: 44  >1: 12
///   beyond: frame 12 sample 40 (face 17 u 0.5 v 0.5): position 0.0044, normal 0.2 deg
std::string comparisonSummary(const Comparison& comparison);

/// Indices into comparison.differences of at most `count` samples beyond
/// tolerance, the worst first: by the larger of position error / its frame's
/// tolerance and normal error / the normal tolerance; ties in sample order.
std::vector<std::size_t> worstFailures(const Comparison& comparison, std::size_t count);

/// The histogram line alone: position errors as multiples of their frame's
/// tolerance, in decades (a zero tolerance puts every non-zero error above 1).
std::string positionHistogramLine(const Comparison& comparison);

}  // namespace squashpose::regression
