# CTest's ConsumerProject: install brdfgen into a temporary prefix, then build the consumer
# project in this folder against it, as an engine would, and check what it produced:
#   cmake -DBRDFGEN_BINARY_DIR=... -DBRDFGEN_SOURCE_DIR=... -DWORK=... -DGENERATOR=... [-DVENDORED_BUILD=ON]
#         -P run_consumer.cmake
# - the install has the executable and the CMake package, and the installed brdfgen emits the
#   golden include byte for byte;
# - the consumer configures, builds its two includes and both shaders (glslangValidator),
#   its CHECK test passes, and a second build does nothing;
# - touching the scene file regenerates the scene include (and the shader using it) and
#   nothing else; reconfiguring with the same arguments regenerates nothing, with another
#   scene file (older than the include) regenerates it;
# - bad arguments stop configure naming the argument; a scene file with an error fails the
#   build with brdfgen's located one-line error;
# - vendored: add_subdirectory(brdfgen) configures (brdfgen::brdfgen an ALIAS, no brdfgen
#   tests); with VENDORED_BUILD=ON it also builds and runs there (label full: builds brdfgen).
cmake_minimum_required(VERSION 3.25)
set(consumer "${CMAKE_CURRENT_LIST_DIR}")

function(fail)
  string(JOIN "" msg ${ARGN})
  message(FATAL_ERROR "ConsumerProject: ${msg}")
endfunction()

