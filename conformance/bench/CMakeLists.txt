# brdfgen_bench: Google Benchmark figures (docs/performance.md). Built only when libbenchmark-dev
# is installed, and not part of ctest: run build/bin/brdfgen_bench.
add_executable(brdfgen_bench bench_main.cpp)
target_link_libraries(brdfgen_bench PRIVATE brdfgen_conformance benchmark::benchmark)
# The native C++ comparison is meant at -O3 whatever the build type.
target_compile_options(brdfgen_bench PRIVATE -O3)
