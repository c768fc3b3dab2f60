#pragma once
// The module is bound in four parts, one per library it exposes; each adds
// its classes and functions to the module `m`.
#include <pybind11/pybind11.h>

namespace squashpose::python {

void bindCage(pybind11::module_& m);
void bindScene(pybind11::module_& m);
void bindRig(pybind11::module_& m);
void bindRegression(pybind11::module_& m);

}  // namespace squashpose::python
