# brdfgen_bench: Google Benchmark figures (docs/performance.md). Built only when libbenchmark-dev
# is installed, and not part of ctest: run build/bin/brdfgen_bench.
add_executable(brdfgen_bench bench_main.cpp search_bench.cpp check_bench.cpp)
target_link_libraries(brdfgen_bench PRIVATE brdfgen_conformance benchmark::benchmark)
# identify/... reads engine includes from the source tree (golden/, conformance/tests/data/).
target_compile_definitions(brdfgen_bench PRIVATE BRDFGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The native C++ comparison is meant at -O3 whatever the build type.
target_compile_options(brdfgen_bench PRIVATE -O3)
