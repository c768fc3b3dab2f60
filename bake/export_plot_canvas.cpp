#include "bake/export_plot_canvas.h"

#include <algorithm>
#include <cstdlib>

#include "bake/export_plot_font.h"

namespace squashpose::bake {

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), pixels_(std::size_t(width) * height * 3) {
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background[0];
    pixels_[i + 1] = background[1];
    pixels_[i + 2] = background[2];
  }
}

void Canvas::set(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::uint8_t* p = &pixels_[(std::size_t(y) * width_ + x) * 3];
  p[0] = colour[0];
  p[1] = colour[1];
  p[2] = colour[2];
}

void Canvas::fillRect(int x0, int y0, int x1, int y1, Rgb colour) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_ - 1);
  y1 = std::min(y1, height_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) set(x, y, colour);
}

void Canvas::rect(int x0, int y0, int x1, int y1, Rgb colour) {
  line(x0, y0, x1, y0, colour);
  line(x1, y0, x1, y1, colour);
  line(x1, y1, x0, y1, colour);
  line(x0, y1, x0, y0, colour);
}

void Canvas::line(int x0, int y0, int x1, int y1, Rgb colour, int width) {
  // Bresenham, stamping a width×width square at each step.
  const int lo = -(width - 1) / 2, hi = width / 2;
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    for (int oy = lo; oy <= hi; ++oy)
      for (int ox = lo; ox <= hi; ++ox) set(x0 + ox, y0 + oy, colour);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void Canvas::dashedVertical(int x, int y0, int y1, Rgb colour, int dash) {
  if (y0 > y1) std::swap(y0, y1);
  for (int y = y0; y <= y1; ++y)
    if (((y - y0) / dash) % 2 == 0) set(x, y, colour);
}

void Canvas::disc(int cx, int cy, int radius, Rgb colour) {
  for (int y = -radius; y <= radius; ++y)
    for (int x = -radius; x <= radius; ++x)
      if (x * x + y * y <= radius * radius + radius) set(cx + x, cy + y, colour);
}

void Canvas::text(int x, int y, const std::string& s, Rgb colour, int scale) {
  for (char c : s) {
    const unsigned char* rows = plotfont::glyph(c);
    for (int r = 0; r < plotfont::kHeight; ++r)
      for (int col = 0; col < plotfont::kWidth; ++col)
        if (rows[r] & (0x10 >> col))
          fillRect(x + col * scale, y + r * scale, x + (col + 1) * scale - 1, y + (r + 1) * scale - 1, colour);
    x += (plotfont::kWidth + 1) * scale;
  }
}

int Canvas::textWidth(const std::string& s, int scale) {
  return s.empty() ? 0 : static_cast<int>(s.size()) * (plotfont::kWidth + 1) * scale - scale;
}

int Canvas::textHeight(int scale) { return plotfont::kHeight * scale; }

}  // namespace squashpose::bake
