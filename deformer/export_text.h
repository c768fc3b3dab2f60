#pragma once
// Number formatting shared by the text exporters (OBJ, CSV). Every number is
// written in the shortest form that reads back to the same float / double, so
// the same values always give the same bytes, whatever the locale.
#include <string>

namespace squashpose::deformer {

/// Appends `value` in its shortest round-trip form; -0 is written as 0 and a
/// non-finite value as "nan" / "inf" / "-inf" (never produced by the rig).
void appendNumber(std::string& out, float value);
void appendNumber(std::string& out, double value);
void appendNumber(std::string& out, long long value);

/// `name` made safe for a file name: letters, digits, '-', '_' and '.' kept,
/// everything else becomes '_'. Empty input gives "layer".
std::string fileSafe(const std::string& name);

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);

}  // namespace squashpose::deformer
