// squashpose.Cage and the cage files: topology, rest positions, OpenSubdiv tags.
#include <pybind11/stl.h>

#include "bindings.h"
#include "bind_arrays.h"
#include "bind_enums.h"
#include "cage/cage_io.h"
#include "cage/scheme_names.h"

namespace squashpose::python {

using cage::Cage;

namespace {

std::vector<std::string> validate(const Cage& c, const std::string& name) {
  cage::LoadReport report;
  cage::validateCage(c, name, &report);
  return report.warnings;
}

Cage makeCage(const py::handle& positions, std::vector<int> faceVertexCounts, std::vector<int> faceVertexIndices,
              cage::Scheme scheme) {
  Cage c;
  c.scheme = scheme;
  c.restPositions = toPoints3d(positions, -1, "positions");
  c.faceVertexCounts = std::move(faceVertexCounts);
  c.faceVertexIndices = std::move(faceVertexIndices);
  return c;
}

void bindEnums(py::module_& m) {
  bindNamedEnum(m, "Scheme", cage::kSchemeNames, "Subdivision scheme (the scene's \"scheme\").");
  py::enum_<cage::BoundaryInterpolation>(m, "BoundaryInterpolation", "OBJ tag `t interpolateboundary`.")
      .value("NONE", cage::BoundaryInterpolation::None)
      .value("EDGE_AND_CORNER", cage::BoundaryInterpolation::EdgeAndCorner)
      .value("EDGE_ONLY", cage::BoundaryInterpolation::EdgeOnly);
}

}  // namespace

void bindCage(py::module_& m) {
  bindEnums(m);
  py::class_<Cage>(m, "Cage",
                   "The control cage. `positions` is a read-only (V, 3) float64 copy of the rest "
                   "positions: to change them, assign an array (`c.positions = p`). Vertex order is "
                   "the identity of every degree of freedom.")
      .def(py::init(&makeCage), py::arg("positions"), py::arg("face_vertex_counts"), py::arg("face_vertex_indices"),
           py::arg("scheme") = cage::Scheme::CatmullClark,
           "positions (V, 3) is copied; faces as counts and 0-based indices.")
      .def_readwrite("scheme", &Cage::scheme)
      .def_property(
          "positions", [](const Cage& c) { return readOnlyCopy(c.restPositions); },
          [](Cage& c, const py::handle& value) { c.restPositions = toPoints3d(value, -1, "positions"); },
          "read-only copy; assign to change")
      .def_readwrite("face_vertex_counts", &Cage::faceVertexCounts, "list copy")
      .def_readwrite("face_vertex_indices", &Cage::faceVertexIndices, "list copy")
      .def_property(
          "creases",
          [](const Cage& c) {
            py::list out;
            for (const cage::EdgeCrease& e : c.creases) out.append(py::make_tuple(e.v0, e.v1, e.sharpness));
            return out;
          },
          [](Cage& c, const std::vector<std::tuple<int, int, float>>& creases) {
            c.creases.clear();
            for (const auto& [v0, v1, s] : creases) c.creases.push_back({v0, v1, s});
          },
          "list of (v0, v1, sharpness), 0-based vertices")
      .def_property(
          "corners",
          [](const Cage& c) {
            py::list out;
            for (const cage::VertexCorner& k : c.corners) out.append(py::make_tuple(k.vertex, k.sharpness));
            return out;
          },
          [](Cage& c, const std::vector<std::tuple<int, float>>& corners) {
            c.corners.clear();
            for (const auto& [v, s] : corners) c.corners.push_back({v, s});
          },
          "list of (vertex, sharpness)")
      .def_readwrite("holes", &Cage::holes, "0-based face indices")
      .def_readwrite("boundary", &Cage::boundary, "BoundaryInterpolation or None (= EDGE_AND_CORNER)")
      .def_property_readonly("vertex_count", &Cage::vertexCount)
      .def_property_readonly("face_count", &Cage::faceCount)
      .def("validate", &validate, py::arg("name") = "cage",
           "Raises InputError naming `name` for a broken cage; returns the warnings.")
      .def("to_obj_text", &cage::writeObjText, "OBJ text with OpenSubdiv tags (round-trips exactly).");

  m.def(
      "load_cage", [](const std::string& path, cage::Scheme scheme) { return cage::loadCage(path, scheme); },
      py::arg("path"), py::arg("scheme") = cage::Scheme::CatmullClark, "Reads and validates an OBJ, OFF or PLY cage.");
  m.def(
      "parse_obj",
      [](const std::string& text, const std::string& name, cage::Scheme scheme) {
        return cage::parseObj(text, name, scheme);
      },
      py::arg("text"), py::arg("name") = "obj", py::arg("scheme") = cage::Scheme::CatmullClark);
  m.def("save_obj", &cage::saveObj, py::arg("cage"), py::arg("path"), "Writes an OBJ atomically.");
}

}  // namespace squashpose::python
