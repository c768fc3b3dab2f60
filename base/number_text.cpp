#include "base/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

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

}  // namespace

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
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

}  // namespace squashpose
