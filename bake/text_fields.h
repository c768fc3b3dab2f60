#pragma once
// Text fields shared by the writers: file-safe names and CSV fields. Numbers
// are written by base/number_text.h.
#include <string>

namespace squashpose::bake {

/// `name` made safe for a file name: letters, digits, '-', '_' and '.' kept,
/// everything else becomes '_'. Empty input gives "layer".
std::string fileSafe(const std::string& name);

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);

}  // namespace squashpose::bake
