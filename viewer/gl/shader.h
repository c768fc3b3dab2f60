#pragma once
// A linked GLSL program. Compile and link errors are returned as text (the
// window shows them), never thrown from inside the frame loop.
#include <string>

#include "viewer/gl/gl_api.h"

namespace squashpose::viewer::gl {

class Program {
 public:
  Program() = default;
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  /// Builds from sources (geometry may be empty). Returns "" or the error log.
  std::string build(const char* vertex, const char* geometry, const char* fragment);
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const;
  void use() const;

 private:
  GLuint id_ = 0;
};

}  // namespace squashpose::viewer::gl
