#pragma once
// The module's enums, built from the name tables (scene/names.h,
// cage/scheme_names.h) so that a value added to a table is in the module too:
// a table name becomes an upper-case member ("catmull-rom" -> CATMULL_ROM).
// tests/python/test_enums.py reads the tables from the headers and checks both
// ways.
#include <pybind11/pybind11.h>

#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <utility>

namespace squashpose::python {

namespace py = pybind11;

/// Members the module has always spelled otherwise than the rule gives.
/// "catmark" is OpenSubdiv's short name for Catmull-Clark; "deltas" is the
/// file's key for an instance's list of deltas, whose kind is DELTA.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 2> kModuleSpellings = {{
    {"catmark", "CATMULL_CLARK"},
    {"deltas", "DELTA"},
}};

/// "catmull-rom" -> "CATMULL_ROM", with kModuleSpellings applied.
inline std::string memberName(std::string_view tableName) {
  for (const auto& [name, member] : kModuleSpellings)
    if (name == tableName) return std::string(member);
  std::string out;
  for (char c : tableName) out += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

/// The enum `name` with one member per row of `table` (rows have `name` and
/// `value`); returned so values a table cannot hold can be added.
template <typename Row, std::size_t N>
py::enum_<decltype(Row::value)> bindNamedEnum(py::module_& m, const char* name, const std::array<Row, N>& table,
                                              const char* doc = "") {
  py::enum_<decltype(Row::value)> e(m, name, doc);
  for (const Row& row : table) e.value(memberName(row.name).c_str(), row.value);
  return e;
}

}  // namespace squashpose::python
