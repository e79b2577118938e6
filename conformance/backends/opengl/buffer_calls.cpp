// Buffers and queries on either GL context (conformance/backends/opengl/buffer_calls.h).
#include "conformance/backends/opengl/buffer_calls.h"

#include <algorithm>
#include <cstring>

namespace brdfgen::backends::opengl {
namespace {

// ES edits and reads a buffer through a binding point: the copy targets, which no draw or
// dispatch reads, so the indexed storage-buffer bindings of a program stay as they are.
constexpr GLenum kEditTarget = GL_COPY_WRITE_BUFFER;
constexpr GLenum kReadTarget = GL_COPY_READ_BUFFER;

}  // namespace

GLuint createBuffer(const Gl& gl) {
  GLuint id = 0;
  if (gl.es) {
    gl.GenBuffers(1, &id);
    gl.BindBuffer(kEditTarget, id);  // a name from glGenBuffers is a buffer once first bound
  } else {
    gl.CreateBuffers(1, &id);
  }
  return id;
}

void allocateBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes) {
  if (!gl.es) return gl.NamedBufferData(buffer, bytes, nullptr, GL_DYNAMIC_COPY);
  gl.BindBuffer(kEditTarget, buffer);
  gl.BufferData(kEditTarget, bytes, nullptr, GL_DYNAMIC_COPY);
}

void writeBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, const void* data) {
  if (!gl.es) return gl.NamedBufferSubData(buffer, 0, bytes, data);
  gl.BindBuffer(kEditTarget, buffer);
  gl.BufferSubData(kEditTarget, 0, bytes, data);
}

void fillBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, uint32_t word) {
  if (!gl.es) return gl.ClearNamedBufferSubData(buffer, GL_R32UI, 0, bytes, GL_RED_INTEGER, GL_UNSIGNED_INT, &word);
  gl.BindBuffer(kEditTarget, buffer);
  void* p = gl.MapBufferRange(kEditTarget, 0, bytes, GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
  if (!p) return;  // the GL error says why
  uint32_t* words = static_cast<uint32_t*>(p);
  std::fill(words, words + bytes / sizeof(uint32_t), word);
  gl.UnmapBuffer(kEditTarget);
}

void readBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, void* out) {
  if (!gl.es) return gl.GetNamedBufferSubData(buffer, 0, bytes, out);
  gl.BindBuffer(kReadTarget, buffer);
  const void* p = gl.MapBufferRange(kReadTarget, 0, bytes, GL_MAP_READ_BIT);
  if (!p) return;
  std::memcpy(out, p, static_cast<size_t>(bytes));
  gl.UnmapBuffer(kReadTarget);
}

void createTimestampQueries(const Gl& gl, GLsizei n, GLuint* queries) {
  // ES creates a query object when glQueryCounterEXT first uses the name.
  if (gl.es) return gl.GenQueries(n, queries);
  gl.CreateQueries(GL_TIMESTAMP, n, queries);
}

}  // namespace brdfgen::backends::opengl
