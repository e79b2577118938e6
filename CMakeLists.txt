cmake_minimum_required(VERSION 3.25)
project(brdfgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Vendored (add_subdirectory(brdfgen) in an engine's tree) brdfgen builds only the CLI; its own
# test suite and benchmark are for brdfgen's developers (docs/integration.md).
option(BRDFGEN_BUILD_TESTS "build brdfgen's test suite and benchmark" ${PROJECT_IS_TOP_LEVEL})

# Every dependency is a Debian 12 package; a missing one names the package to install.
macro(brdfgen_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "brdfgen: ${pkg} not found; install it with: apt-get install ${debian}")
  endif()
endmacro()
# Debian 12's glslang config links Threads::Threads without finding it (GTest's config did it for
# us, which a vendored brdfgen without its tests does not load).
find_package(Threads REQUIRED)
brdfgen_require(glslang glslang-dev CONFIG)
brdfgen_require(SPIRV-Tools spirv-tools CONFIG)
brdfgen_require(SPIRV-Tools-opt spirv-tools CONFIG)
brdfgen_require(Vulkan libvulkan-dev)
brdfgen_require(fmt libfmt-dev CONFIG)
brdfgen_require(CLI11 libcli11-dev CONFIG)
brdfgen_require(nlohmann_json nlohmann-json3-dev CONFIG)
brdfgen_require(tomlplusplus libtomlplusplus-dev CONFIG)
brdfgen_require(PNG libpng-dev)
if(BRDFGEN_BUILD_TESTS)
  brdfgen_require(GTest libgtest-dev CONFIG)
  find_package(benchmark CONFIG QUIET)   # optional: only the bench target needs it
endif()
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)  # optional: the opengl backend

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizers (`-DBRDFGEN_SANITIZE=address,undefined`, docs/fuzzing.md; `.ci/sanitize` builds
# and runs the CLI and non-device suites with them). UBSan's vptr check needs RTTI for the
# classes it sees, and Debian's glslang is built without it, so the units that include
# glslang's headers (BRDFGEN_GLSLANG_UNITS) drop vptr; everything else keeps every check.
set(BRDFGEN_SANITIZE "" CACHE STRING "build with these sanitizers, e.g. address,undefined")
if(BRDFGEN_SANITIZE)
  add_compile_options(-fsanitize=${BRDFGEN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${BRDFGEN_SANITIZE})
endif()
function(brdfgen_glslang_unit)
  if(BRDFGEN_SANITIZE MATCHES "undefined")
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endif()
endfunction()

# The templates are embedded into the binary at build time (gen/embed_templates.cmake; an edit
# to a template rebuilds it), so an installed brdfgen needs no source tree.
set(BRDFGEN_TEMPLATE_DIR "${PROJECT_SOURCE_DIR}/templates")
set(BRDFGEN_GOLDEN_DIR "${PROJECT_SOURCE_DIR}/golden")

add_subdirectory(model)
add_subdirectory(gen)
add_subdirectory(conformance)
add_subdirectory(cli)

# brdfgen::brdfgen and brdfgen_add_include(), as find_package(brdfgen) gives them, for a
# vendored brdfgen too (cmake/brdfgenFunctions.cmake); install rules and the .deb (cmake/install.cmake).
add_executable(brdfgen::brdfgen ALIAS brdfgen)
include(${PROJECT_SOURCE_DIR}/cmake/brdfgenFunctions.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)

if(BRDFGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(conformance/tests)
  # libFuzzer targets (fuzz/, docs/fuzzing.md): built, and run briefly by CTest, when the
  # compiler is clang (libFuzzer is clang's); with another compiler they are not registered.
  add_subdirectory(fuzz)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/conformance/bench/CMakeLists.txt)
    add_subdirectory(conformance/bench)
  endif()
endif()
