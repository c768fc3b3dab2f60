#include "regression/compare.h"

#include <cmath>
#include <numbers>

#include "base/error.h"

namespace squashpose::regression {
namespace {

std::string frameName(const std::optional<int>& frame) {
  return frame ? "frame " + std::to_string(*frame) : "the cage";
}

double boundingBoxDiagonal(const Points3d& positions) {
  if (positions.rows() == 0) return 0.0;
  return (positions.colwise().maxCoeff() - positions.colwise().minCoeff()).norm();
}

void checkShapes(const LimitTable& expected, const LimitTable& actual, const SampleSet& samples,
                 const std::string& name) {
  const bool goldenOfScene = !expected.empty() && expected.front().frame.has_value();
  const bool scene = !actual.empty() && actual.front().frame.has_value();
  if (goldenOfScene != scene)
    throw InputError(name + (goldenOfScene ? ": holds a scene's frames where a cage is compared"
                                           : ": holds a cage's values where a scene's frames are compared"));
  if (expected.size() != actual.size()) {
    std::string message = name + ": " + std::to_string(expected.size()) + " frame block(s), but " +
                          std::to_string(actual.size()) + " frame(s) are compared";
    if (!expected.empty() && expected.front().frame && expected.back().frame)
      message += " (the golden holds frames " + std::to_string(*expected.front().frame) + ":" +
                 std::to_string(*expected.back().frame) + ")";
    throw InputError(message);
  }
  for (std::size_t f = 0; f < expected.size(); ++f) {
    if (expected[f].frame != actual[f].frame)
      throw InputError(name + ": holds " + frameName(expected[f].frame) + " where " + frameName(actual[f].frame) +
                       " is compared");
    if (static_cast<std::size_t>(expected[f].positions.rows()) != samples.size())
      throw InputError(name + ": the golden has " + std::to_string(expected[f].positions.rows()) + " rows" +
                       (expected[f].frame ? " at " + frameName(expected[f].frame) : std::string()) +
                       ", but the samples " + samples.name + " are " + std::to_string(samples.size()) +
                       " (was the golden written with other samples?)");
  }
}

}  // namespace

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const bool aZero = a.squaredNorm() == 0.0, bZero = b.squaredNorm() == 0.0;
  if (aZero || bZero) return aZero == bZero ? 0.0 : 180.0;
  return std::atan2(a.cross(b).norm(), a.dot(b)) * (180.0 / std::numbers::pi);
}

Comparison compareLimitTables(const LimitTable& expected, const LimitTable& actual, const SampleSet& samples,
                              const Tolerance& tolerance, const std::string& expectedName) {
  if (!std::isfinite(tolerance.position) || tolerance.position < 0.0)
    throw InputError("tolerance: expected a number >= 0, got " + std::to_string(tolerance.position));
  if (!std::isfinite(tolerance.normalDegrees) || tolerance.normalDegrees < 0.0)
    throw InputError("normal tolerance: expected degrees >= 0, got " + std::to_string(tolerance.normalDegrees));
  checkShapes(expected, actual, samples, expectedName);

  Comparison out;
  out.samplesName = samples.name;
  out.tolerance = tolerance;
  out.differences.reserve(expected.size() * samples.size());
  for (std::size_t f = 0; f < expected.size(); ++f) {
    const LimitFrame& want = expected[f];
    const LimitFrame& got = actual[f];
    const double scale =
        tolerance.relativeTo == ToleranceScale::BoundingBox ? boundingBoxDiagonal(want.positions) : 1.0;
    const double positionTolerance = tolerance.position * scale;
    out.frames.push_back({want.frame, positionTolerance});
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      SampleDifference d;
      d.frame = want.frame;
      d.index = i;
      d.sample = samples.samples[i];
      d.expectedPosition = want.positions.row(r).transpose();
      d.actualPosition = got.positions.row(r).transpose();
      d.expectedNormal = want.normals.row(r).transpose();
      d.actualNormal = got.normals.row(r).transpose();
      d.positionError = (d.actualPosition - d.expectedPosition).norm();
      d.normalErrorDegrees = angleDegrees(d.expectedNormal, d.actualNormal);
      // Written as "not within" so that a NaN anywhere is a failure.
      d.withinTolerance = !(d.positionError > positionTolerance) && !(d.normalErrorDegrees > tolerance.normalDegrees) &&
                          std::isfinite(d.positionError) && std::isfinite(d.normalErrorDegrees);
      if (!d.withinTolerance) ++out.failures;
      out.differences.push_back(d);
      const std::size_t k = out.differences.size() - 1;
      if (d.positionError > out.differences[out.worstPosition].positionError) out.worstPosition = k;
      if (d.normalErrorDegrees > out.differences[out.worstNormal].normalErrorDegrees) out.worstNormal = k;
    }
  }
  return out;
}

}  // namespace squashpose::regression
