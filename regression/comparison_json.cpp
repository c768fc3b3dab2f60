#include "regression/comparison_json.h"

#include <nlohmann/json.hpp>

namespace squashpose::regression {
namespace {

using Json = nlohmann::ordered_json;

Json frameJson(const std::optional<int>& frame) { return frame ? Json(*frame) : Json(nullptr); }

Json vectorJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json differenceJson(const SampleDifference& d) {
  Json j;
  j["frame"] = frameJson(d.frame);
  j["sample"] = d.index;
  j["face"] = d.sample.face;
  j["u"] = d.sample.u;
  j["v"] = d.sample.v;
  j["position_error"] = d.positionError;
  j["normal_error_degrees"] = d.normalErrorDegrees;
  j["within_tolerance"] = d.withinTolerance;
  j["expected"] = vectorJson(d.expectedPosition);
  j["actual"] = vectorJson(d.actualPosition);
  j["expected_normal"] = vectorJson(d.expectedNormal);
  j["actual_normal"] = vectorJson(d.actualNormal);
  return j;
}

}  // namespace

std::string comparisonJson(const Comparison& c) {
  Json j;
  j["squashpose_limit_comparison"] = 1;
  j["passed"] = c.passed();
  j["samples"] = c.samplesName;
  j["count"] = c.differences.size();
  j["failures"] = c.failures;
  j["tolerance"] = {{"position", c.tolerance.position},
                    {"relative_to", toleranceScaleName(c.tolerance.relativeTo)},
                    {"normal_degrees", c.tolerance.normalDegrees}};
  Json frames = Json::array();
  for (const FrameTolerance& f : c.frames)
    frames.push_back({{"frame", frameJson(f.frame)}, {"position_tolerance", f.position}});
  j["frames"] = std::move(frames);
  const bool any = !c.differences.empty();
  j["worst_position"] = any ? differenceJson(c.differences[c.worstPosition]) : Json(nullptr);
  j["worst_normal"] = any ? differenceJson(c.differences[c.worstNormal]) : Json(nullptr);
  Json differences = Json::array();
  for (const SampleDifference& d : c.differences) differences.push_back(differenceJson(d));
  j["differences"] = std::move(differences);
  return j.dump(1) + "\n";
}

}  // namespace squashpose::regression
