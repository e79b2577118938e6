# FuzzersBrief (the default CTest run, so CI runs it): builds the five libFuzzer targets in a
# clang sub-build of their own (WORK/build: clang, ASan + UBSan, only brdfgen_gen and the
# targets, -O1 with line tables to keep the build short) and runs each briefly through
# run_fuzzer.cmake: RUNS executions or MAX_TIME seconds, whichever comes first. Any crash,
# sanitizer report, leak or timeout fails the test; the input is left in WORK/artifacts.
# Without clang or libFuzzer's runtime (Debian: clang libclang-rt-14-dev; .ci/setup installs
# them) the test is skipped with the packages to install.
find_program(CLANGXX NAMES clang++ clang++-14)
if(NOT CLANGXX)
  message("FuzzersBrief: SKIPPED: no clang++ (apt-get install clang libclang-rt-14-dev, or bash .ci/setup)")
  return()
endif()
file(MAKE_DIRECTORY ${WORK}/probe ${WORK}/artifacts)
file(WRITE ${WORK}/probe/probe.cpp
     "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
execute_process(COMMAND ${CLANGXX} -fsanitize=fuzzer,address,undefined probe.cpp -o probe
                WORKING_DIRECTORY ${WORK}/probe RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  string(REGEX REPLACE "\n.*" "" out "${out}")
  message("FuzzersBrief: SKIPPED: ${CLANGXX} cannot link a libFuzzer target (${out}); apt-get install libclang-rt-14-dev")
  return()
endif()

cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CLANGXX}
                        -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
                        -DBRDFGEN_FUZZ=ON -DBRDFGEN_SANITIZE=address,undefined -DBRDFGEN_FUZZ_RUNS=${RUNS} ${launcher}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FuzzersBrief: configuring the clang fuzz tree ${WORK}/build failed:\n${out}")
endif()
set(targets variant_key scene sections include shard pipeline_index)
set(exes "")
foreach(t ${targets})
  list(APPEND exes fuzz_${t})
endforeach()
string(TIMESTAMP t0 "%s")
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build -j${cores} --target ${exes}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FuzzersBrief: building the fuzz targets failed:\n${out}")
endif()
string(TIMESTAMP t1 "%s")
math(EXPR secs "${t1} - ${t0}")
message("FuzzersBrief: built ${exes} in ${secs} s")
# fuzz_include's guard (fuzz/fuzz_include.cpp): an input on which glslang itself crashes is
# skipped, while a crash in brdfgen's code (the self-test input) still fails the run.
file(GLOB known ${SOURCE}/fuzz/known-crashes/*)
execute_process(COMMAND ${WORK}/build/bin/fuzz_include ${known} WORKING_DIRECTORY ${WORK}/artifacts
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "glslang itself crashed")
  message(FATAL_ERROR "FuzzersBrief: fuzz_include did not skip the known glslang crash (${rc}):\n${out}")
endif()
file(WRITE ${WORK}/probe/self-test "brdfgen fuzz self-test: a crash outside glslang")
execute_process(COMMAND ${CMAKE_COMMAND} -E env FUZZ_INCLUDE_SELF_TEST=1 ${WORK}/build/bin/fuzz_include ${WORK}/probe/self-test
                WORKING_DIRECTORY ${WORK}/probe RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0 OR out MATCHES "glslang itself crashed")
  message(FATAL_ERROR "FuzzersBrief: fuzz_include's guard hid a crash outside glslang (${rc}):\n${out}")
endif()
message("FuzzersBrief: fuzz_include skips the known glslang crash and still reports a crash in brdfgen's code")
foreach(t ${targets})
  execute_process(COMMAND ${CMAKE_COMMAND} -DFUZZER=${WORK}/build/bin/fuzz_${t} -DSEEDS=${SOURCE}/fuzz/seeds/${t}
                          -DSOURCE=${SOURCE} -DFUZZ_NAME=${t} -DRUNS=${RUNS} -DMAX_TIME=${MAX_TIME}
                          -DWORK=${WORK}/corpus/${t} -P ${SOURCE}/fuzz/run_fuzzer.cmake
                  WORKING_DIRECTORY ${WORK}/artifacts RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FuzzersBrief: fuzz_${t} failed; the input is in ${WORK}/artifacts (replay: ${WORK}/build/bin/fuzz_${t} FILE)")
  endif()
endforeach()
message("FuzzersBrief: ${targets}: no crash, leak, sanitizer report or timeout")
