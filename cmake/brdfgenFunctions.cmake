# brdfgen_add_include(): generate a brdfgen include at build time, in the caller's build tree.
#
#   brdfgen_add_include(<target> OUTPUT <file>
#                       (PRESET <name> | VARIANT <key> | SCENE <file.toml>)
#                       LANG glsl|hlsl [PRECISION fp32|fp16] [MANIFEST <file.json>] [CHECK])
#
# Used from the installed package (find_package(brdfgen CONFIG) includes this file) and from
# a vendored brdfgen (add_subdirectory(brdfgen) includes it too; brdfgen::brdfgen is then an
# ALIAS of the target it builds). See docs/integration.md.
#
# - OUTPUT, relative to the current binary directory, is written by `brdfgen emit` as a custom
#   command that <target> depends on; it is regenerated when the scene file or the brdfgen
#   executable change (DEPENDS) and when the arguments change (Ninja compares command lines,
#   the Makefile generators rule hashes: conformance/tests/consumer checks both).
# - OUTPUT's directory is appended to <target>'s INCLUDE_DIRECTORIES (any target kind, custom
#   targets included), and OUTPUT to its BRDFGEN_INCLUDES property.
# - MANIFEST (with SCENE only) is written next to it: what the specialization left out and why.
# - CHECK adds a CTest test `brdfgen.check.<target>.<OUTPUT's name>` running
#   `brdfgen check --include OUTPUT` against the preset's or variant's reference on a device:
#   a test, not a build step, so building an engine needs no Vulkan device and a failing check
#   shows on the test dashboard (the caller needs enable_testing()). A SCENE include is
#   specialized to its scene's domain, which `check --include` (the whole domain) does not
#   know, so CHECK goes with PRESET or VARIANT.
#
# Bad arguments stop configure with one message naming the argument.
function(brdfgen_add_include target)
  set(fn "brdfgen_add_include(${target})")
  cmake_parse_arguments(PARSE_ARGV 1 arg "CHECK" "OUTPUT;PRESET;VARIANT;SCENE;LANG;PRECISION;MANIFEST" "")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${fn}: unknown argument '${arg_UNPARSED_ARGUMENTS}'; it takes OUTPUT, PRESET, VARIANT, SCENE, "
                        "LANG, PRECISION, MANIFEST and CHECK")
  endif()
  foreach(kw IN LISTS arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "${fn}: ${kw} needs a value")
  endforeach()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "${fn}: no target '${target}'; create it first (add_library, add_executable or add_custom_target)")
  endif()
  if(NOT TARGET brdfgen::brdfgen)
    message(FATAL_ERROR "${fn}: no brdfgen::brdfgen; call find_package(brdfgen CONFIG) or add_subdirectory(brdfgen) first")
  endif()
  if(NOT DEFINED arg_OUTPUT)
    message(FATAL_ERROR "${fn}: OUTPUT is missing; name the include file to generate, e.g. OUTPUT brdf/lecture.glsl")
  endif()
  set(sources "")
  foreach(kw PRESET VARIANT SCENE)
    if(DEFINED arg_${kw})
      list(APPEND sources ${kw})
    endif()
  endforeach()
  list(LENGTH sources nsources)
  if(nsources EQUAL 0)
    message(FATAL_ERROR "${fn}: give one of PRESET, VARIANT or SCENE (none given)")
  elseif(nsources GREATER 1)
    string(REPLACE ";" " and " both "${sources}")
    message(FATAL_ERROR "${fn}: ${both} contradict each other; give exactly one of PRESET, VARIANT or SCENE")
  endif()
  if(NOT DEFINED arg_LANG)
    message(FATAL_ERROR "${fn}: LANG is missing; give LANG glsl or LANG hlsl")
  elseif(NOT arg_LANG MATCHES "^(glsl|hlsl)$")
    message(FATAL_ERROR "${fn}: LANG '${arg_LANG}' is unknown; give LANG glsl or LANG hlsl")
  endif()
  if(NOT DEFINED arg_PRECISION)
    set(arg_PRECISION fp32)
  elseif(NOT arg_PRECISION MATCHES "^(fp32|fp16)$")
    message(FATAL_ERROR "${fn}: PRECISION '${arg_PRECISION}' is unknown; give PRECISION fp32 or PRECISION fp16")
  endif()
  if(DEFINED arg_MANIFEST AND NOT DEFINED arg_SCENE)
    message(FATAL_ERROR "${fn}: MANIFEST goes with SCENE (it lists what a scene's specialization left out); drop it "
                        "or give SCENE")
  endif()
  if(arg_CHECK AND DEFINED arg_SCENE)
    message(FATAL_ERROR "${fn}: CHECK goes with PRESET or VARIANT: a SCENE include is specialized to its scene's "
                        "domain, which `brdfgen check --include` does not know; drop CHECK (brdfgen emit proves the "
                        "scene include compiles) or check the scene's preset in another brdfgen_add_include")
  endif()

  cmake_path(ABSOLUTE_PATH arg_OUTPUT BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE OUTPUT_VARIABLE out)
  cmake_path(GET out PARENT_PATH outdir)
  cmake_path(GET out FILENAME outname)
  set(cmd emit --lang ${arg_LANG} --precision ${arg_PRECISION} -o ${out})
  set(depends brdfgen::brdfgen)
  set(byproducts "")
  if(DEFINED arg_PRESET)
    list(APPEND cmd --preset ${arg_PRESET})
    set(what "preset ${arg_PRESET}")
  elseif(DEFINED arg_VARIANT)
    list(APPEND cmd --variant ${arg_VARIANT})
    set(what "variant ${arg_VARIANT}")
  else()
    cmake_path(ABSOLUTE_PATH arg_SCENE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE scene)
    if(NOT EXISTS "${scene}")
      message(FATAL_ERROR "${fn}: SCENE file ${scene} does not exist")
    endif()
    list(APPEND cmd --scene ${scene})
    list(APPEND depends ${scene})
    set(what "scene ${scene}")
    if(DEFINED arg_MANIFEST)
      cmake_path(ABSOLUTE_PATH arg_MANIFEST BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE
                 OUTPUT_VARIABLE manifest)
      cmake_path(GET manifest PARENT_PATH manifestdir)
      list(APPEND cmd --manifest ${manifest})
      list(APPEND byproducts ${manifest})
    endif()
  endif()

  set(mkdirs "${outdir}")
  if(DEFINED manifestdir)
    list(APPEND mkdirs "${manifestdir}")
    list(REMOVE_DUPLICATES mkdirs)
  endif()
  add_custom_command(
    OUTPUT "${out}"
    BYPRODUCTS ${byproducts}
    COMMAND "${CMAKE_COMMAND}" -E make_directory ${mkdirs}
    COMMAND brdfgen::brdfgen ${cmd}
    DEPENDS ${depends}
    COMMENT "brdfgen: generating ${out} (${what}, ${arg_LANG} ${arg_PRECISION})"
    VERBATIM)
  set_source_files_properties("${out}" PROPERTIES GENERATED TRUE HEADER_FILE_ONLY TRUE)
  target_sources(${target} PRIVATE "${out}")
  set_property(TARGET ${target} APPEND PROPERTY INCLUDE_DIRECTORIES "${outdir}")
  set_property(TARGET ${target} APPEND PROPERTY BRDFGEN_INCLUDES "${out}")

  if(arg_CHECK)
    if(DEFINED arg_PRESET)
      set(ref --preset ${arg_PRESET})
    else()
      set(ref --variant ${arg_VARIANT})
    endif()
    add_test(NAME brdfgen.check.${target}.${outname}
             COMMAND brdfgen::brdfgen check --include "${out}" ${ref} --lang ${arg_LANG} --precision ${arg_PRECISION})
  endif()
endfunction()
