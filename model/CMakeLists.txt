# The bottom layer: what the generator and the checker share. The variant key and its presets,
# the one table of terms (terms.def) and its plan, the template vocabulary (vocabulary.def) and
# its spelling (syntax), the equivalent spellings, clamp=auto's derivation, and the reference
# model (math.h, format.h, interval.h and interval/, its lanes form lanes/, brdf_direct.h,
# brdf_shade.h) whose term bodies are the templates themselves.
# It includes nothing from gen/, conformance/ or cli/ (the Layering test checks it).
file(GLOB_RECURSE BRDFGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${BRDFGEN_TEMPLATE_DIR}/*.tmpl)
# The term templates as C++ for the reference (brdf_direct.h's Terms<real>): a term's body is
# written once, in its template.
set(BRDFGEN_REFERENCE_TERMS ${PROJECT_BINARY_DIR}/generated/model/terms.inc)
add_custom_command(
  OUTPUT ${BRDFGEN_REFERENCE_TERMS}
  COMMAND ${CMAKE_COMMAND} -DDIR=${BRDFGEN_TEMPLATE_DIR} -DOUT=${BRDFGEN_REFERENCE_TERMS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_terms.cmake
  DEPENDS ${BRDFGEN_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/reference_terms.cmake
          ${PROJECT_SOURCE_DIR}/model/template_forms.cmake
  COMMENT "Templates to C++ for the reference")

add_library(brdfgen_model STATIC
  auto_clamp.cpp
  equivalence.cpp
  presets.cpp
  syntax.cpp
  terms.cpp
  variant_key.cpp
  vocabulary.cpp
  ${BRDFGEN_REFERENCE_TERMS})
target_include_directories(brdfgen_model PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(brdfgen_model PUBLIC fmt::fmt)
