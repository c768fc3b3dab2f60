#include "scene/json_format.h"

#include <cmath>
#include <cstdint>

namespace squashpose::scene {
namespace {

constexpr std::size_t kWidth = 100;  // an inline form longer than this is expanded

int depth(const Json& v) {
  if (!v.is_structured()) return 0;
  int d = 0;
  for (const auto& child : v) d = std::max(d, depth(child));
  return d + 1;
}

std::string scalar(const Json& v) {
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<std::int64_t>(x));
  }
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string inlineForm(const Json& v) {
  if (!v.is_structured()) return scalar(v);
  std::string out(1, v.is_object() ? '{' : '[');
  bool first = true;
  if (v.is_object()) {
    for (const auto& [key, child] : v.items()) {
      out += (first ? "" : ", ") + Json(key).dump() + ": " + inlineForm(child);
      first = false;
    }
  } else {
    for (const auto& child : v) {
      out += (first ? "" : ", ") + inlineForm(child);
      first = false;
    }
  }
  return out + (v.is_object() ? '}' : ']');
}

void emit(const Json& v, std::size_t indent, bool forceExpand, std::string& out) {
  if (!v.is_structured() || v.empty()) {
    out += inlineForm(v);
    return;
  }
  if (!forceExpand && depth(v) <= 2) {
    const std::string one = inlineForm(v);
    if (indent + one.size() <= kWidth) {
      out += one;
      return;
    }
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  if (v.is_object()) {
    for (const auto& [key, child] : v.items()) {
      out += pad + Json(key).dump() + ": ";
      emit(child, indent + 2, false, out);
      out += ++i < v.size() ? ",\n" : "\n";
    }
  } else {
    for (const auto& child : v) {
      out += pad;
      emit(child, indent + 2, false, out);
      out += ++i < v.size() ? ",\n" : "\n";
    }
  }
  out += std::string(indent, ' ') + (v.is_object() ? "}" : "]");
}

}  // namespace

std::string formatJson(const Json& doc) {
  std::string out;
  emit(doc, 0, true, out);
  return out + "\n";
}

}  // namespace squashpose::scene
