// The lanes judge on four lanes, compiled for AVX2 (judge_lanes_impl.h).
#define BRDFGEN_LANES 4
#define BRDFGEN_LANES_TARGET "avx2"
#include "conformance/judge_lanes_impl.h"
