# libFuzzer targets (docs/fuzzing.md). libFuzzer is clang's: with another compiler (the
# default g++ build) nothing here is built and no fuzz test is registered; configure a tree
# with clang (`.ci/fuzz` does: CXX=clang++ -DBRDFGEN_FUZZ=ON) to get them.
option(BRDFGEN_FUZZ "build the libFuzzer targets and their CTest runs (needs clang)" OFF)
if(NOT BRDFGEN_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BRDFGEN_FUZZ needs clang (libFuzzer): configure with CXX=clang++ (Debian: apt-get install clang libclang-rt-14-dev)")
endif()
# Every library the targets use is built with the fuzzer's coverage instrumentation and
# the sanitizers (set BRDFGEN_SANITIZE=address,undefined with it; .ci/fuzz does).
set(BRDFGEN_FUZZ_RUNS 10000 CACHE STRING "executions of each fuzzer in its CTest test")
set(BRDFGEN_FUZZ_TARGETS variant_key scene sections include)
foreach(t ${BRDFGEN_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  if(t STREQUAL "include")
    target_link_libraries(fuzz_${t} PRIVATE brdfgen_conformance)  # the check kernel around the include
  else()
    target_link_libraries(fuzz_${t} PRIVATE brdfgen_gen)
  endif()
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  # The seed corpus is copied into the build (libFuzzer adds what it finds to the first
  # directory, which must not be the source tree).
  add_test(NAME fuzz.${t}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${t}> -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t}
                   -DSOURCE=${PROJECT_SOURCE_DIR} -DTARGET=${t} -DRUNS=${BRDFGEN_FUZZ_RUNS}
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
