# libFuzzer targets (docs/fuzzing.md). libFuzzer is clang's: with another compiler (the
# default g++ build) nothing here is built and no fuzz test is registered; configure a tree
# with clang (`.ci/fuzz` does: CXX=clang++ -DBRDFGEN_FUZZ=ON) to get them.
option(BRDFGEN_FUZZ "build the libFuzzer targets and their CTest runs (needs clang)" OFF)
if(NOT BRDFGEN_FUZZ)
  # The default tree (what CI runs): FuzzersBrief builds the targets in a clang sub-build
  # (WORK/build) and runs each for BRDFGEN_FUZZ_CI_RUNS executions or BRDFGEN_FUZZ_CI_SECONDS,
  # whichever comes first (docs/fuzzing.md). Skipped, saying what to install, without clang.
  set(BRDFGEN_FUZZ_CI_RUNS 10000 CACHE STRING "FuzzersBrief: executions of each fuzzer")
  set(BRDFGEN_FUZZ_CI_SECONDS 45 CACHE STRING "FuzzersBrief: at most this many seconds of each fuzzer")
  add_test(NAME FuzzersBrief
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ci
                   -DRUNS=${BRDFGEN_FUZZ_CI_RUNS} -DMAX_TIME=${BRDFGEN_FUZZ_CI_SECONDS} "-DGENERATOR=${CMAKE_GENERATOR}"
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/ci_build_and_run.cmake)
  # About 2 min on 2 free cores; the timeout leaves room for a shared machine (the sub-build alone
  # took 8 min on 2 cores under a load of 10).
  set_tests_properties(FuzzersBrief PROPERTIES TIMEOUT 1800 SKIP_REGULAR_EXPRESSION "FuzzersBrief: SKIPPED"
                       ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BRDFGEN_FUZZ needs clang (libFuzzer): configure with CXX=clang++ (Debian: apt-get install clang libclang-rt-14-dev)")
endif()
# Every library the targets use is built with the fuzzer's coverage instrumentation and
# the sanitizers (set BRDFGEN_SANITIZE=address,undefined with it; .ci/fuzz does).
set(BRDFGEN_FUZZ_RUNS 10000 CACHE STRING "executions of each fuzzer in its CTest test")
set(BRDFGEN_FUZZ_TARGETS variant_key scene sections include shard pipeline_index)
foreach(t ${BRDFGEN_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  if(t STREQUAL "include")
    # The check kernel around the include (conformance/kernel/, with the WGSL
    # worker's client that kernel/wgsl_kernel.cpp calls) is all it needs of the suite: compiled
    # in here, so a fuzz tree builds brdfgen_gen and nothing of the rest (the CTest test that
    # builds one, fuzz/build_and_run.cmake, stays short).
    target_sources(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/conformance/kernel/kernel.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/kernel/include_scan.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/kernel/include_abi.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/kernel/compile_user.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/kernel/gl_paste.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/kernel/abi.cpp ${PROJECT_SOURCE_DIR}/conformance/kernel/wgsl_kernel.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/backends/device_timeout.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/backends/wgsl/naga.cpp
                   ${PROJECT_SOURCE_DIR}/conformance/backends/wgsl/node_worker.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE BRDFGEN_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_${t} PRIVATE nlohmann_json::nlohmann_json)
  endif()
  if(t STREQUAL "shard")
    # merge's checks of a shard (cli/shard.cpp) need nothing of the CLI but that file.
    target_sources(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/cli/shard.cpp)
    target_link_libraries(fuzz_${t} PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
  endif()
  if(t STREQUAL "pipeline_index")
    # The index's text (cli/pipeline_index.cpp) needs nothing else of the CLI.
    target_sources(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/cli/pipeline_index.cpp)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE brdfgen_gen)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  # The seed corpus is copied into the build (libFuzzer adds what it finds to the first
  # directory, which must not be the source tree).
  add_test(NAME fuzz.${t}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${t}> -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t}
                   -DSOURCE=${PROJECT_SOURCE_DIR} -DFUZZ_NAME=${t} -DRUNS=${BRDFGEN_FUZZ_RUNS}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/corpus/${t} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
# Instrument the libraries too, so coverage guides the fuzzer into them.
foreach(lib brdfgen_gen brdfgen_conformance brdfgen_backends brdfgen_vectors brdfgen_model)
  if(TARGET ${lib})
    get_target_property(type ${lib} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endif()
endforeach()
