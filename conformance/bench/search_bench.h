// brdfgen_bench's searches, beside bench_main.cpp's device and judge figures: the pairwise
// cover against the scanning one it replaced, and identify with and without its early stops.
#pragma once
#include <string>

#include "conformance/backends/backend.h"

namespace brdfgen::bench {

// The Vulkan device openVulkan("") picks (lavapipe where installed), or null with the reason:
// opened once, for every benchmark (bench_main.cpp).
backends::Backend* device(std::string* why);

void registerSearchBenchmarks();
// check/cpu-per-vector-vs-native/... (check_bench.cpp)
void registerCheckBenchmarks();

}  // namespace brdfgen::bench
