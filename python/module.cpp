// The `squashpose` Python module. The library's InputError becomes
// squashpose.InputError (a ValueError) with the same one-line message.
#include <pybind11/pybind11.h>

#include "base/error.h"
#include "base/version.h"
#include "bindings.h"

PYBIND11_MODULE(squashpose, m) {
  m.doc() = "squashpose: pose-space squash and stretch over subdivision cages";
  pybind11::register_exception<squashpose::InputError>(m, "InputError", PyExc_ValueError);
  squashpose::python::bindCage(m);
  squashpose::python::bindScene(m);
  squashpose::python::bindRig(m);
  squashpose::python::bindRegression(m);
  m.attr("__version__") = squashpose::kVersion;
}
