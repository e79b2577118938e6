# One bounded fuzzer run for CTest: the shipped seeds (and the generated corpus of earlier
# runs) for RUNS executions; any crash, leak, sanitizer report or timeout fails the test.
file(MAKE_DIRECTORY ${WORK})
set(seeds ${SEEDS})
if(TARGET STREQUAL "scene")
  set(extra ${SOURCE}/docs/examples)
elseif(TARGET STREQUAL "include")
  set(extra ${SOURCE}/golden)
elseif(TARGET STREQUAL "sections")
  set(extra ${SOURCE}/templates)
endif()
execute_process(COMMAND ${FUZZER} -runs=${RUNS} -max_len=65536 -timeout=30 -rss_limit_mb=4096 -print_final_stats=1
                        ${WORK} ${seeds} ${extra}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz_${TARGET} failed (${rc}); the input that failed is in the working directory (crash-*)")
endif()
