// The lanes judge on eight lanes, compiled for AVX-512 (F, DQ, VL, BW: judge_lanes_impl.h).
#define BRDFGEN_LANES 8
#define BRDFGEN_LANES_TARGET "avx512f,avx512dq,avx512vl,avx512bw"
#include "conformance/judge/judge_lanes_impl.h"