# run(<name> <out-var> <command>...): runs it, fails on a non-zero exit, output in <out-var>.
function(run name var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    fail("${name} failed (${rc}):\n${out}")
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

# run_failing(<name> <out-var> <command>...): it must fail.
function(run_failing name var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc EQUAL 0)
    fail("${name} succeeded; it must fail:\n${out}")
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

function(expect_same a b what)
  file(READ "${a}" ta)
  file(READ "${b}" tb)
  if(NOT ta STREQUAL tb)
    fail("${what}: ${a} differs from ${b}")
  endif()
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    fail("${what}: no match for '${regex}' in:\n${text}")
  endif()
endfunction()

function(expect_no_match text regex what)
  if(text MATCHES "${regex}")
    fail("${what}: unexpected '${CMAKE_MATCH_0}' in:\n${text}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(prefix "${WORK}/prefix")
set(brdfgen "${prefix}/bin/brdfgen")

# 1. Install.
run("cmake --install" out "${CMAKE_COMMAND}" --install "${BRDFGEN_BINARY_DIR}" --prefix "${prefix}")
foreach(f bin/brdfgen lib/cmake/brdfgen/brdfgenConfig.cmake lib/cmake/brdfgen/brdfgenConfigVersion.cmake
          lib/cmake/brdfgen/brdfgenTargets.cmake lib/cmake/brdfgen/brdfgenFunctions.cmake
          share/doc/brdfgen/integration.md)
  if(NOT EXISTS "${prefix}/${f}")
    fail("the install has no ${f}")
  endif()
endforeach()
if(EXISTS "${prefix}/share/brdfgen/golden")
  fail("golden includes are not installed (docs/integration.md), yet ${prefix}/share/brdfgen/golden exists")
endif()
# The installed binary works from anywhere: templates are embedded.
execute_process(COMMAND "${brdfgen}" emit --preset lecture --lang glsl --precision fp32 -o "${WORK}/emitted.glsl"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("installed brdfgen emit failed (${rc}): ${err}")
endif()
expect_same("${WORK}/emitted.glsl" "${BRDFGEN_SOURCE_DIR}/golden/lecture.glsl.fp32.glsl" "installed emit")
run("brdfgen --help" help "${brdfgen}" check --help)
expect_match("${help}" "--junit" "check --help")

# 2. The consumer against the installed package.
configure_file("${BRDFGEN_SOURCE_DIR}/docs/examples/sun-dielectrics.toml" "${WORK}/scene.toml" COPYONLY)
set(build "${WORK}/build")
run("consumer configure" out "${CMAKE_COMMAND}" -S "${consumer}" -B "${build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DSCENE=${WORK}/scene.toml")
file(STRINGS "${build}/CMakeCache.txt" found REGEX "^brdfgen_DIR:")
if(NOT found STREQUAL "brdfgen_DIR:PATH=${prefix}/lib/cmake/brdfgen")
  fail("find_package found '${found}', not the temporary prefix ${prefix}")
endif()
run("consumer build" out "${CMAKE_COMMAND}" --build "${build}")
foreach(f brdf/lecture.glsl brdf/scene.hlsl brdf/scene.manifest.json lit.frag.spv lit.hlsl.spv)
  if(NOT EXISTS "${build}/${f}")
    fail("the consumer build did not produce ${f}:\n${out}")
  endif()
endforeach()
foreach(spv lit.frag.spv lit.hlsl.spv)
  file(READ "${build}/${spv}" magic LIMIT 4 HEX)
  if(NOT magic STREQUAL "03022307")
    fail("${spv} is not SPIR-V (starts with ${magic})")
  endif()
endforeach()
expect_same("${build}/brdf/lecture.glsl" "${BRDFGEN_SOURCE_DIR}/golden/lecture.glsl.fp32.glsl" "generated preset include")
run("emit --scene" scene_text "${brdfgen}" emit --scene "${WORK}/scene.toml" --lang hlsl --precision fp32)
file(READ "${build}/brdf/scene.hlsl" built_scene)
if(NOT built_scene STREQUAL scene_text)
  fail("the generated scene include differs from `brdfgen emit --scene`")
endif()
expect_match("${built_scene}" "brdf_shade" "scene include")
# CHECK: the generated preset include on a device, as a CTest test of the consumer; without a
# Vulkan device the whole test ends as skipped (SKIP_REGULAR_EXPRESSION), never as a pass.
run("brdfgen devices" devices "${brdfgen}" devices)
if(devices MATCHES "(^|\n)vulkan 0: ")
  run("consumer ctest" out "${CMAKE_CTEST_COMMAND}" --test-dir "${build}" --output-on-failure)
  expect_match("${out}" "brdfgen\\.check\\.shaders\\.lecture\\.glsl[^\n]*Passed" "consumer CHECK test")
  expect_match("${out}" "100% tests passed, 0 tests failed out of 1" "consumer ctest")
else()
  string(REGEX MATCH "vulkan: [^\n]*" no_vulkan "${devices}")
  set(skipped_check "the consumer's CHECK test needs a Vulkan device: ${no_vulkan}")
endif()

# 3. Up to date: nothing runs.
run("no-op build" out "${CMAKE_COMMAND}" --build "${build}")
expect_no_match("${out}" "brdfgen: generating|glslang: compiling" "second build")
run("reconfigure" out "${CMAKE_COMMAND}" "${build}")
run("build after reconfigure" out "${CMAKE_COMMAND}" --build "${build}")
expect_no_match("${out}" "brdfgen: generating|glslang: compiling" "build after a reconfigure with the same arguments")

# 4. Touch the scene: its include (and the shader using it) is rebuilt, nothing else.
file(TIMESTAMP "${build}/brdf/lecture.glsl" lecture_before "%s")
file(TIMESTAMP "${build}/lit.frag.spv" frag_before "%s")
execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)  # past the seconds of coarse file systems
file(TOUCH "${WORK}/scene.toml")
run("build after touching the scene" out "${CMAKE_COMMAND}" --build "${build}")
expect_match("${out}" "brdfgen: generating [^\n]*brdf/scene.hlsl" "build after touching the scene")
expect_match("${out}" "glslang: compiling lit.hlsl" "build after touching the scene")
expect_no_match("${out}" "brdfgen: generating [^\n]*lecture.glsl|glslang: compiling lit.frag" "build after touching the scene")
file(TIMESTAMP "${build}/brdf/lecture.glsl" lecture_after "%s")
file(TIMESTAMP "${build}/lit.frag.spv" frag_after "%s")
if(NOT lecture_before STREQUAL lecture_after OR NOT frag_before STREQUAL frag_after)
  fail("touching the scene rewrote the preset include or its shader")
endif()

# 5. Changing an argument regenerates: another scene file, older than the include (file(COPY)
#    keeps the example's time), so only the arguments stamp can tell a Makefile build.
file(COPY "${BRDFGEN_SOURCE_DIR}/docs/examples/metals-product.toml" DESTINATION "${WORK}/older")
file(TIMESTAMP "${WORK}/older/metals-product.toml" older_time "%s")
file(TIMESTAMP "${build}/brdf/scene.hlsl" scene_time "%s")
if(NOT older_time LESS scene_time)
  fail("file(COPY) did not keep the older time of metals-product.toml (${older_time} vs ${scene_time})")
endif()
run("reconfigure with another scene" out "${CMAKE_COMMAND}" "-DSCENE=${WORK}/older/metals-product.toml" "${build}")
run("build with another scene" out "${CMAKE_COMMAND}" --build "${build}")
expect_match("${out}" "brdfgen: generating [^\n]*brdf/scene.hlsl \\(scene [^\n]*metals-product.toml" "build with another scene")
expect_no_match("${out}" "brdfgen: generating [^\n]*lecture.glsl" "build with another scene")
run("emit metals-product" metals_text "${brdfgen}" emit --scene "${WORK}/older/metals-product.toml" --lang hlsl --precision fp32)
file(READ "${build}/brdf/scene.hlsl" built_scene)
if(NOT built_scene STREQUAL metals_text)
  fail("after changing SCENE the include is not metals-product.toml's")
endif()

# 6. Bad arguments stop configure naming the argument.
foreach(case_and_regex
        "no-output|OUTPUT is missing"
        "preset-and-scene|PRESET and SCENE contradict"
        "unknown-lang|LANG 'msl' is unknown"
        "check-scene|CHECK goes with PRESET or VARIANT")
  string(REPLACE "|" ";" pair "${case_and_regex}")
  list(GET pair 0 case)
  list(GET pair 1 regex)
  run_failing("configure with ${case}" out "${CMAKE_COMMAND}" -S "${consumer}" -B "${WORK}/bad-${case}"
              -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" "-DSCENE=${WORK}/scene.toml"
              "-DBRDFGEN_BAD_CASE=${case}")
  expect_match("${out}" "brdfgen_add_include\\(shaders\\): ${regex}" "configure with ${case}")
endforeach()

# 7. A scene file with an error fails the build with brdfgen's located one-line error.
file(WRITE "${WORK}/bad.toml" "preset = \"lecture\"\n[material]\nroughness = { min = 0.9, max = 0.1 }\n")
run("bad-scene configure" out "${CMAKE_COMMAND}" -S "${consumer}" -B "${WORK}/bad-scene" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DSCENE=${WORK}/bad.toml")
run_failing("bad-scene build" out "${CMAKE_COMMAND}" --build "${WORK}/bad-scene")
expect_match("${out}" "brdfgen: error: [^\n]*bad.toml:[0-9]+: [^\n]+" "bad-scene build")
if(EXISTS "${WORK}/bad-scene/brdf/scene.hlsl")
  fail("a bad scene left an include behind")
endif()

# 8. Vendored: add_subdirectory(brdfgen), no install.
set(vendored "${WORK}/vendored")
run("vendored configure" out "${CMAKE_COMMAND}" -S "${consumer}" -B "${vendored}" -G "${GENERATOR}"
    "-DBRDFGEN_VENDORED=${BRDFGEN_SOURCE_DIR}" "-DSCENE=${WORK}/scene.toml" ${VENDORED_ARGS})
if(EXISTS "${vendored}/brdfgen/conformance/tests")
  fail("vendored brdfgen configured its own test suite")
endif()
if(VENDORED_BUILD)
  run("vendored build" out "${CMAKE_COMMAND}" --build "${vendored}")
  expect_same("${vendored}/brdf/lecture.glsl" "${BRDFGEN_SOURCE_DIR}/golden/lecture.glsl.fp32.glsl" "vendored include")
  if(NOT EXISTS "${vendored}/lit.hlsl.spv")
    fail("the vendored build did not compile lit.hlsl")
  endif()
endif()
if(DEFINED skipped_check)
  message(STATUS "ConsumerProject: SKIPPED: everything else passed, but ${skipped_check}")
else()
  message(STATUS "ConsumerProject: all checks passed")
endif()
