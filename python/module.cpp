// The `squashpose` Python module. The library's InputError becomes
// squashpose.InputError (a ValueError) with the same one-line message.
#include <pybind11/pybind11.h>

#include <pybind11/stl.h>

#include <variant>

#include "base/error.h"
#include "base/memory_limit.h"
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
  m.def(
      "set_memory_limit",
      [](const std::variant<std::uint64_t, std::string>& size) {
        if (const auto* n = std::get_if<std::uint64_t>(&size)) return squashpose::setMemoryLimit(*n);
        const auto bytes = squashpose::parseByteSize(std::get<std::string>(size));
        if (!bytes) throw squashpose::InputError("memory limit: expected a size such as 512M or 8G");
        squashpose::setMemoryLimit(*bytes);
      },
      pybind11::arg("size"),
      "The memory a Rig, a bake or a load may plan to use (bytes, or text as `--max-memory` takes: "
      "\"512M\", \"8G\"; 0 restores the default); what is estimated over it is refused with InputError "
      "before it is allocated.");
  m.def("memory_limit", &squashpose::memoryLimit, "Bytes (default: the machine's physical memory).");
}
