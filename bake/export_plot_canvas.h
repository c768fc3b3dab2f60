#pragma once
// A tiny RGB rasteriser for the pose plot: lines of a given width, dashed
// vertical rules, filled discs and squares, rectangles and 5×7 text at an
// integer scale. Pixels outside the canvas are clipped; nothing allocates
// after construction. Integer-only rounding, so the same calls give the same
// pixels on every machine.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace squashpose::bake {

using Rgb = std::array<std::uint8_t, 3>;

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  ///< row-major RGB

  void set(int x, int y, Rgb colour);
  void fillRect(int x0, int y0, int x1, int y1, Rgb colour);  ///< inclusive corners
  void rect(int x0, int y0, int x1, int y1, Rgb colour);      ///< outline
  /// A line from (x0,y0) to (x1,y1), `width` pixels thick (square brush).
  void line(int x0, int y0, int x1, int y1, Rgb colour, int width = 1);
  /// A vertical rule at x from y0 to y1, `dash` pixels on and off.
  void dashedVertical(int x, int y0, int y1, Rgb colour, int dash = 4);
  void disc(int cx, int cy, int radius, Rgb colour);
  /// Text with its top-left corner at (x,y); each font pixel is scale×scale.
  void text(int x, int y, const std::string& s, Rgb colour, int scale = 1);
  static int textWidth(const std::string& s, int scale = 1);
  static int textHeight(int scale = 1);

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace squashpose::bake
