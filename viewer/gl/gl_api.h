#pragma once
// A minimal OpenGL 3.3 core loader: the entry points the renderer uses, as
// function pointers in namespace sqgl, fetched through the window system's
// getProcAddress (GLFW's). No prototypes are declared globally, so nothing
// here clashes with libGL or with ImGui's own loader.
#include <GL/glcorearb.h>

#define SQUASHPOSE_GL_FUNCTIONS(X)                                             \
  X(PFNGLGETSTRINGPROC, glGetString)                                           \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv)                                       \
  X(PFNGLGETERRORPROC, glGetError)                                             \
  X(PFNGLVIEWPORTPROC, glViewport)                                             \
  X(PFNGLSCISSORPROC, glScissor)                                               \
  X(PFNGLCLEARCOLORPROC, glClearColor)                                         \
  X(PFNGLCLEARPROC, glClear)                                                   \
  X(PFNGLENABLEPROC, glEnable)                                                 \
  X(PFNGLDISABLEPROC, glDisable)                                               \
  X(PFNGLBLENDFUNCPROC, glBlendFunc)                                           \
  X(PFNGLDEPTHMASKPROC, glDepthMask)                                           \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc)                                           \
  X(PFNGLCULLFACEPROC, glCullFace)                                             \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset)                                   \
  X(PFNGLLINEWIDTHPROC, glLineWidth)                                           \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei)                                       \
  X(PFNGLREADPIXELSPROC, glReadPixels)                                         \
  X(PFNGLREADBUFFERPROC, glReadBuffer)                                         \
  X(PFNGLFINISHPROC, glFinish)                                                 \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays)                                         \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements)                                     \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                         \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                   \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                         \
  X(PFNGLBUFFERSUBDATAPROC, glBufferSubData)                                   \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                               \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                         \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                               \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)               \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray)             \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                       \
  X(PFNGLVERTEXATTRIB3FPROC, glVertexAttrib3f)                                 \
  X(PFNGLVERTEXATTRIB4FPROC, glVertexAttrib4f)                                 \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                     \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                                     \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                             \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                   \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                   \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                     \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation)                         \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                           \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                         \
  X(PFNGLUNIFORM1FPROC, glUniform1f)                                           \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                                           \
  X(PFNGLUNIFORM2FPROC, glUniform2f)                                           \
  X(PFNGLUNIFORM3FPROC, glUniform3f)                                           \
  X(PFNGLUNIFORM4FPROC, glUniform4f)                                           \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                             \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                         \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                 \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                             \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)                       \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)

namespace sqgl {

#define SQUASHPOSE_GL_DECLARE(type, name) extern type name;
SQUASHPOSE_GL_FUNCTIONS(SQUASHPOSE_GL_DECLARE)
#undef SQUASHPOSE_GL_DECLARE

using GetProcAddress = void* (*)(const char* name);

/// Loads every entry point with the current context. Returns the name of the
/// first one missing, or nullptr when all are there.
const char* loadFunctions(GetProcAddress getProcAddress);

/// True on a CPU rasteriser (Mesa llvmpipe, softpipe, swrast), where
/// multisampling costs several times the frame.
bool isSoftwareRenderer();

}  // namespace sqgl
