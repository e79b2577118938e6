// Resolving the GL function table and the GL helpers (conformance/backends/opengl/gl_functions.h).
#include "conformance/backends/opengl/gl_functions.h"

#include <EGL/egl.h>

#include <algorithm>
#include <cctype>

namespace brdfgen::backends::opengl {

std::string Gl::load(bool isEs) {
  es = isEs;
#define BRDFGEN_GL_LOAD(type, name)                             \
  name = reinterpret_cast<type>(eglGetProcAddress("gl" #name)); \
  if (!name) return "gl" #name;
  BRDFGEN_GL_FUNCTIONS(BRDFGEN_GL_LOAD)
  if (es) {
    BRDFGEN_GL_ES_FUNCTIONS(BRDFGEN_GL_LOAD)
  } else {
    BRDFGEN_GL_DESKTOP_FUNCTIONS(BRDFGEN_GL_LOAD)
  }
#undef BRDFGEN_GL_LOAD
  return "";
}

bool Gl::loadEsTimer() {
#define BRDFGEN_GL_LOAD_EXT(type, name)                               \
  name = reinterpret_cast<type>(eglGetProcAddress("gl" #name "EXT")); \
  if (!name) return false;
  BRDFGEN_GL_ES_TIMER_FUNCTIONS(BRDFGEN_GL_LOAD_EXT)
#undef BRDFGEN_GL_LOAD_EXT
  return true;
}

bool hasExtension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error";
  }
}

std::string glString(const Gl& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace brdfgen::backends::opengl
