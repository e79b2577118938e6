# The generator library: variant keys, presets, the syntax table, the emitter, and the
# glslang / SPIRV-Tools wrapper.
file(GLOB_RECURSE BRDFGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${BRDFGEN_TEMPLATE_DIR}/*.tmpl)
set(BRDFGEN_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp)
add_custom_command(
  OUTPUT ${BRDFGEN_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DDIR=${BRDFGEN_TEMPLATE_DIR} -DOUT=${BRDFGEN_EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${BRDFGEN_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding shader templates")
# The term templates as C++ for the reference (conformance/reference/brdf_direct.h's Terms<real>):
# a term's body is written once, in its template.
set(BRDFGEN_REFERENCE_TERMS ${PROJECT_BINARY_DIR}/generated/conformance/reference/terms.inc)
add_custom_command(
  OUTPUT ${BRDFGEN_REFERENCE_TERMS}
  COMMAND ${CMAKE_COMMAND} -DDIR=${BRDFGEN_TEMPLATE_DIR} -DOUT=${BRDFGEN_REFERENCE_TERMS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_terms.cmake
  DEPENDS ${BRDFGEN_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/reference_terms.cmake
  COMMENT "Templates to C++ for the reference")

add_library(brdfgen_gen STATIC
  auto_clamp.cpp
  compiler.cpp
  emitter.cpp
  equivalence.cpp
  sections.cpp
  golden.cpp
  include_file.cpp
  io.cpp
  pairwise.cpp
  presets.cpp
  scene.cpp
  specialize.cpp
  specialize/expr.cpp
  specialize/lights.cpp
  specialize/manifest.cpp
  specialize/material.cpp
  syntax.cpp
  terms.cpp
  variant_key.cpp
  ${BRDFGEN_EMBEDDED}
  ${BRDFGEN_REFERENCE_TERMS})
target_include_directories(brdfgen_gen PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(brdfgen_gen
  PUBLIC fmt::fmt
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
# Scene files (gen/scene.cpp) and their manifests (gen/specialize.cpp).
target_link_libraries(brdfgen_gen PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
brdfgen_glslang_unit(${CMAKE_CURRENT_SOURCE_DIR}/compiler.cpp)
