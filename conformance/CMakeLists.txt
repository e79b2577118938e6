add_subdirectory(backends)
add_subdirectory(vectors)

# The suite above the backends: kernels, verdicts, check, reports.
add_library(brdfgen_conformance STATIC kernel.cpp kernel/abi.cpp kernel/wgsl_kernel.cpp reference_kernel.cpp verdict.cpp judge_lanes.cpp judge_lanes_avx2.cpp judge_lanes_avx512.cpp check.cpp check_report.cpp explain.cpp identify.cpp compile_matrix.cpp scene_kernel.cpp sweep.cpp junit.cpp)
target_include_directories(brdfgen_conformance PUBLIC ${PROJECT_SOURCE_DIR})
# The lanes judge passes 256- and 512-bit vectors between inline functions (model/lanes/);
# GCC's note that their ABI changed in GCC 4.6 concerns no interface here. -ffp-contract=off: GCC's
# AVX-512 target brings FMA, and a contracted a * b + c rounds once where the scalar judge rounds
# twice (the bounds and the model must be the scalar's bits; LanesObjectIsSelfContained checks).
set_source_files_properties(judge_lanes_avx2.cpp judge_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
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
