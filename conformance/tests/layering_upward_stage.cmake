# LayeringCatchesAnUpwardStageInclude: a copy of conformance/ where judge/verdict.h includes
# check/check.h (a stage above it) must make cmake/check_layers.cmake fail, naming the file and line.
file(REMOVE_RECURSE ${WORK})
file(COPY ${SOURCE}/conformance DESTINATION ${WORK})
file(READ ${WORK}/conformance/judge/verdict.h text)
file(WRITE ${WORK}/conformance/judge/verdict.h "#include \"conformance/check/check.h\"\n${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${SOURCE}/cmake/check_layers.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layering check passed a judge/ stage that includes check/")
endif()
set(expected "conformance/judge/verdict.h:1: #include \"conformance/check/check.h\" points up from conformance/judge/ to conformance/check/")
string(FIND "${err}" "${expected}" at)
if(at LESS 0)
  message(FATAL_ERROR "the layering check failed without naming the upward include:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "the upward include between stages was caught")
