#include "viewer/gl/gl_api.h"

#include <string>

namespace sqgl {

#define SQUASHPOSE_GL_DEFINE(type, name) type name = nullptr;
SQUASHPOSE_GL_FUNCTIONS(SQUASHPOSE_GL_DEFINE)
#undef SQUASHPOSE_GL_DEFINE

const char* loadFunctions(GetProcAddress getProcAddress) {
#define SQUASHPOSE_GL_LOAD(type, name)                  \
  name = reinterpret_cast<type>(getProcAddress(#name)); \
  if (!name) return #name;
  SQUASHPOSE_GL_FUNCTIONS(SQUASHPOSE_GL_LOAD)
#undef SQUASHPOSE_GL_LOAD
  return nullptr;
}

bool isSoftwareRenderer() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!r) return false;
  const std::string name(r);
  return name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
         name.find("swrast") != std::string::npos;
}

}  // namespace sqgl
