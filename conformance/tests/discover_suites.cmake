# Writes OUT: one add_test per GoogleTest suite of TEST_EXE (its --gtest_list_tests output:
# suite lines end with '.', case lines are indented).
execute_process(COMMAND ${TEST_EXE} --gtest_list_tests OUTPUT_VARIABLE listing RESULT_VARIABLE rc
                TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TEST_EXE} --gtest_list_tests failed (${rc})")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(body "")
foreach(line ${lines})
  if(line MATCHES "^([^ #][^ ]*)\\.$")
    set(suite "${CMAKE_MATCH_1}")
    string(APPEND body "add_test([=[${suite}]=] [=[${TEST_EXE}]=] [=[--gtest_filter=${suite}.*]=])\n")
    string(APPEND body "set_tests_properties([=[${suite}]=] PROPERTIES TIMEOUT 1500)\n")
  endif()
endforeach()
file(WRITE ${OUT} "${body}")
