# The generator: the emitter, template sections, scenes and their specialization, the golden
# files, the pairwise set, safe output, the include front end, and the glslang / SPIRV-Tools
# wrapper. Above model/ (the variant key, terms and reference), below conformance/ and cli/.
file(GLOB_RECURSE BRDFGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${BRDFGEN_TEMPLATE_DIR}/*.tmpl)
set(BRDFGEN_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp)
add_custom_command(
  OUTPUT ${BRDFGEN_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DDIR=${BRDFGEN_TEMPLATE_DIR} -DOUT=${BRDFGEN_EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${BRDFGEN_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
          ${PROJECT_SOURCE_DIR}/model/template_forms.cmake
  COMMENT "Embedding shader templates")

add_library(brdfgen_gen STATIC
  compiler.cpp
  crash_location.cpp
  emitter.cpp
  wgsl_declarations.cpp
  sections.cpp
  golden.cpp
  comment.cpp
  include_file.cpp
  input_file.cpp
  io.cpp
  pairwise.cpp
  scene.cpp
  spirv_facts.cpp
  specialize.cpp
  specialize/expr.cpp
  specialize/lights.cpp
  specialize/manifest.cpp
  specialize/material.cpp
  ${BRDFGEN_EMBEDDED})
target_include_directories(brdfgen_gen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brdfgen_gen
  PUBLIC brdfgen_model fmt::fmt
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
# Scene files (gen/scene.cpp) and their manifests (gen/specialize.cpp).
target_link_libraries(brdfgen_gen PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
brdfgen_glslang_unit(${CMAKE_CURRENT_SOURCE_DIR}/compiler.cpp)
