// A record as brdf_direct's inputs in F32, the native C++ the benchmarks run beside the device
// (bench_main.cpp's throughput, check_bench.cpp's plain-float figure).
#pragma once
#include "conformance/bench/native_float.h"  // before brdf_direct.h: F32's vocabulary
#include "conformance/vectors/vectors.h"
#include "model/brdf_direct.h"

namespace brdfgen::ref {

inline Inputs<F32> toF32(const vectors::BrdfInput& in) {
  auto v3 = [](const float* f) { return Vec3<F32>(f[0], f[1], f[2]); };
  return {v3(in.n), v3(in.v), v3(in.l), v3(in.albedo), in.roughness, in.metalness, v3(in.f0)};
}

}  // namespace brdfgen::ref
