// The lanes judge on four lanes, compiled for AVX2 and F16C (fp16's directed conversion to half:
// judge_lanes_impl.h).
#define BRDFGEN_LANES 4
#define BRDFGEN_LANES_TARGET "avx2,f16c"
#include "conformance/judge/judge_lanes_impl.h"
