# CTest LanesObjectIsSelfContained (conformance/judge/judge_lanes_impl.h): the lanes judge's objects
# (judge_lanes_avx2.cpp, judge_lanes_avx512.cpp) are the only ones compiled for AVX2 and AVX-512,
# and each must define no code that another object may also define. An inline function emitted
# there (weak, shared by name) could be the copy the linker keeps for every unit, and a CPU
# without those instructions would then run them far from the judge. Every global or weak code
# symbol each defines must therefore be its own: one that names its width's namespace (w4 or w8:
# an instantiation on its Lanes<F> or RealLanes, or a function of its judge_lanes::w4 / w8). The
# two must share none either.
# Data symbols (interval.h's tLooseness) carry no code.
#   cmake -DNM=nm -DOBJDUMP=objdump -DOBJECTS=<objects of brdfgen_conformance> -P check_lanes_object.cmake
set(all_names "")
foreach(unit avx2 avx512)
  if(unit STREQUAL "avx2")
    set(ns w4)
    set(register "%ymm")
  else()
    set(ns w8)
    set(register "%zmm")
  endif()
  set(object "")
  foreach(o IN LISTS OBJECTS)
    if(o MATCHES "judge_lanes_${unit}\\.cpp\\.o(bj)?$")
      set(object "${o}")
    endif()
  endforeach()
  if(NOT object)
    message(FATAL_ERROR "judge_lanes_${unit}.cpp's object is not among brdfgen_conformance's objects: ${OBJECTS}")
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
      if(NOT name MATCHES "::${ns}::")
        list(APPEND shared "${name}")
      endif()
      list(APPEND all_names "${name}")
    endif()
  endforeach()
  if(code EQUAL 0)
    message(FATAL_ERROR "no code symbols in ${object}: is it the lanes judge?")
  endif()
  if(shared)
    list(JOIN shared "\n  " text)
    message(FATAL_ERROR "judge_lanes_${unit}.cpp (compiled for ${unit}) defines code other units may define too:\n"
                        "  ${text}\nMake it always_inline, or move it out of the unit's target region.")
  endif()
  # the target pragma took (a pragma that did not would leave baseline SSE2 code, four times slower)
  if(OBJDUMP)
    execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${object}" OUTPUT_VARIABLE code_listing RESULT_VARIABLE rc)
    string(FIND "${code_listing}" "${register}" at)
    if(NOT rc EQUAL 0 OR at EQUAL -1)
      message(FATAL_ERROR "judge_lanes_${unit}.cpp's code uses no ${register} register: its target pragma did not apply")
    endif()
    # no packed fused multiply-add: a contracted a * b + c on the lanes rounds once where the scalar
    # judge rounds twice. (Scalar ones are std::fma itself, which the fallbacks call for exact error
    # signs, and which the AVX-512 target compiles to one instruction. A packed one written with its
    # rounding in the instruction, `{rn-sae}`, is the eight lanes' exact remainder
    # (model/lanes/interval.h's quotientErrorOutward): contraction never emits that form.)
    if(code_listing MATCHES "vfn?m(add|sub)[0-9]*pd[ \t]+[^{ \t]")
      message(FATAL_ERROR "judge_lanes_${unit}.cpp's code has packed fused multiply-adds (${CMAKE_MATCH_0}): "
                          "compile it with -ffp-contract=off (conformance/CMakeLists.txt)")
    endif()
  endif()
  message(STATUS "judge_lanes_${unit}.cpp: ${code} code symbols, all its own (${ns}), ${register} registers, no packed fma")
endforeach()
list(LENGTH all_names n)
set(unique ${all_names})
list(REMOVE_DUPLICATES unique)
list(LENGTH unique u)
if(NOT n EQUAL u)
  message(FATAL_ERROR "the two lanes units define ${n} code symbols of which only ${u} are distinct")
endif()
