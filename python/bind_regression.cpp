// Regression checks of limit-surface positions from Python, for a studio's
// pytest suite: the same steps as `squashpose limit --expect` (and writing
// goldens as `limit -o` does), through regression/check.h.
#include <pybind11/stl.h>

#include "base/error.h"
#include "bindings.h"
#include "regression/check.h"
#include "regression/comparison_json.h"
#include "regression/comparison_summary.h"

namespace squashpose::python {

namespace py = pybind11;
using namespace squashpose::regression;

namespace {

ShotCheck makeCheck(const std::string& input, const std::string& golden, const std::string& samples,
                    std::optional<std::pair<int, int>> frames, double tolerance, const std::string& relativeTo,
                    double normalDegrees, int threads) {
  ShotCheck check;
  check.input = input;
  check.golden = golden;
  check.samples = samples;
  if (frames) check.frames = scene::FrameRange{frames->first, frames->second};
  const auto scale = valueNamed(kToleranceScaleNames, relativeTo);
  if (!scale) throw InputError("relative_to: expected \"bbox\" or \"absolute\", got \"" + relativeTo + "\"");
  check.tolerance.position = tolerance;
  check.tolerance.relativeTo = *scale;
  check.tolerance.normalDegrees = normalDegrees;
  if (threads < 1 || threads > 64) throw InputError("threads: expected 1..64, got " + std::to_string(threads));
  check.threads = threads;
  return check;
}

py::dict worst(const SampleDifference& d) {
  py::dict out;
  out["frame"] = d.frame ? py::cast(*d.frame) : py::none();
  out["sample"] = d.index;
  out["face"] = d.sample.face;
  out["u"] = d.sample.u;
  out["v"] = d.sample.v;
  out["position_error"] = d.positionError;
  out["normal_error_degrees"] = d.normalErrorDegrees;
  return out;
}

}  // namespace

void bindRegression(py::module_& m) {
  py::class_<Comparison>(m, "LimitComparison",
                         "The outcome of check_limit: passed, failures, the worst samples, the reports.")
      .def_property_readonly("passed", &Comparison::passed)
      .def_readonly("failures", &Comparison::failures)
      .def_property_readonly("count", [](const Comparison& c) { return c.differences.size(); })
      .def_property_readonly("worst_position",
                             [](const Comparison& c) -> py::object {
                               if (c.differences.empty()) return py::none();
                               return worst(c.differences[c.worstPosition]);
                             })
      .def_property_readonly("worst_normal",
                             [](const Comparison& c) -> py::object {
                               if (c.differences.empty()) return py::none();
                               return worst(c.differences[c.worstNormal]);
                             })
      .def_property_readonly("summary", &comparisonSummary, "The short report `limit --expect` prints.")
      .def_property_readonly("report_json", &comparisonJson, "The full report `limit --report` writes.")
      .def("__bool__", &Comparison::passed)
      .def("__repr__", [](const Comparison& c) {
        return "<LimitComparison " + std::to_string(c.differences.size()) + " samples, " + std::to_string(c.failures) +
               " beyond tolerance>";
      });

  const Tolerance defaults;
  m.def(
      "check_limit",
      [](const std::string& input, const std::string& golden, const std::string& samples,
         std::optional<std::pair<int, int>> frames, double tolerance, const std::string& relativeTo,
         double normalDegrees, int threads) {
        const ShotCheck check =
            makeCheck(input, golden, samples, frames, tolerance, relativeTo, normalDegrees, threads);
        py::gil_scoped_release release;
        return checkAgainstGolden(check);
      },
      py::arg("input"), py::arg("golden"), py::arg("samples") = "grid:3", py::arg("frames") = py::none(),
      py::arg("tolerance") = defaults.position, py::arg("relative_to") = "bbox",
      py::arg("normal_degrees") = defaults.normalDegrees, py::arg("threads") = 2,
      "Evaluates a cage or a scene's frames at a sample set and compares with a golden, as\n"
      "`squashpose limit INPUT --samples S --expect GOLDEN` does. A surface that moved is a\n"
      "LimitComparison that has not passed; bad input raises InputError.");
  m.def(
      "write_limit_golden",
      [](const std::string& input, const std::string& golden, const std::string& samples,
         std::optional<std::pair<int, int>> frames, int threads) {
        const Tolerance unused;  // a golden is written, not compared
        const ShotCheck check =
            makeCheck(input, golden, samples, frames, unused.position, "bbox", unused.normalDegrees, threads);
        py::gil_scoped_release release;
        writeGolden(check);
      },
      py::arg("input"), py::arg("golden"), py::arg("samples") = "grid:3", py::arg("frames") = py::none(),
      py::arg("threads") = 2,
      "Writes the golden check_limit compares with, as `squashpose limit INPUT --samples S -o GOLDEN`.");
}

}  // namespace squashpose::python
