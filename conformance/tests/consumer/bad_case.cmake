# Bad arguments to brdfgen_add_include, one per BRDFGEN_BAD_CASE (run_consumer.cmake expects
# configure to stop with a message naming the argument).
if(BRDFGEN_BAD_CASE STREQUAL "no-output")
  brdfgen_add_include(shaders PRESET lecture LANG glsl)
elseif(BRDFGEN_BAD_CASE STREQUAL "preset-and-scene")
  brdfgen_add_include(shaders OUTPUT brdf/both.glsl PRESET lecture SCENE ${SCENE} LANG glsl)
elseif(BRDFGEN_BAD_CASE STREQUAL "unknown-lang")
  brdfgen_add_include(shaders OUTPUT brdf/metal.msl PRESET lecture LANG msl)
elseif(BRDFGEN_BAD_CASE STREQUAL "check-scene")
  brdfgen_add_include(shaders OUTPUT brdf/checked.glsl SCENE ${SCENE} LANG glsl CHECK)
else()
  message(FATAL_ERROR "bad_case.cmake: unknown BRDFGEN_BAD_CASE '${BRDFGEN_BAD_CASE}'")
endif()
