# One bounded fuzzer run: the shipped seeds (and the generated corpus of earlier runs in WORK)
# for RUNS executions, or MAX_TIME seconds when given, whichever comes first; any crash, leak,
# sanitizer report or timeout fails it. Used by the fuzz.* tests of a fuzz tree and by
# FuzzersBrief (ci_build_and_run.cmake). The longest input each target is given (MAX_LEN) is
# a few times its largest seed (docs/fuzzing.md).
file(MAKE_DIRECTORY ${WORK})
set(seeds ${SEEDS})
set(max_len 4096)
if(FUZZ_NAME STREQUAL "scene")
  set(extra ${SOURCE}/docs/examples)
elseif(FUZZ_NAME STREQUAL "include")
  set(extra ${SOURCE}/golden)
  set(max_len 8192)
elseif(FUZZ_NAME STREQUAL "sections")
  set(extra ${SOURCE}/templates)
elseif(FUZZ_NAME STREQUAL "variant_key")
  set(max_len 1024)
endif()
set(time_limit "")
if(MAX_TIME)
  set(time_limit -max_total_time=${MAX_TIME})
endif()
execute_process(COMMAND ${FUZZER} -runs=${RUNS} ${time_limit} -max_len=${max_len} -timeout=30 -rss_limit_mb=4096
                        -print_final_stats=1 ${WORK} ${seeds} ${extra}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz_${FUZZ_NAME} failed (${rc}); the input that failed is in the working directory (crash-*)")
endif()
