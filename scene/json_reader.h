#pragma once
// Typed, path-aware reading of a JSON document for the scene loader. Every
// problem is recorded as one line "FILE: PATH: what" and reading goes on, so a
// scene with several mistakes reports them all in one go. Internal to the
// scene library (nlohmann types stay out of public headers).
#include <Eigen/Core>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/name_table.h"

namespace squashpose::scene {

/// Keys keep document order, so problems are reported in the order of the file.
using Json = nlohmann::ordered_json;

/// "a" + "b" -> "a.b"; "" + "b" -> "b"; names that are not identifiers are
/// written `channels["my channel"]`.
std::string childPath(const std::string& path, std::string_view key);
/// "layers" + 2 -> "layers[2]".
std::string indexPath(const std::string& path, std::size_t index);

/// A value as a message shows it: `"12a"`, `12.5`, `true`, `null`, `an object`, `an array`.
std::string describeJson(const Json& value);

/// Parses JSON text. Throws InputError "FILE:LINE:COLUMN: JSON syntax error: …"
/// on bad syntax and "FILE: PATH: duplicate key" when an object repeats a key
/// (JSON parsers silently keep one of the two, which would hide an edit).
Json parseJsonText(std::string_view text, const std::string& file);

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  /// Records "FILE: PATH: message" (or "FILE: message" at the root).
  void problem(const std::string& path, const std::string& message);
  bool ok() const { return problems_.empty(); }
  std::size_t problemCount() const { return problems_.size(); }
  /// Throws InputError with every problem, one per line, if there are any.
  void throwIfProblems() const;

  /// Checks that `v` is an object whose keys are all in `allowed` (unknown keys
  /// are problems, with a "did you mean"), and that every key of `required` is present.
  bool object(const Json& v, const std::string& path, const std::vector<std::string>& allowed,
              std::initializer_list<std::string_view> required = {});
  bool array(const Json& v, const std::string& path);

  std::optional<int> integer(const Json& v, const std::string& path);
  std::optional<double> number(const Json& v, const std::string& path);
  std::optional<bool> boolean(const Json& v, const std::string& path);
  std::optional<std::string> string(const Json& v, const std::string& path);
  /// [x, y, z] of numbers.
  std::optional<Eigen::Vector3d> vector3(const Json& v, const std::string& path);
  /// A fixed number of numbers, e.g. a quaternion [w, x, y, z].
  std::optional<std::vector<double>> numbers(const Json& v, const std::string& path, std::size_t count);

  /// A string that must be one of `table`'s names; a problem with a hint otherwise.
  template <typename Row, std::size_t N>
  std::optional<decltype(Row::value)> choice(const Json& v, const std::string& path, const std::array<Row, N>& table) {
    const auto text = string(v, path);
    if (!text) return std::nullopt;
    if (const auto value = valueNamed(table, *text)) return value;
    unknownChoice(path, *text, namesOf(table));
    return std::nullopt;
  }

  /// The problem for a string that is none of `names` ("expected "a", "b" or
  /// "c", got "x" (did you mean "a"?)").
  void unknownChoice(const std::string& path, const std::string& got, const std::vector<std::string>& names);

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

/// "\"a\", \"b\" or \"c\"".
std::string quotedList(const std::vector<std::string>& names, std::string_view lastJoin = " or ");

}  // namespace squashpose::scene
