# CTest LanesObjectIsSelfContained (conformance/judge_lanes.cpp): the lanes judge's object is the
# only one compiled for AVX2, and it must define no code that another object may also define.
# An inline function emitted there (weak, shared by name) could be the copy the linker keeps for
# every unit, and a CPU without AVX2 would then run AVX2 code far from the judge. Every global
# or weak code symbol it defines must therefore be its own: an instantiation on Lanes<F> or a
# function of judge_lanes itself. Data symbols (interval.h's tLooseness) carry no code.
#   cmake -DNM=nm -DOBJECTS=<objects of brdfgen_conformance> -P check_lanes_object.cmake
set(object "")
foreach(o IN LISTS OBJECTS)
  if(o MATCHES "judge_lanes\\.cpp\\.o(bj)?$")
    set(object "${o}")
  endif()
endforeach()
if(NOT object)
  message(FATAL_ERROR "judge_lanes.cpp's object is not among brdfgen_conformance's objects: ${OBJECTS}")
endif()
execute_process(COMMAND "${NM}" -C --defined-only "${object}" OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${object}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(code 0)
set(shared "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]+ ([TW]) (.*)$")
    math(EXPR code "${code} + 1")
    set(name "${CMAKE_MATCH_2}")
    if(NOT name MATCHES "Lanes<" AND NOT name MATCHES "judge_lanes::")
      list(APPEND shared "${name}")
    endif()
  endif()
endforeach()
if(code EQUAL 0)
  message(FATAL_ERROR "no code symbols in ${object}: is it the lanes judge?")
endif()
if(shared)
  list(JOIN shared "\n  " text)
  message(FATAL_ERROR "judge_lanes.cpp (compiled for AVX2) defines code other units may define too:\n  ${text}\n"
                      "Make it always_inline, or move it out of the unit's AVX2 region.")
endif()
message(STATUS "judge_lanes.cpp: ${code} global or weak code symbols, each an instantiation on Lanes<F> or judge_lanes' own")
