#include "regression/comparison_summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "base/number_text.h"

namespace squashpose::regression {
namespace {

std::string place(const SampleDifference& d) {
  std::string out = d.frame ? "frame " + std::to_string(*d.frame) + " " : "";
  return out + "sample " + std::to_string(d.index) + " (face " + std::to_string(d.sample.face) + " u " +
         readableNumber(d.sample.u) + " v " + readableNumber(d.sample.v) + ")";
}

double frameTolerance(const Comparison& c, const SampleDifference& d) {
  for (const FrameTolerance& f : c.frames)
    if (f.frame == d.frame) return f.position;
  return 0.0;
}

double ratioToTolerance(double error, double tolerance) {
  if (error == 0.0) return 0.0;
  return tolerance > 0.0 ? error / tolerance : std::numeric_limits<double>::infinity();
}

std::string toleranceText(const Tolerance& t) {
  return "position " + readableNumber(t.position) +
         (t.relativeTo == ToleranceScale::BoundingBox ? " of the bounding box" : " scene units") + ", normal " +
         readableNumber(t.normalDegrees) + " deg";
}

// How far beyond tolerance a sample is: the larger of its two errors, each as
// a multiple of its tolerance.
double excess(const Comparison& c, const SampleDifference& d) {
  const double normal = ratioToTolerance(d.normalErrorDegrees, c.tolerance.normalDegrees);
  const double position = ratioToTolerance(d.positionError, frameTolerance(c, d));
  if (std::isnan(position) || std::isnan(normal)) return std::numeric_limits<double>::infinity();
  return std::max(position, normal);
}

}  // namespace

std::vector<std::size_t> worstFailures(const Comparison& c, std::size_t count) {
  std::vector<std::size_t> failing;
  for (std::size_t k = 0; k < c.differences.size(); ++k)
    if (!c.differences[k].withinTolerance) failing.push_back(k);
  const std::size_t n = std::min(count, failing.size());
  // Worst first; equal excesses in sample order, so the list is the same every run.
  std::partial_sort(failing.begin(), failing.begin() + static_cast<std::ptrdiff_t>(n), failing.end(),
                    [&](std::size_t a, std::size_t b) {
                      const double ea = excess(c, c.differences[a]), eb = excess(c, c.differences[b]);
                      return ea != eb ? ea > eb : a < b;
                    });
  failing.resize(n);
  return failing;
}

std::string positionHistogramLine(const Comparison& c) {
  // Bins: exactly 0, then decades up to the tolerance, then beyond it.
  constexpr std::array<double, 4> kUpper = {1e-3, 1e-2, 1e-1, 1.0};
  std::array<std::size_t, kUpper.size() + 2> counts{};
  for (const SampleDifference& d : c.differences) {
    const double r = ratioToTolerance(d.positionError, frameTolerance(c, d));
    std::size_t bin = 0;
    if (!(r == 0.0)) {
      bin = kUpper.size() + 1;
      for (std::size_t k = 0; k < kUpper.size(); ++k)
        if (r <= kUpper[k]) {
          bin = k + 1;
          break;
        }
    }
    ++counts[bin];
  }
  std::string line = "position error / tolerance: 0: " + std::to_string(counts[0]);
  for (std::size_t k = 0; k < kUpper.size(); ++k)
    line += "  <=" + readableNumber(kUpper[k]) + ": " + std::to_string(counts[k + 1]);
  return line + "  >1: " + std::to_string(counts.back()) + "\n";
}

std::string comparisonSummary(const Comparison& c) {
  const std::size_t frames = c.frames.size();
  const bool scene = frames > 0 && c.frames.front().frame.has_value();
  std::string out = std::to_string(c.differences.size()) + " samples (" + c.samplesName + ")";
  if (scene) out += " over " + std::to_string(frames) + (frames == 1 ? " frame" : " frames");
  out += ": " + (c.passed() ? std::string("all within tolerance") : std::to_string(c.failures) + " beyond tolerance");
  out += " (" + toleranceText(c.tolerance) + ")\n";
  if (c.differences.empty()) return out;

  const SampleDifference& wp = c.differences[c.worstPosition];
  out += "worst position error " + readableNumber(wp.positionError);
  if (c.tolerance.relativeTo == ToleranceScale::BoundingBox || frameTolerance(c, wp) > 0.0)
    out += " (" + readableNumber(ratioToTolerance(wp.positionError, frameTolerance(c, wp))) + " x tolerance)";
  out += " at " + place(wp) + "\n";
  const SampleDifference& wn = c.differences[c.worstNormal];
  out += "worst normal error " + readableNumber(wn.normalErrorDegrees) + " deg at " + place(wn) + "\n";
  out += positionHistogramLine(c);

  for (const std::size_t k : worstFailures(c, kListedFailures))
    out += "beyond: " + place(c.differences[k]) + ": position " + readableNumber(c.differences[k].positionError) +
           ", normal " + readableNumber(c.differences[k].normalErrorDegrees) + " deg\n";
  if (c.failures > kListedFailures)
    out += "... and " + std::to_string(c.failures - kListedFailures) + " more beyond tolerance\n";
  return out;
}

}  // namespace squashpose::regression
