cmake_minimum_required(VERSION 3.25)
project(brdfgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency is a Debian 12 package; a missing one names the package to install.
macro(brdfgen_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "brdfgen: ${pkg} not found; install it with: apt-get install ${debian}")
  endif()
endmacro()
brdfgen_require(glslang glslang-dev CONFIG)
brdfgen_require(SPIRV-Tools spirv-tools CONFIG)
brdfgen_require(SPIRV-Tools-opt spirv-tools CONFIG)
brdfgen_require(Vulkan libvulkan-dev)
brdfgen_require(fmt libfmt-dev CONFIG)
brdfgen_require(CLI11 libcli11-dev CONFIG)
brdfgen_require(nlohmann_json nlohmann-json3-dev CONFIG)
brdfgen_require(tomlplusplus libtomlplusplus-dev CONFIG)
brdfgen_require(GTest libgtest-dev CONFIG)
brdfgen_require(PNG libpng-dev)
find_package(benchmark CONFIG QUIET)   # optional: only the bench target needs it
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)  # optional: the opengl backend

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Templates are read at run time from the source tree by default (so edits show up
# without a rebuild) and can be overridden with BRDFGEN_TEMPLATES.
set(BRDFGEN_TEMPLATE_DIR "${CMAKE_SOURCE_DIR}/templates")
set(BRDFGEN_GOLDEN_DIR "${CMAKE_SOURCE_DIR}/golden")

add_subdirectory(gen)
add_subdirectory(conformance)
add_subdirectory(gen/cli)

enable_testing()
add_subdirectory(conformance/tests)
if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/conformance/bench/CMakeLists.txt)
  add_subdirectory(conformance/bench)
endif()
