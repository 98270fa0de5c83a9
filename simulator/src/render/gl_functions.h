#pragma once
/// A tiny loader for the OpenGL 3.3 core functions the renderer uses. The pointers come from the backend's
/// OSMesaGetProcAddress or eglGetProcAddress, never from linked gl* symbols: libOSMesa and GLVND's libOpenGL both
/// export gl* entry points, and calling through the loaded table keeps each context on its own implementation.

#include <GL/glcorearb.h>

#include <string>

namespace gvins::sim::render {

// GL 1.1 entry points: <GL/gl.h> (pulled in by <GL/osmesa.h>) defines GL_VERSION_1_1, which hides these
// typedefs in glcorearb.h, so they are spelled out here.
using GlDrawElementsFn = void(APIENTRYP)(GLenum mode, GLsizei count, GLenum type, const void* indices);
using GlGenTexturesFn = void(APIENTRYP)(GLsizei n, GLuint* textures);
using GlDeleteTexturesFn = void(APIENTRYP)(GLsizei n, const GLuint* textures);
using GlBindTextureFn = void(APIENTRYP)(GLenum target, GLuint texture);

// X-macro list: (type of the pointer, name without the "gl" prefix).
#define GVINS_GL_FUNCTIONS(X)                                          \
  X(PFNGLGETSTRINGPROC, GetString)                                     \
  X(PFNGLGETERRORPROC, GetError)                                       \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                                       \
  X(PFNGLSCISSORPROC, Scissor)                                         \
  X(PFNGLCLEARPROC, Clear)                                             \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                   \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                             \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv)                           \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                   \
  X(PFNGLENABLEPROC, Enable)                                           \
  X(PFNGLDISABLEPROC, Disable)                                         \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                     \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                     \
  X(PFNGLFINISHPROC, Finish)                                           \
  X(PFNGLFLUSHPROC, Flush)                                             \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                 \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                   \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                   \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                         \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                   \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                         \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)         \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)           \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                 \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                       \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                 \
  X(PFNGLCREATESHADERPROC, CreateShader)                               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                               \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                               \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                             \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                 \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                             \
  X(PFNGLATTACHSHADERPROC, AttachShader)                               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                 \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                               \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                   \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                   \
  X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation)               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                   \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                     \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                   \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                     \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                     \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                     \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                   \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                       \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                         \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                   \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                         \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                   \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                             \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                   \
  X(PFNGLBUFFERDATAPROC, BufferData)                                   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                 \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)         \
  X(GlDrawElementsFn, DrawElements)                               \
  X(GlGenTexturesFn, GenTextures)                                 \
  X(GlDeleteTexturesFn, DeleteTextures)                           \
  X(GlBindTextureFn, BindTexture)                                 \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                             \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                   \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                             \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

/// The loaded GL 3.3 core entry points of one context; call as gl.Clear(...).
struct GlFunctions {
#define GVINS_GL_DECLARE(type, name) type name = nullptr;
  GVINS_GL_FUNCTIONS(GVINS_GL_DECLARE)
#undef GVINS_GL_DECLARE

  /// Resolves every entry point with `get_proc` (the backend's loader). Throws InputError naming the first
  /// function that cannot be resolved and the backend.
  void load(void* (*get_proc)(const char* name), const std::string& backend_name);
};

}  // namespace gvins::sim::render
