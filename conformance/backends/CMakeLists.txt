# Device backends. Each backend is one .cpp; the suite above sees only backend.h.
# The Vulkan backend is split by job in vulkan/ (vulkan_backend.cpp says which file does what),
# which the graphics path (vulkan_graphics.cpp) shares; the backend reads a kernel's SPIR-V
# facts with the generator's SPIRV-Tools parser (gen/spirv_facts.h).
add_library(brdfgen_backends STATIC
  vulkan_backend.cpp
  vulkan/buffer.cpp
  vulkan/colour_target.cpp
  vulkan/command_buffer.cpp
  vulkan/context.cpp
  vulkan/physical_device.cpp
  vulkan/pipeline_cache_file.cpp
  vulkan/render_pass.cpp
  vulkan/vk_core.cpp
  vulkan_graphics.cpp
  cpu_backend.cpp
  device_timeout.cpp
  wgsl/node_worker.cpp
  wgsl/naga.cpp
  wgsl/dawn_backend.cpp
  select.cpp)
target_include_directories(brdfgen_backends PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brdfgen_backends PUBLIC Vulkan::Vulkan fmt::fmt brdfgen_gen nlohmann_json::nlohmann_json)
# The WGSL worker (wgsl/worker.mjs) and its npm packages (package-lock.json, `npm ci` in
# .ci/setup) are found in the source tree, or under BRDFGEN_NODE_ROOT at run time.
target_compile_definitions(brdfgen_backends PRIVATE BRDFGEN_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# The GL backend resolves every GL function through eglGetProcAddress, so libEGL is all
# it calls. FindOpenGL only defines OpenGL::EGL (which drags in OpenGL::OpenGL) when
# libopengl-dev is there too; without it the backend is left out instead of failing.
# It is split by job in opengl/: gl_functions (the GL function table), egl_context (displays and
# their GL 4.5 and ES 3.2 contexts), program (compile and link, info logs), buffer_calls (buffers on
# either context), device_wait (the watchdog), fragment_program (GLSL ES's fragment check) and
# backend (the Backend and its compute programs).
if(OpenGL_EGL_FOUND AND TARGET OpenGL::EGL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/opengl/backend.cpp)
  target_sources(brdfgen_backends PRIVATE opengl/backend.cpp opengl/buffer_calls.cpp opengl/device_wait.cpp
                                          opengl/egl_context.cpp opengl/fragment_program.cpp
                                          opengl/gl_functions.cpp opengl/program.cpp)
  target_link_libraries(brdfgen_backends PUBLIC OpenGL::EGL)
  target_compile_definitions(brdfgen_backends PUBLIC BRDFGEN_HAVE_OPENGL=1)
endif()
