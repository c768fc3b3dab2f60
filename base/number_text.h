#pragma once
// Numbers as text, two ways for the whole project. Files get the shortest form
// that reads back to exactly the same float / double (std::to_chars), whatever
// the locale, so the same values always give the same bytes. Messages and
// reports for people (errors, warnings, `squashpose inspect`) get
// readableNumber: four significant digits.
//
// Reading goes the other way through one grammar, the same for every file and
// every option (OBJ, OFF, PLY, samples and limit CSVs, point files, command
// arguments), so a number one reader takes no other refuses:
//
//   number   = [sign] (digits ["." [digits]] | "." digits) [exponent]
//            | [sign] ("inf" | "infinity" | "nan")       any letter case
//   integer  = [sign] digits
//   sign     = "+" | "-"          exponent = ("e" | "E") [sign] digits
//
// Decimal only: no hexadecimal ("0x1p3"), no "nan(...)", no blanks inside or
// around (callers split tokens first), no thousands separators. A number is
// rounded to the nearest float or double, subnormals included; a magnitude the
// type cannot hold (over about 1.8e308 for a double, 3.4e38 for a float, or so
// small that it would round to zero) is refused as out of range, never read as
// inf or 0. "-0" reads as -0 (its sign goes when written). Each caller decides
// whether nan / inf are acceptable values (a coordinate is not; a golden row
// may be, so that a comparison can report it).
//
// The one rule for zero and for values that are not finite, in every file:
// -0 is written "0" (it reads back equal to 0, and a sign that only rounding
// produced would make equal shapes differ in bytes); NaN is "nan", infinities
// "inf" / "-inf". Writers that must refuse non-finite values check first.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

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

/// `text` whole as a number of the grammar above, or nothing when it is not one
/// (or is out of the type's range).
std::optional<double> parseDouble(std::string_view text);
std::optional<float> parseFloat(std::string_view text);
/// `text` whole as an integer of the grammar above, or nothing (also when it
/// does not fit a long long).
std::optional<long long> parseInteger(std::string_view text);
/// parseInteger within [min, max], or nothing.
std::optional<long long> parseInteger(std::string_view text, long long min, long long max);
/// An integer of the grammar without a '-' (a seed, a count), up to 2^64 - 1.
std::optional<unsigned long long> parseUnsignedInteger(std::string_view text);

/// The one wording of a refused number: "expected WHAT, got 'TEXT'", with
/// TEXT quoted by quotedToken (text_quote.h) and " (out of range)" added when
/// `text` has the grammar but not a value the reader could hold. `what` says
/// what the place takes: "a number", "an integer 1..64", "a number >= 0".
std::string expectedNumber(std::string_view what, std::string_view text);

}  // namespace squashpose
