# CTest VectorBlocksAreSelfContained (conformance/vectors/random_batch.cpp): the object that compiles
# the random category's block for AVX-512 and AVX2 defines no weak code (an inline function emitted
# there could be the copy every unit links to, on a CPU without those instructions), has 512-bit code
# (its target attribute took), and no fused multiply-add (makeRandom rounds a * b + c twice).
#   cmake -DNM=nm -DOBJDUMP=objdump -DOBJECTS=<objects of brdfgen_vectors> -P check_vector_blocks.cmake
set(object "")
foreach(o IN LISTS OBJECTS)
  if(o MATCHES "random_batch\\.cpp\\.o(bj)?$")
    set(object "${o}")
  endif()
endforeach()
if(NOT object)
  message(FATAL_ERROR "random_batch.cpp's object is not among brdfgen_vectors' objects: ${OBJECTS}")
endif()
execute_process(COMMAND "${NM}" -C --defined-only "${object}" OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${object}")
endif()
string(REGEX MATCHALL "\n[0-9a-fA-F]+ W [^\n]*" weak "\n${listing}")
if(weak)
  message(FATAL_ERROR "random_batch.cpp defines weak code other units may define too:${weak}\n"
                      "Make it always_inline (as sampling.h's aroundNormal), or keep it out of the blocks.")
endif()
execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${object}" OUTPUT_VARIABLE code RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} failed on ${object}")
endif()
string(FIND "${code}" "%zmm" at)
if(at EQUAL -1)
  message(FATAL_ERROR "random_batch.cpp's code uses no %zmm register: its AVX-512 target did not apply")
endif()
if(code MATCHES "vfn?m(add|sub)[0-9]*[ps][ds]")
  message(FATAL_ERROR "random_batch.cpp has fused multiply-adds (${CMAKE_MATCH_0}): compile it with "
                      "-ffp-contract=off (conformance/vectors/CMakeLists.txt)")
endif()
message(STATUS "random_batch.cpp: no weak code, %zmm registers, no fused multiply-add")
