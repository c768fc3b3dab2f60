#include "base/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "base/text_quote.h"

namespace squashpose {

namespace {

template <typename T>
constexpr int kMaxChars = sizeof(T) == sizeof(float) ? kMaxFloatChars : kMaxDoubleChars;

template <typename T>
char* writeFloating(char* out, T value) {
  if (std::isnan(value)) return static_cast<char*>(std::memcpy(out, "nan", 3)) + 3;
  if (std::isinf(value)) {
    const char* text = value > 0 ? "inf" : "-inf";
    const std::size_t n = std::strlen(text);
    return static_cast<char*>(std::memcpy(out, text, n)) + n;
  }
  if (value == 0) value = 0;  // -0 and +0 print alike
  return std::to_chars(out, out + kMaxChars<T>, value).ptr;
}

template <typename T>
void appendFloating(std::string& out, T value) {
  char buffer[kMaxNumberChars];
  out.append(buffer, writeFloating(buffer, value));
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool equalsIgnoringCase(std::string_view text, std::string_view lower) {
  if (text.size() != lower.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((text[i] | 0x20) != lower[i]) return false;
  return true;
}

// The text after an optional sign, and whether the sign was '-'.
std::string_view withoutSign(std::string_view text, bool& negative) {
  negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  return text;
}

template <typename T>
std::optional<T> parseFloating(std::string_view text) {
  bool negative = false;
  const std::string_view body = withoutSign(text, negative);
  if (body.empty()) return std::nullopt;
  if (!isDigit(body[0]) && body[0] != '.') {
    T value;
    if (equalsIgnoringCase(body, "inf") || equalsIgnoringCase(body, "infinity"))
      value = std::numeric_limits<T>::infinity();
    else if (equalsIgnoringCase(body, "nan"))
      value = std::numeric_limits<T>::quiet_NaN();
    else
      return std::nullopt;
    return negative ? -value : value;
  }
  // from_chars rounds correctly and refuses what the type cannot hold; the
  // sign is ours, so "+-1" and "--1" never reach it.
  T value{};
  const char* end = body.data() + body.size();
  const auto result = std::from_chars(body.data(), end, value, std::chars_format::general);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return negative ? -value : value;
}

}  // namespace

std::optional<double> parseDouble(std::string_view text) { return parseFloating<double>(text); }
std::optional<float> parseFloat(std::string_view text) { return parseFloating<float>(text); }

std::optional<long long> parseInteger(std::string_view text) {
  bool negative = false;
  const std::string_view body = withoutSign(text, negative);
  if (body.empty() || !isDigit(body[0])) return std::nullopt;
  // from_chars takes the '-' itself, so the most negative value fits.
  const std::string_view digits = negative ? text : body;
  long long value = 0;
  const char* end = digits.data() + digits.size();
  const auto result = std::from_chars(digits.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<long long> parseInteger(std::string_view text, long long min, long long max) {
  const std::optional<long long> value = parseInteger(text);
  if (!value || *value < min || *value > max) return std::nullopt;
  return value;
}

std::optional<unsigned long long> parseUnsignedInteger(std::string_view text) {
  bool negative = false;
  const std::string_view body = withoutSign(text, negative);
  if (negative || body.empty() || !isDigit(body[0])) return std::nullopt;
  unsigned long long value = 0;
  const char* end = body.data() + body.size();
  const auto result = std::from_chars(body.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::string expectedNumber(std::string_view what, std::string_view text) {
  std::string message = "expected " + std::string(what) + ", got " + quotedToken(text);
  bool negative = false;
  const std::string_view body = withoutSign(text, negative);
  double value = 0;
  const char* end = body.data() + body.size();
  const auto result = std::from_chars(body.data(), end, value, std::chars_format::general);
  if (!body.empty() && (isDigit(body[0]) || body[0] == '.') && result.ec == std::errc::result_out_of_range &&
      result.ptr == end)
    message += " (out of range)";
  return message;
}

char* writeNumber(char* out, float value) { return writeFloating(out, value); }
char* writeNumber(char* out, double value) { return writeFloating(out, value); }

void appendNumber(std::string& out, float value) { appendFloating(out, value); }
void appendNumber(std::string& out, double value) { appendFloating(out, value); }

void appendNumber(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string numberText(double value) {
  std::string out;
  appendNumber(out, value);
  return out;
}

std::string numberText(float value) {
  std::string out;
  appendNumber(out, value);
  return out;
}

std::string readableNumber(double value) {
  if (value == 0) value = 0;  // "-0" is the same number to a person too
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

}  // namespace squashpose
