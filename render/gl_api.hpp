#pragma once
// The OpenGL 3.3 core functions the renderer calls, loaded through the context's get-proc-address
// function (OSMesaGetProcAddress, eglGetProcAddress, ...), so that no GL library is linked directly.
// Prototypes only for decltype (nothing here calls or links them).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

namespace sievelab::render {

using GetProc = void* (*)(const char* name);

struct GlApi {
#define SIEVELAB_GL_FUNCTIONS(X)                                                                            \
  X(Clear) X(ClearColor) X(Viewport)                \
  X(Enable) X(Disable) X(CullFace)                   \
  X(DepthFunc) X(ReadPixels) X(PixelStorei) \
  X(GetError) X(GetString) X(Finish)               \
  X(DrawArrays) X(LineWidth)                                       \
  X(CreateShader) X(ShaderSource)                            \
  X(CompileShader) X(GetShaderiv)                            \
  X(GetShaderInfoLog) X(DeleteShader)                    \
  X(CreateProgram) X(AttachShader)                          \
  X(LinkProgram) X(GetProgramiv)                              \
  X(GetProgramInfoLog) X(UseProgram)                      \
  X(DeleteProgram) X(GetUniformLocation)              \
  X(UniformMatrix4fv) X(Uniform4f)                          \
  X(Uniform3f) X(Uniform1i) X(Uniform1f)        \
  X(GenVertexArrays) X(BindVertexArray)                \
  X(DeleteVertexArrays) X(GenBuffers)                    \
  X(BindBuffer) X(BufferData)                                    \
  X(DeleteBuffers) X(EnableVertexAttribArray)     \
  X(VertexAttribPointer) X(VertexAttribDivisor) \
  X(DrawArraysInstanced)
#define SIEVELAB_GL_MEMBER(name) decltype(&gl##name) name = nullptr;
  SIEVELAB_GL_FUNCTIONS(SIEVELAB_GL_MEMBER)
#undef SIEVELAB_GL_MEMBER

  // Throws std::runtime_error naming the first function the implementation does not provide.
  void load(GetProc get);
};

}  // namespace sievelab::render
