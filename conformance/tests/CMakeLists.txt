# One GoogleTest binary; every test_*.cpp in this folder joins it.
file(GLOB BRDFGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(brdfgen_tests ${BRDFGEN_TEST_SOURCES})
target_link_libraries(brdfgen_tests PRIVATE brdfgen_cli brdfgen_conformance GTest::gtest GTest::gtest_main)
target_compile_definitions(brdfgen_tests PRIVATE
  BRDFGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BRDFGEN_GOLDEN_DIR="${BRDFGEN_GOLDEN_DIR}"
  BRDFGEN_CLI="$<TARGET_FILE:brdfgen>"
  BRDFGEN_CXX="${CMAKE_CXX_COMPILER}"
  BRDFGEN_CMAKE="${CMAKE_COMMAND}")
add_dependencies(brdfgen_tests brdfgen)
# The CLI's own parts (--shard parsing, the file options of every command) are tested directly too.
brdfgen_glslang_unit(${CMAKE_CURRENT_SOURCE_DIR}/test_vulkan_backend.cpp)

# CTest runs one process per GoogleTest *suite* (not per case): the device suites share a
# Vulkan instance and their device runs between cases, which a process per case would
# repeat hundreds of times. Per-case results are still in --gtest_output=xml.
set(BRDFGEN_CTEST_FILE ${CMAKE_CURRENT_BINARY_DIR}/brdfgen_suites.cmake)
add_custom_command(TARGET brdfgen_tests POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DTEST_EXE=$<TARGET_FILE:brdfgen_tests> -DOUT=${BRDFGEN_CTEST_FILE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/discover_suites.cmake
  COMMENT "Listing GoogleTest suites for CTest")
if(BRDFGEN_FUZZ)
  # A fuzz tree (.ci/fuzz) builds only the fuzz targets: its `ctest -L fuzz` must not need the suites' list.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/brdfgen_suites_if_built.cmake
       "if(EXISTS [=[${BRDFGEN_CTEST_FILE}]=])\n  include([=[${BRDFGEN_CTEST_FILE}]=])\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/brdfgen_suites_if_built.cmake)
else()
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${BRDFGEN_CTEST_FILE})
endif()

# The bound-identity test at full size (test_bound_identity.cpp: >= 10^6 vectors against the
# frozen interval implementation, a few minutes): label full, `ctest -L full`.
add_test(NAME BoundIdentity1e6
         COMMAND brdfgen_tests --gtest_also_run_disabled_tests --gtest_filter=BoundIdentityFull.*)
set_tests_properties(BoundIdentity1e6 PROPERTIES LABELS full TIMEOUT 7200)
# The lanes judge against judge() at full size (test_interval_lanes.cpp: > 10^6 vectors).
add_test(NAME IntervalLanes1e6
         COMMAND brdfgen_tests --gtest_also_run_disabled_tests --gtest_filter=IntervalLanesFull.*)
set_tests_properties(IntervalLanes1e6 PROPERTIES LABELS full TIMEOUT 7200)

# The filtered judge against the full one at full size (test_filter.cpp: 10^6 vectors per preset
# and format).
add_test(NAME Filter1e6 COMMAND brdfgen_tests --gtest_also_run_disabled_tests --gtest_filter=FilterFull.*)
set_tests_properties(Filter1e6 PROPERTIES LABELS full TIMEOUT 7200)

# recommend's axes search on every example scene in fp32 and fp16 (test_recommend.cpp: minutes).
add_test(NAME RecommendAxesExamples
         COMMAND brdfgen_tests --gtest_also_run_disabled_tests --gtest_filter=RecommendAxes.*)
set_tests_properties(RecommendAxesExamples PROPERTIES LABELS full TIMEOUT 3600)

# Opt-in: the suite over the whole key space (`check --full`), or a seeded sample of N keys,
# as one CTest test labelled "full" (`cmake -DBRDFGEN_FULL_CHECK=ALL` or `=2000`, then
# `ctest -L full`). It prints the rate and the projected full-space time (docs/compile-rate.md).
set(BRDFGEN_FULL_CHECK "" CACHE STRING "add a CTest test running `brdfgen check --full` (ALL) or `--limit N --key-seed 1` (N)")
if(BRDFGEN_FULL_CHECK STREQUAL "ALL")
  add_test(NAME FullKeySpaceCheck COMMAND brdfgen check --full)
elseif(BRDFGEN_FULL_CHECK MATCHES "^[0-9]+$")
  add_test(NAME FullKeySpaceCheck COMMAND brdfgen check --limit ${BRDFGEN_FULL_CHECK} --key-seed 1)
elseif(NOT BRDFGEN_FULL_CHECK STREQUAL "")
  message(FATAL_ERROR "BRDFGEN_FULL_CHECK is '${BRDFGEN_FULL_CHECK}': use ALL, a number of keys, or leave it empty")
endif()
if(TEST FullKeySpaceCheck)
  set_tests_properties(FullKeySpaceCheck PROPERTIES LABELS full TIMEOUT 86400)
  # Split-and-merge at full size: four shards of `check --limit 200 --key-seed 1`
  # merged against the unsharded run (the default run does the same with 24 keys).
  add_test(NAME ShardMerge200 COMMAND brdfgen_tests --gtest_also_run_disabled_tests
           --gtest_filter=ShardMerge.DISABLED_FourShardsOf200KeysMergeToTheUnshardedRunKeyForKey)
  set_tests_properties(ShardMerge200 PROPERTIES LABELS full TIMEOUT 3600)
endif()

# The CMake package in an engine's build (conformance/tests/consumer/): install into a
# temporary prefix, configure and build a tiny consumer against it (two includes, a GLSL and
# an HLSL shader through glslangValidator), its rebuild rules, bad arguments, and a vendored
# configure. Opt-in (-DBRDFGEN_VENDORED_BUILD_TEST=ON, then `ctest -L full`): ConsumerVendoredBuild
# also builds brdfgen inside the consumer, as add_subdirectory(brdfgen) does.
set(BRDFGEN_CONSUMER_ARGS -DBRDFGEN_BINARY_DIR=${PROJECT_BINARY_DIR} -DBRDFGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    "-DGENERATOR=${CMAKE_GENERATOR}")
add_test(NAME ConsumerProject
         COMMAND ${CMAKE_COMMAND} ${BRDFGEN_CONSUMER_ARGS} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(ConsumerProject PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "ConsumerProject: SKIPPED")
option(BRDFGEN_VENDORED_BUILD_TEST "add ConsumerVendoredBuild (label full): the consumer builds brdfgen itself (~12 min on 2 loaded cores)" OFF)
if(BRDFGEN_VENDORED_BUILD_TEST)
  add_test(NAME ConsumerVendoredBuild
           COMMAND ${CMAKE_COMMAND} ${BRDFGEN_CONSUMER_ARGS} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-vendored
                   -DVENDORED_BUILD=ON "-DVENDORED_ARGS=-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(ConsumerVendoredBuild PROPERTIES LABELS full TIMEOUT 3600
                       SKIP_REGULAR_EXPRESSION "ConsumerProject: SKIPPED")
endif()

# The written style (CONTRIBUTING.md, cmake/check_style.cmake): C++ as clang-format 14 leaves it
# (skipped without clang-format), template comment lines within 100 columns.
add_test(NAME CodeFormat COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DMODE=format
                                 -P ${PROJECT_SOURCE_DIR}/cmake/check_style.cmake)
set_tests_properties(CodeFormat PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME TemplateLineLength COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DMODE=templates
                                         -P ${PROJECT_SOURCE_DIR}/cmake/check_style.cmake)

# The layers point down (cmake/check_layers.cmake): on this tree it passes; on a copy of model/
# given one include from conformance/, or of conformance/ whose judge/ includes check/, it must
# fail and name the file and line.
add_test(NAME Layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME LayeringCatchesAnUpwardInclude
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_upward.cmake)
add_test(NAME LayeringCatchesAnUpwardStageInclude
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering_stage
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_upward_stage.cmake)

# The lanes judge's object defines no code another object may define (cmake/check_lanes_object.cmake).
add_test(NAME LanesObjectIsSelfContained
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} "-DOBJECTS=$<TARGET_OBJECTS:brdfgen_conformance>"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_lanes_object.cmake)
# So does the random category's block (cmake/check_vector_blocks.cmake).
add_test(NAME VectorBlocksAreSelfContained
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} "-DOBJECTS=$<TARGET_OBJECTS:brdfgen_vectors>"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_vector_blocks.cmake)
