#include "viewer/gl/gl_api.h"

namespace sqgl {

#define SQUASHPOSE_GL_DEFINE(type, name) type name = nullptr;
SQUASHPOSE_GL_FUNCTIONS(SQUASHPOSE_GL_DEFINE)
#undef SQUASHPOSE_GL_DEFINE

const char* loadFunctions(GetProcAddress getProcAddress) {
#define SQUASHPOSE_GL_LOAD(type, name)                                   \
  name = reinterpret_cast<type>(getProcAddress(#name));                  \
  if (!name) return #name;
  SQUASHPOSE_GL_FUNCTIONS(SQUASHPOSE_GL_LOAD)
#undef SQUASHPOSE_GL_LOAD
  return nullptr;
}

}  // namespace sqgl
