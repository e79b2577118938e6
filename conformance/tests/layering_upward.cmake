# LayeringCatchesAnUpwardInclude: a copy of model/ where math.h includes conformance/check/check.h
# must make cmake/check_layers.cmake fail, naming model/math.h and the include's line.
file(REMOVE_RECURSE ${WORK})
file(COPY ${SOURCE}/model DESTINATION ${WORK})
file(READ ${WORK}/model/math.h text)
file(WRITE ${WORK}/model/math.h "#include \"conformance/check/check.h\"\n${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${SOURCE}/cmake/check_layers.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layering check passed a model/ that includes conformance/")
endif()
if(NOT err MATCHES "model/math.h:1: #include \"conformance/check/check.h\" points up from model/ to conformance/")
  message(FATAL_ERROR "the layering check failed without naming the upward include:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "the upward include was caught")
