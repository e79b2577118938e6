// The GL entry points the OpenGL backend calls, resolved through eglGetProcAddress once a
// context is current (no loader library), with types and constants from Khronos' glcorearb.h;
// and the small GL helpers every part of the backend uses.
#pragma once
#include <GL/glcorearb.h>

#include <string>
#include <string_view>

namespace brdfgen::backends::opengl {

// The GL functions the backend calls on either context: in OpenGL 4.5 core and in OpenGL ES 3.2, so
// any conformant driver has them.
#define BRDFGEN_GL_FUNCTIONS(X)                            \
  X(PFNGLGETSTRINGPROC, GetString)                         \
  X(PFNGLGETERRORPROC, GetError)                           \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                     \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                 \
  X(PFNGLGETINTEGER64VPROC, GetInteger64v)                 \
  X(PFNGLCREATESHADERPROC, CreateShader)                   \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                   \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                 \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                     \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)           \
  X(PFNGLDELETESHADERPROC, DeleteShader)                   \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                 \
  X(PFNGLATTACHSHADERPROC, AttachShader)                   \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                     \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                   \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)         \
  X(PFNGLGETPROGRAMINTERFACEIVPROC, GetProgramInterfaceiv) \
  X(PFNGLGETPROGRAMRESOURCEIVPROC, GetProgramResourceiv)   \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                       \
  X(PFNGLPROGRAMUNIFORM1UIPROC, ProgramUniform1ui)         \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)             \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                 \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)             \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                 \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                 \
  X(PFNGLGETQUERYIVPROC, GetQueryiv)                       \
  X(PFNGLFENCESYNCPROC, FenceSync)                         \
  X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)               \
  X(PFNGLDELETESYNCPROC, DeleteSync)

// OpenGL 4.5 core only: direct state access on buffers and queries, and the core timer query.
#define BRDFGEN_GL_DESKTOP_FUNCTIONS(X)                        \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                     \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                 \
  X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData)           \
  X(PFNGLCLEARNAMEDBUFFERSUBDATAPROC, ClearNamedBufferSubData) \
  X(PFNGLGETNAMEDBUFFERSUBDATAPROC, GetNamedBufferSubData)     \
  X(PFNGLCREATEQUERIESPROC, CreateQueries)                     \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)                       \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

// OpenGL ES 3.2 only: buffers are edited through a binding (no direct state access) and read by
// mapping them (ES has no glGetBufferSubData).
#define BRDFGEN_GL_ES_FUNCTIONS(X)           \
  X(PFNGLGENBUFFERSPROC, GenBuffers)         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)         \
  X(PFNGLBUFFERDATAPROC, BufferData)         \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)   \
  X(PFNGLMAPBUFFERRANGEPROC, MapBufferRange) \
  X(PFNGLUNMAPBUFFERPROC, UnmapBuffer)       \
  X(PFNGLGENQUERIESPROC, GenQueries)         \
  BRDFGEN_GL_ES_GRAPHICS_FUNCTIONS(X)

// OpenGL ES 3.2 only, for GLSL ES's fragment check: textures, a framebuffer, a draw, a read-back.
#define BRDFGEN_GL_ES_GRAPHICS_FUNCTIONS(X)                  \
  X(PFNGLGENTEXTURESPROC, GenTextures)                       \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                 \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                       \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                   \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                         \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                   \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                   \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)         \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)               \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)               \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)         \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)               \
  X(PFNGLVIEWPORTPROC, Viewport)                             \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)         \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)                         \
  X(PFNGLUNIFORM1IPROC, Uniform1i)

// OpenGL ES's timer, GL_EXT_disjoint_timer_query: the core 4.5 functions' members, loaded from
// their EXT names where the context exposes the extension.
#define BRDFGEN_GL_ES_TIMER_FUNCTIONS(X) \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter) \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

struct Gl {
#define BRDFGEN_GL_MEMBER(type, name) type name = nullptr;
  BRDFGEN_GL_FUNCTIONS(BRDFGEN_GL_MEMBER)
  BRDFGEN_GL_DESKTOP_FUNCTIONS(BRDFGEN_GL_MEMBER)
  BRDFGEN_GL_ES_FUNCTIONS(BRDFGEN_GL_MEMBER)
#undef BRDFGEN_GL_MEMBER
  bool es = false;  // an OpenGL ES context: the ES functions are loaded, not the desktop ones

  // Loads the common functions and the context's own (`isEs`: ES 3.2's, else 4.5 core's).
  // Returns the first missing function's name, or "" when all resolved. GL function
  // pointers are only meaningful once a context is current.
  std::string load(bool isEs);
  // ES: loads GL_EXT_disjoint_timer_query's functions into QueryCounter and
  // GetQueryObjectui64v; false when the driver does not export them.
  bool loadEsTimer();
};

// GL_EXT_disjoint_timer_query's flag that the GPU's clock was disturbed (glcorearb.h has no ES enums).
constexpr GLenum kGpuDisjoint = 0x8FBB;  // GL_GPU_DISJOINT_EXT

// Whether the space-separated extension `list` names `name`; false for a null list.
bool hasExtension(const char* list, std::string_view name);
const char* glErrorName(GLenum e);
std::string glString(const Gl& gl, GLenum name);
std::string lower(std::string s);

}  // namespace brdfgen::backends::opengl
