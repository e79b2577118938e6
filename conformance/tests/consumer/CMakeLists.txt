# A tiny engine build using brdfgen as an engine would (docs/integration.md): find the
# installed package (or, with -DBRDFGEN_VENDORED=<brdfgen source>, add_subdirectory it),
# generate two includes at build time — a preset and a scene — and compile a GLSL fragment
# shader and an HLSL pixel shader that #include them, with glslang's command-line compiler
# (the engine's shader toolchain, not brdfgen's). Driven by run_consumer.cmake (CTest).
cmake_minimum_required(VERSION 3.25)
if(BRDFGEN_VENDORED)
  project(brdfgen_consumer LANGUAGES CXX)   # brdfgen itself is C++
  add_subdirectory(${BRDFGEN_VENDORED} brdfgen)
else()
  project(brdfgen_consumer LANGUAGES NONE)  # only shaders: no compiler needed
  find_package(brdfgen 0.1 CONFIG REQUIRED)
endif()
find_program(GLSLANG glslangValidator REQUIRED)

set(SCENE "${CMAKE_CURRENT_SOURCE_DIR}/scene.toml" CACHE FILEPATH "the scene file of the scene include")

add_custom_target(shaders ALL)
brdfgen_add_include(shaders OUTPUT brdf/lecture.glsl PRESET lecture LANG glsl CHECK)
brdfgen_add_include(shaders OUTPUT brdf/scene.hlsl SCENE ${SCENE} LANG hlsl PRECISION fp32
                    MANIFEST brdf/scene.manifest.json)
if(BRDFGEN_BAD_CASE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bad_case.cmake)
endif()

# The engine's shader build: each shader depends on the include it uses, and finds it through
# the include path brdfgen_add_include gave the target.
set(incs "$<TARGET_PROPERTY:shaders,INCLUDE_DIRECTORIES>")
function(compile_shader src out include)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${out}
    COMMAND ${GLSLANG} -V ${ARGN} "-I$<JOIN:${incs},;-I>" -o ${CMAKE_CURRENT_BINARY_DIR}/${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${src}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${src} ${CMAKE_CURRENT_BINARY_DIR}/brdf/${include}
    COMMENT "glslang: compiling ${src}"
    COMMAND_EXPAND_LISTS VERBATIM)
  target_sources(shaders PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/${out})
endfunction()
compile_shader(lit.frag lit.frag.spv lecture.glsl -S frag)
compile_shader(lit.hlsl lit.hlsl.spv scene.hlsl -D -S frag -e main)

enable_testing()
