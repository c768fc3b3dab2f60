#include "viewer/gl/shader.h"

#include <vector>

namespace squashpose::viewer::gl {

using namespace sqgl;

namespace {
std::string compile(GLenum type, const char* source, GLuint* out) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    return std::string("shader compile error: ") + log.data();
  }
  *out = s;
  return {};
}
}  // namespace

Program::~Program() {
  if (id_ && glDeleteProgram) glDeleteProgram(id_);
}

std::string Program::build(const char* vertex, const char* geometry, const char* fragment) {
  GLuint vs = 0, gs = 0, fs = 0;
  std::string err = compile(GL_VERTEX_SHADER, vertex, &vs);
  if (err.empty() && geometry) err = compile(GL_GEOMETRY_SHADER, geometry, &gs);
  if (err.empty()) err = compile(GL_FRAGMENT_SHADER, fragment, &fs);
  if (!err.empty()) {
    for (GLuint s : {vs, gs, fs})
      if (s) glDeleteShader(s);
    return err;
  }
  id_ = glCreateProgram();
  for (GLuint s : {vs, gs, fs})
    if (s) glAttachShader(id_, s);
  glLinkProgram(id_);
  for (GLuint s : {vs, gs, fs})
    if (s) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, '\0');
    glGetProgramInfoLog(id_, len, nullptr, log.data());
    return std::string("shader link error: ") + log.data();
  }
  return {};
}

GLint Program::uniform(const char* name) const { return glGetUniformLocation(id_, name); }
void Program::use() const { glUseProgram(id_); }

}  // namespace squashpose::viewer::gl
