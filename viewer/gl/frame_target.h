#pragma once
// The offscreen framebuffer every frame is drawn into (multisampled), then
// resolved: the window shows the resolved image, and --screenshot reads it, so
// a capture is the same pixels whether or not the window is mapped on screen.
#include <cstdint>
#include <string>
#include <vector>

#include "viewer/gl/gl_api.h"

namespace squashpose::viewer::gl {

class FrameTarget {
 public:
  ~FrameTarget();
  /// (Re)allocates for a size; samples 0 or 1 = no multisampling. Returns "" or an error.
  std::string resize(int width, int height, int samples);
  int width() const { return width_; }
  int height() const { return height_; }
  void bindForDrawing() const;
  /// Resolves the multisampled image into the readable one.
  void resolve() const;
  /// Copies the resolved image to the window's framebuffer.
  void blitToWindow(int windowWidth, int windowHeight) const;
  /// The resolved image, RGBA8, top row first.
  std::vector<std::uint8_t> readPixels() const;

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint msFbo_ = 0, msColour_ = 0, msDepth_ = 0;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace squashpose::viewer::gl
