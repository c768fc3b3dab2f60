#include "viewer/gl/frame_target.h"

namespace squashpose::viewer::gl {

using namespace sqgl;

FrameTarget::~FrameTarget() { release(); }

void FrameTarget::release() {
  if (!glDeleteFramebuffers) return;
  for (GLuint* f : {&msFbo_, &fbo_})
    if (*f) glDeleteFramebuffers(1, f), *f = 0;
  for (GLuint* r : {&msColour_, &msDepth_, &colour_, &depth_})
    if (*r) glDeleteRenderbuffers(1, r), *r = 0;
}

std::string FrameTarget::resize(int width, int height, int samples) {
  if (width == width_ && height == height_ && samples == samples_ && fbo_) return {};
  release();
  width_ = width;
  height_ = height;
  samples_ = samples > 1 ? samples : 0;
  auto makeFbo = [&](GLuint* fbo, GLuint* colour, GLuint* depth, int s) -> std::string {
    glGenFramebuffers(1, fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, *fbo);
    glGenRenderbuffers(1, colour);
    glBindRenderbuffer(GL_RENDERBUFFER, *colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *colour);
    glGenRenderbuffers(1, depth);
    glBindRenderbuffer(GL_RENDERBUFFER, *depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, *depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return "offscreen framebuffer incomplete (" + std::to_string(width) + "x" + std::to_string(height) + ", " +
             std::to_string(s) + " samples)";
    return {};
  };
  std::string err = makeFbo(&fbo_, &colour_, &depth_, 0);
  if (err.empty() && samples_) err = makeFbo(&msFbo_, &msColour_, &msDepth_, samples_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return err;
}

void FrameTarget::bindForDrawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ ? msFbo_ : fbo_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::resolve() const {
  if (!samples_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::blitToWindow(int windowWidth, int windowHeight) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, windowWidth, windowHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<std::uint8_t> FrameTarget::readPixels() const {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL's rows run bottom-up; images run top-down.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(rgba.begin() + y * row, rgba.begin() + (y + 1) * row, rgba.begin() + (height_ - 1 - y) * row);
  return rgba;
}

}  // namespace squashpose::viewer::gl
