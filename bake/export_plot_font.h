#pragma once
// A 5×7 bitmap font for the plot's labels: digits, upper-case letters (lower
// case is drawn as upper case) and the punctuation axis labels and names use.

namespace squashpose::bake::plotfont {

constexpr int kWidth = 5;
constexpr int kHeight = 7;

/// Seven rows, bit 4 the leftmost pixel; an unknown character gives a box.
const unsigned char* glyph(char c);

}  // namespace squashpose::bake::plotfont
