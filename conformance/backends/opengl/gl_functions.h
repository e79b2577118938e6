// The GL entry points the OpenGL backend calls, resolved through eglGetProcAddress once a
// context is current (no loader library), with types and constants from Khronos' glcorearb.h;
// and the small GL helpers every part of the backend uses.
#pragma once
#include <GL/glcorearb.h>

#include <string>
#include <string_view>

namespace brdfgen::backends::opengl {

// Every GL function the backend calls. Core 4.5 only, so any conformant driver has them.
#define BRDFGEN_GL_FUNCTIONS(X)                                \
  X(PFNGLGETSTRINGPROC, GetString)                             \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                     \
  X(PFNGLGETINTEGER64VPROC, GetInteger64v)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLGETPROGRAMINTERFACEIVPROC, GetProgramInterfaceiv)     \
  X(PFNGLGETPROGRAMRESOURCEIVPROC, GetProgramResourceiv)       \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLPROGRAMUNIFORM1UIPROC, ProgramUniform1ui)             \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                     \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                 \
  X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData)           \
  X(PFNGLCLEARNAMEDBUFFERSUBDATAPROC, ClearNamedBufferSubData) \
  X(PFNGLGETNAMEDBUFFERSUBDATAPROC, GetNamedBufferSubData)     \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                 \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                     \
  X(PFNGLCREATEQUERIESPROC, CreateQueries)                     \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                     \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)                       \
  X(PFNGLGETQUERYIVPROC, GetQueryiv)                           \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)         \
  X(PFNGLFENCESYNCPROC, FenceSync)                             \
  X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)                   \
  X(PFNGLDELETESYNCPROC, DeleteSync)

struct Gl {
#define BRDFGEN_GL_MEMBER(type, name) type name = nullptr;
  BRDFGEN_GL_FUNCTIONS(BRDFGEN_GL_MEMBER)
#undef BRDFGEN_GL_MEMBER
  // Returns the first missing function's name, or "" when all resolved. GL function
  // pointers are only meaningful once a context is current.
  std::string load();
};

// Whether the space-separated extension `list` names `name`; false for a null list.
bool hasExtension(const char* list, std::string_view name);
const char* glErrorName(GLenum e);
std::string glString(const Gl& gl, GLenum name);
std::string lower(std::string s);

}  // namespace brdfgen::backends::opengl
