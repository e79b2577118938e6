// The backend's buffer and query calls spelled once for both contexts: OpenGL 4.5 core's direct
// state access, or OpenGL ES 3.2's bind-then-edit, where a buffer is read by mapping it (ES has
// neither glGetBufferSubData nor glClearBufferSubData). Errors are left in glGetError.
#pragma once
#include <cstdint>

#include "conformance/backends/opengl/gl_functions.h"

namespace brdfgen::backends::opengl {

GLuint createBuffer(const Gl& gl);
void allocateBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes);  // contents undefined
void writeBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, const void* data);
void fillBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, uint32_t word);  // every 32-bit word
void readBuffer(const Gl& gl, GLuint buffer, GLsizeiptr bytes, void* out);
void createTimestampQueries(const Gl& gl, GLsizei n, GLuint* queries);

}  // namespace brdfgen::backends::opengl
