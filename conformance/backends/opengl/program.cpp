// Compiling and linking a kernel's GLSL on the GL driver, and its info logs
// (conformance/backends/opengl/program.h).
#include "conformance/backends/opengl/program.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "model/error.h"

namespace brdfgen::backends::opengl {
namespace {

// Mesa's "S:LINE(COL): error: message" where LINE (or S) comes from the #line directives
// around the kernel's include (conformance/kernel/kernel.cpp, backend.h's kPastedLineBase): "FILE:LINE: message". Empty when the
// first error is in the kernel itself or the log has another form.
std::string locatedError(std::string_view log, const std::vector<std::string>& names) {
  const size_t at = log.find("error:");
  if (at == std::string_view::npos) return "";
  size_t begin = log.rfind('\n', at);
  begin = begin == std::string_view::npos ? 0 : begin + 1;
  size_t end = log.find('\n', at);
  std::string_view line = log.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
  unsigned source = 0, number = 0;
  size_t i = 0;
  auto digits = [&](unsigned& v) {
    const size_t s0 = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) v = v * 10 + (line[i++] - '0');
    return i > s0;
  };
  if (!digits(source) || i >= line.size() || line[i++] != ':' || !digits(number)) return "";
  if (source == 0) {
    source = number / kPastedLineBase;
    number %= kPastedLineBase;
  }
  if (source == 0 || source >= names.size()) return "";
  size_t msg = line.find("error:") + 6;
  while (msg < line.size() && line[msg] == ' ') ++msg;
  std::string text(line.substr(msg));
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return names[source] + ":" + std::to_string(number) + ": " + text;
}

// Info logs are multi-line and the CLI prints errors on one line: keep the first few
// non-empty lines, joined, and cap the length.
std::string condenseLog(std::string_view log) {
  std::string out;
  int lines = 0;
  while (!log.empty() && lines < 3) {
    size_t end = log.find('\n');
    std::string_view line = log.substr(0, end);
    log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
    auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!line.empty() && blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    if (line.empty()) continue;
    if (!out.empty()) out += " | ";
    out += line;
    ++lines;
  }
  for (char& c : out)
    if (c == '\r' || c == '\t') c = ' ';
  if (out.size() > 400) out = out.substr(0, 397) + "...";
  return out.empty() ? "(empty info log)" : out;
}

template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::max(length, 1), '\0');
  GLsizei written = 0;
  getLog(object, static_cast<GLsizei>(log.size()), &written, log.data());
  log.resize(std::clamp<GLsizei>(written, 0, static_cast<GLsizei>(log.size())));
  return log;
}

}  // namespace

bool isGlslEs(std::string_view glsl) {
  const size_t at = glsl.find("#version");
  if (at == std::string_view::npos) return false;
  std::string_view line = glsl.substr(at, glsl.find('\n', at) - at);
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.remove_suffix(1);
  return line.ends_with(" es") || line.ends_with("\tes");
}

namespace {

// One stage compiled; on failure UserError, located at the include's line where the log names one.
GLuint compileStage(const Context& ctx, GLenum stage, std::string_view text, const KernelSource& kernel) {
  const Gl& gl = ctx.gl;
  const GLuint shader = gl.CreateShader(stage);
  const char* source = text.data();
  const GLint length = static_cast<GLint>(text.size());
  gl.ShaderSource(shader, 1, &source, &length);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = infoLog(shader, gl.GetShaderiv, gl.GetShaderInfoLog);
    gl.DeleteShader(shader);
    if (std::string located = locatedError(log, kernel.sourceNames); !located.empty())
      throw UserError(located + " (OpenGL '" + ctx.info.name + "')");
    throw UserError(
        fmt::format("kernel '{}' does not compile on OpenGL '{}': {}", kernel.label, ctx.info.name, condenseLog(log)));
  }
  return shader;
}

GLuint link(const Context& ctx, std::initializer_list<GLuint> shaders, const KernelSource& kernel) {
  const Gl& gl = ctx.gl;
  const GLuint program = gl.CreateProgram();
  for (GLuint shader : shaders) gl.AttachShader(program, shader);
  gl.LinkProgram(program);
  for (GLuint shader : shaders) gl.DeleteShader(shader);  // flagged only; the program keeps it while attached
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::string log = infoLog(program, gl.GetProgramiv, gl.GetProgramInfoLog);
    gl.DeleteProgram(program);
    throw UserError(
        fmt::format("kernel '{}' does not link on OpenGL '{}': {}", kernel.label, ctx.info.name, condenseLog(log)));
  }
  return program;
}

}  // namespace

GLuint compileAndLink(const Context& ctx, const KernelSource& kernel) {
  return link(ctx, {compileStage(ctx, GL_COMPUTE_SHADER, kernel.glsl, kernel)}, kernel);
}

GLuint compileAndLinkGraphics(const Context& ctx, const char* vertex, const KernelSource& kernel) {
  const GLuint vs = compileStage(ctx, GL_VERTEX_SHADER, vertex, kernel);
  GLuint fs = 0;
  try {
    fs = compileStage(ctx, GL_FRAGMENT_SHADER, kernel.glsl, kernel);
  } catch (...) {
    ctx.gl.DeleteShader(vs);
    throw;
  }
  return link(ctx, {vs, fs}, kernel);
}

std::pair<bool, bool> abiUniforms(const Context& ctx, GLuint program, const std::string& label) {
  const Gl& gl = ctx.gl;
  bool live[2] = {false, false};
  GLint uniforms = 0;
  gl.GetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &uniforms);
  for (GLint i = 0; i < uniforms; ++i) {
    const GLenum props[2] = {GL_LOCATION, GL_TYPE};
    GLint values[2] = {-1, 0};
    gl.GetProgramResourceiv(program, GL_UNIFORM, static_cast<GLuint>(i), 2, props, 2, nullptr, values);
    if (values[0] != 0 && values[0] != 1) continue;
    if (values[1] != GL_UNSIGNED_INT)
      throw UserError(fmt::format("kernel '{}': the uniform at location {} must be 'uint {}' (the GL kernel ABI)",
                                  label, values[0], values[0] == 0 ? "count" : "seed"));
    live[values[0]] = true;
  }
  return {live[0], live[1]};
}

}  // namespace brdfgen::backends::opengl
