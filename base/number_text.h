#pragma once
// Numbers as text, two ways for the whole project. Files get the shortest form
// that reads back to exactly the same float / double (std::to_chars), whatever
// the locale, so the same values always give the same bytes. Messages and
// reports for people (errors, warnings, `squashpose inspect`) get
// readableNumber: four significant digits.
//
// The one rule for zero and for values that are not finite, in every file:
// -0 is written "0" (it reads back equal to 0, and a sign that only rounding
// produced would make equal shapes differ in bytes); NaN is "nan", infinities
// "inf" / "-inf". Writers that must refuse non-finite values check first.
#include <string>

namespace squashpose {

/// Appends `value` in its shortest round-trip form; -0 is written as 0 and a
/// non-finite value as "nan" / "inf" / "-inf".
void appendNumber(std::string& out, float value);
void appendNumber(std::string& out, double value);
void appendNumber(std::string& out, long long value);

/// The same as a string: numberText(0.1) == "0.1", numberText(1.0) == "1".
std::string numberText(double value);
std::string numberText(float value);

/// A number for a person to read: four significant digits, as printf's
/// "%.4g" writes them (0.04255, 1.489, 1e+08, -1). Not for files.
std::string readableNumber(double value);

/// Writes `value` at `out` and returns the end: the allocation-free form for
/// writers that fill a buffer. `out` must have room for kMaxFloatChars (a
/// float: "-1.17549435e-38" is the longest) or kMaxDoubleChars (a double:
/// "-2.2250738585072014e-308"); kMaxNumberChars holds either.
inline constexpr int kMaxFloatChars = 16;
inline constexpr int kMaxDoubleChars = 25;
inline constexpr int kMaxNumberChars = 32;
char* writeNumber(char* out, float value);
char* writeNumber(char* out, double value);

}  // namespace squashpose
