// brdfgen_bench's searches, beside bench_main.cpp's device and judge figures: the pairwise
// cover against the scanning one it replaced, and identify with and without its early stops.
#pragma once

namespace brdfgen::bench {

void registerSearchBenchmarks();

}  // namespace brdfgen::bench
