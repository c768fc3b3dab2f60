#include "scene/json_reader.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <unordered_set>

#include "base/error.h"
#include "base/text_quote.h"
#include "base/did_you_mean.h"
#include "scene/scene_validation.h"

namespace squashpose::scene {

namespace {

bool isIdentifier(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// The path of the value being parsed, maintained from the parse events.
struct PathTracker {
  struct Frame {
    bool isArray = false;
    std::size_t count = 0;  // array: elements completed so far
    std::string key;        // object: the current key
    std::unordered_set<std::string> keys;
  };
  std::vector<Frame> frames;
  std::string duplicate;  // path of the first repeated key, "" if none

  std::string pathOfTop() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames.size(); ++i)
      path = frames[i].isArray ? indexPath(path, frames[i].count) : childPath(path, frames[i].key);
    return path;
  }
  void key(const std::string& key) {
    Frame& top = frames.back();
    top.key = key;
    if (!top.keys.insert(key).second && duplicate.empty()) duplicate = childPath(pathOfTop(), key);
  }
  void elementDone() {
    if (!frames.empty() && frames.back().isArray) ++frames.back().count;
  }
};

// Builds the document from nlohmann's SAX events. Its own DOM parser looks
// every key up in the object it is filling, which for an ordered object is a
// linear search: a file with n channels took time in n². Here a key is
// appended (a repeated key is found in O(1) by the tracker and refused), so
// parsing is linear in the text.
class DocumentBuilder {
 public:
  explicit DocumentBuilder(Json& root) : root_(root) {}

  bool null() { return value(nullptr); }
  bool boolean(bool v) { return value(v); }
  bool number_integer(Json::number_integer_t v) { return value(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(v); }
  bool number_float(Json::number_float_t v, const Json::string_t&) { return value(v); }
  bool string(Json::string_t& v) { return value(std::move(v)); }
  bool binary(Json::binary_t&) { return true; }  // not produced by JSON text
  bool start_object(std::size_t) {
    open_.push_back(place(Json::value_t::object));
    tracker_.frames.push_back({});
    return true;
  }
  bool key(Json::string_t& k) {
    tracker_.key(k);
    open_.back()->get_ref<Json::object_t&>().emplace_back(std::move(k), nullptr);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    open_.push_back(place(Json::value_t::array));
    tracker_.frames.push_back({true, 0, {}, {}});
    return true;
  }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (const auto* syntax = dynamic_cast<const Json::parse_error*>(&e)) throw *syntax;
    if (const auto* range = dynamic_cast<const Json::out_of_range*>(&e)) throw *range;
    throw InputError(e.what());
  }

  const std::string& duplicate() const { return tracker_.duplicate; }

 private:
  /// Puts `v` where the next value goes (the root, the open array's end, or
  /// the open object's last key) and returns it.
  template <typename V>
  Json* place(V&& v) {
    if (open_.empty()) {
      root_ = Json(std::forward<V>(v));
      return &root_;
    }
    Json& top = *open_.back();
    if (top.is_array()) {
      auto& elements = top.get_ref<Json::array_t&>();
      elements.emplace_back(std::forward<V>(v));
      return &elements.back();
    }
    Json& slot = top.get_ref<Json::object_t&>().back().second;
    slot = Json(std::forward<V>(v));
    return &slot;
  }
  template <typename V>
  bool value(V&& v) {
    place(std::forward<V>(v));
    tracker_.elementDone();
    return true;
  }
  bool close() {
    open_.pop_back();
    tracker_.frames.pop_back();
    tracker_.elementDone();
    return true;
  }

  Json& root_;
  std::vector<Json*> open_;  // the arrays and objects being filled, innermost last
  PathTracker tracker_;
};

// "FILE:LINE:COLUMN" of byte `at` of `text`.
std::string textPosition(std::string_view text, std::size_t at, const std::string& file) {
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < at && i < text.size(); ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return file + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1);
}

