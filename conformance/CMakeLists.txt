add_subdirectory(backends)
add_subdirectory(vectors)

# The suite above the backends, in its stages (docs/architecture.md, "conformance/ in stages"):
# judge/ (verdicts, the lanes), kernel/ (every kernel text, the include's ABI), check/ (check,
# sweep, explain, identify), report/ (check's report, JUnit); compare/, properties/, render/ and
# recommend/ add their sources below.
add_library(brdfgen_conformance STATIC
  judge/claims.cpp judge/verdict.cpp judge/judge_lanes.cpp judge/judge_lanes_avx2.cpp judge/judge_lanes_avx512.cpp
  kernel/kernel.cpp kernel/include_scan.cpp kernel/include_abi.cpp kernel/compile_user.cpp kernel/gl_paste.cpp kernel/abi.cpp kernel/wgsl_kernel.cpp kernel/reference_kernel.cpp kernel/scene_kernel.cpp
  check/check.cpp check/sweep.cpp check/explain.cpp check/identify.cpp check/compile_matrix.cpp
  report/check_report.cpp report/junit.cpp report/key_space.cpp)
target_include_directories(brdfgen_conformance PUBLIC ${PROJECT_SOURCE_DIR})
# The lanes judge passes 256- and 512-bit vectors between inline functions (model/lanes/);
# GCC's note that their ABI changed in GCC 4.6 concerns no interface here. -ffp-contract=off: GCC's
# AVX-512 target brings FMA, and a contracted a * b + c rounds once where the scalar judge rounds
# twice (the bounds and the model must be the scalar's bits; LanesObjectIsSelfContained checks).
set_source_files_properties(judge/judge_lanes_avx2.cpp judge/judge_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            "-Wno-psabi;-ffp-contract=off")
target_link_libraries(brdfgen_conformance PUBLIC brdfgen_gen brdfgen_model brdfgen_backends brdfgen_vectors nlohmann_json::nlohmann_json)

# `compare`: error against run time (adds its sources to brdfgen_conformance).
add_subdirectory(compare)

# Pictures (`brdfgen render`): sphere charts through the graphics path, lobes, error maps.
add_subdirectory(render)

# Physical properties on the device: claims, term probe, integrals (adds to brdfgen_conformance).
add_subdirectory(properties)

# `recommend`: the cheapest variant within an error budget for a scene (adds to brdfgen_conformance).
add_subdirectory(recommend)
