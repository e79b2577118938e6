// The reference's shader vocabulary for plain 32-bit floats, so that ref::brdf_direct<F32>
// is the native C++ implementation of a variant: the same terms.def expressions and the same
// reference functions as the double model, computed in float (literals rounded to float, the
// libm float functions). F32 is a thin wrapper: at -O3 it compiles to the float operations.
// It lives in brdfgen::ref so that the templates find its functions by argument-dependent
// lookup, as they find Interval's.
#pragma once
#include <cmath>

#include "model/math.h"

namespace brdfgen::ref {

struct F32 {
  float v = 0;
  F32() = default;
  F32(double x) : v(static_cast<float>(x)) {}  // literals and parameters; implicit, like a shader's
  F32(float x) : v(x) {}
  friend F32 operator+(F32 a, F32 b) { return a.v + b.v; }
  friend F32 operator-(F32 a, F32 b) { return a.v - b.v; }
  friend F32 operator*(F32 a, F32 b) { return a.v * b.v; }
  friend F32 operator/(F32 a, F32 b) { return a.v / b.v; }
  friend F32 operator-(F32 a) { return -a.v; }
};

inline F32 saturate(F32 x) { return std::fmin(std::fmax(x.v, 0.0f), 1.0f); }
inline F32 clamp(F32 x, F32 lo, F32 hi) { return std::fmin(std::fmax(x.v, lo.v), hi.v); }
inline F32 max(F32 a, F32 b) { return std::fmax(a.v, b.v); }
inline F32 min(F32 a, F32 b) { return std::fmin(a.v, b.v); }
inline F32 mix(F32 a, F32 b, F32 t) { return a.v * (1.0f - t.v) + b.v * t.v; }
inline F32 rsqrt(F32 x) { return 1.0f / std::sqrt(x.v); }
inline F32 abs(F32 x) { return std::fabs(x.v); }
inline F32 exp(F32 x) { return std::exp(x.v); }
inline F32 exp2(F32 x) { return std::exp2(x.v); }
inline F32 log(F32 x) { return std::log(x.v); }
inline F32 log2(F32 x) { return std::log2(x.v); }
inline F32 pow(F32 x, F32 y) { return std::pow(x.v, y.v); }
inline F32 sqrt(F32 x) { return std::sqrt(x.v); }
inline F32 dot(const Vec3<F32>& a, const Vec3<F32>& b) { return a.x.v * b.x.v + a.y.v * b.y.v + a.z.v * b.z.v; }

}  // namespace brdfgen::ref