// nlohmann reports a number beyond a double's range (1e400) without its place:
// find the first number token outside strings that reads as infinite, which is
// the one the parser stopped at (it reads in order and stops at the first).
std::optional<std::size_t> firstOverflowingNumber(std::string_view text, std::string& token) {
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
      continue;
    }
    if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) continue;
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                 std::string_view("+-.eE").find(text[end]) != std::string_view::npos))
      ++end;
    token.assign(text.substr(i, end - i));
    if (std::isinf(std::strtod(token.c_str(), nullptr))) return i;
    i = end - 1;
  }
  return std::nullopt;
}

}  // namespace

std::string childPath(const std::string& path, std::string_view key) {
  if (!isIdentifier(key)) {
    // A key as JSON writes it, cut as quotedToken cuts a token (a cut inside
    // a UTF-8 character is replaced, not thrown).
    const std::string shown =
        Json(std::string(key.substr(0, kMaxQuotedChars))).dump(-1, ' ', false, Json::error_handler_t::replace);
    if (key.size() <= kMaxQuotedChars) return path + "[" + shown + "]";
    return path + "[" + shown.substr(0, shown.size() - 1) + "...\" (" + std::to_string(key.size()) + " bytes)]";
  }
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string indexPath(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string describeJson(const Json& value) {
  switch (value.type()) {
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::null:
      return "null";
    case Json::value_t::string: {
      std::string s = value.dump(-1, ' ', false, Json::error_handler_t::replace);
      if (s.size() > 42) s = s.substr(0, 38) + "...\"";
      return s;
    }
    default:
      return value.dump();
  }
}

Json parseJsonText(std::string_view text, const std::string& file) {
  Json doc;
  DocumentBuilder builder(doc);
  try {
    Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                    /*strict=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte just past the offending token; count lines up to it.
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, lineStart = 0;
    for (std::size_t i = 0; i < at; ++i)
      if (text[i] == '\n') {
        ++line;
        lineStart = i + 1;
      }
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while ..."
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    if (what.rfind("syntax error ", 0) == 0) what = what.substr(13);
    // nlohmann quotes what it last read whole (a long string, a line of a
    // file that is not JSON): shown the way every message quotes a token.
    constexpr std::string_view kLastRead = "; last read: '";
    if (const std::size_t read = what.find(kLastRead); read != std::string::npos && what.back() == '\'') {
      const std::size_t from = read + kLastRead.size();
      what = what.substr(0, read) +
             "; last read: " + quotedToken(std::string_view(what).substr(from, what.size() - 1 - from));
    }
    throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1) +
                     ": JSON syntax error " + what);
  } catch (const Json::out_of_range& e) {
    // The one out_of_range parsing raises: a number no double holds.
    std::string token;
    const auto at = firstOverflowingNumber(text, token);
    if (!at) throw InputError(file + ": " + e.what());  // not expected; still the user's file
    if (token.size() > 40) token = token.substr(0, 37) + "...";
    throw InputError(textPosition(text, *at, file) + ": number " + token +
                     " is out of range (a number must lie within about ±1.8e308)");
  }
  if (!builder.duplicate().empty())
    throw InputError(file + ": " + builder.duplicate() + ": duplicate key (a JSON object may give each key once)");
  return doc;
}

void JsonReader::problem(const std::string& path, const std::string& message) {
  problems_.push_back(file_ + ": " + (path.empty() ? "" : path + ": ") + message);
}

void JsonReader::throwIfProblems() const {
  if (problems_.empty()) return;
  throw InputError(problemsText(problems_, file_));
}

bool JsonReader::object(const Json& v, const std::string& path, const std::vector<std::string>& allowed,
                        std::initializer_list<std::string_view> required) {
  if (!v.is_object()) {
    problem(path, "expected an object, got " + describeJson(v));
    return false;
  }
  for (const auto& [key, value] : v.items()) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (known) continue;
    std::string message = "unknown key";
    if (auto hint = didYouMean(key, allowed))
      message += " (did you mean \"" + *hint + "\"?)";
    else
      message += " (expected " + quotedList(allowed) + ")";
    problem(childPath(path, key), message);
  }
  for (std::string_view r : required)
    if (!v.contains(r)) problem(path, "missing required key \"" + std::string(r) + "\"");
  return true;
}

bool JsonReader::array(const Json& v, const std::string& path) {
  if (v.is_array()) return true;
  problem(path, "expected an array, got " + describeJson(v));
  return false;
}

std::optional<int> JsonReader::integer(const Json& v, const std::string& path) {
  // JSON does not tell 12 from 12.0; an integral float is accepted as the integer.
  // Integers are limited to ±1e9, well inside an int, so sums and spans of two
  // of them (frame ranges) cannot overflow.
  constexpr double kLimit = 1e9;
  bool integral = false;
  if (v.is_number_integer()) {
    const double x = v.is_number_unsigned() ? static_cast<double>(v.get<std::uint64_t>())
                                            : static_cast<double>(v.get<std::int64_t>());
    if (std::abs(x) <= kLimit) return static_cast<int>(v.get<std::int64_t>());
    integral = true;
  } else if (v.is_number_float()) {
    const double x = v.get<double>();
    integral = std::isfinite(x) && x == std::floor(x);
    if (integral && std::abs(x) <= kLimit) return static_cast<int>(x);
  }
  if (integral)
    problem(path, describeJson(v) + " is outside the integers a scene may use (-1000000000..1000000000)");
  else
    problem(path, "expected an integer, got " + describeJson(v));
  return std::nullopt;
}

std::optional<double> JsonReader::number(const Json& v, const std::string& path) {
  if (v.is_number()) {
    const double x = v.get<double>();
    if (std::isfinite(x)) return x;
  }
  problem(path, "expected a number, got " + describeJson(v));
  return std::nullopt;
}

std::optional<bool> JsonReader::boolean(const Json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>();
  problem(path, "expected true or false, got " + describeJson(v));
  return std::nullopt;
}

std::optional<std::string> JsonReader::string(const Json& v, const std::string& path) {
  if (v.is_string()) return v.get<std::string>();
  problem(path, "expected a string, got " + describeJson(v));
  return std::nullopt;
}

std::optional<std::vector<double>> JsonReader::numbers(const Json& v, const std::string& path, std::size_t count) {
  bool good = v.is_array() && v.size() == count;
  for (std::size_t i = 0; good && i < count; ++i) good = v[i].is_number() && std::isfinite(v[i].get<double>());
  if (!good) {
    problem(path, "expected an array of " + std::to_string(count) + " numbers, got " +
                      (v.is_array() ? "an array of " + std::to_string(v.size()) +
                                          (v.size() == count ? " (not all finite numbers)" : "")
                                    : describeJson(v)));
    return std::nullopt;
  }
  std::vector<double> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = v[i].get<double>();
  return out;
}

std::optional<Eigen::Vector3d> JsonReader::vector3(const Json& v, const std::string& path) {
  const auto n = numbers(v, path, 3);
  if (!n) return std::nullopt;
  return Eigen::Vector3d((*n)[0], (*n)[1], (*n)[2]);
}

void JsonReader::unknownChoice(const std::string& path, const std::string& got, const std::vector<std::string>& names) {
  std::string message = "expected " + quotedList(names) + ", got " + describeJson(Json(got));
  if (auto hint = didYouMean(got, names)) message += " (did you mean \"" + *hint + "\"?)";
  problem(path, message);
}

std::string quotedList(const std::vector<std::string>& names, std::string_view lastJoin) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? std::string(lastJoin) : std::string(", ");
    out += "\"" + names[i] + "\"";
  }
  return out;
}

}  // namespace squashpose::scene
