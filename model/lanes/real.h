// RealLanes (model/lanes/): the double model several vectors at a time, the lanes form of math.h's
// double vocabulary, from which the lanes judge takes the model's value.
#pragma once
#include <cmath>

#include "model/format.h"
#include "model/lanes/simd.h"
#include "model/math.h"

namespace brdfgen::ref {
inline namespace BRDFGEN_LANES_NS {

// RealLanes: the model's double, one per vector of the batch, with math.h's double vocabulary:
// + - * / and sqrt are IEEE's correctly rounded operations, so the vector instructions give the
// scalar ones' bits (the lanes' units are compiled with -ffp-contract=off: nothing is fused); math.h's
// std::clamp, std::min and std::max are selects written as the library defines them; the
// library's functions (fmax, fmin, pow, exp, exp2, log, log2) are called lane by lane.
// judgeBatch takes the model's value from here; test_interval_lanes.cpp compares it with the
// double model's, bit for bit.
struct RealLanes {
  lanes::D v{};

  RealLanes() = default;
  BRDFGEN_INLINE RealLanes(double x) : v(lanes::splat(x)) {}  // NOLINT: implicit, as a literal
  BRDFGEN_INLINE static RealLanes of(lanes::D x) {
    RealLanes r;
    r.v = x;
    return r;
  }
};
BRDFGEN_INLINE RealLanes operator-(const RealLanes& a) { return RealLanes::of(-a.v); }
#define BRDFGEN_REAL_LANES_OPERATOR(op)                                                                                \
  BRDFGEN_INLINE RealLanes operator op(const RealLanes& a, const RealLanes& b) { return RealLanes::of(a.v op b.v); }   \
  BRDFGEN_INLINE RealLanes operator op(const RealLanes& a, double b) { return RealLanes::of(a.v op lanes::splat(b)); } \
  BRDFGEN_INLINE RealLanes operator op(double a, const RealLanes& b) { return RealLanes::of(lanes::splat(a) op b.v); }
BRDFGEN_REAL_LANES_OPERATOR(+)
BRDFGEN_REAL_LANES_OPERATOR(-)
BRDFGEN_REAL_LANES_OPERATOR(*)
BRDFGEN_REAL_LANES_OPERATOR(/)
#undef BRDFGEN_REAL_LANES_OPERATOR
namespace lanes {
template <class Fn>
BRDFGEN_INLINE RealLanes eachLane(const RealLanes& a, const RealLanes& b, Fn f) {
  RealLanes r;
  for (int k = 0; k < N; ++k) r.v[k] = f(a.v[k], b.v[k]);
  return r;
}
template <class Fn>
BRDFGEN_INLINE RealLanes eachLane(const RealLanes& a, Fn f) {
  RealLanes r;
  for (int k = 0; k < N; ++k) r.v[k] = f(a.v[k]);
  return r;
}
}  // namespace lanes
// std::clamp(x, 0.0, 1.0) = (x < 0) ? 0 : (1 < x) ? 1 : x
BRDFGEN_INLINE RealLanes saturate(const RealLanes& x) {
  using namespace lanes;
  return RealLanes::of(select(x.v < splat(0.0), splat(0.0), select(splat(1.0) < x.v, splat(1.0), x.v)));
}
// std::min(std::max(x, lo), hi)
BRDFGEN_INLINE RealLanes clamp(const RealLanes& x, const RealLanes& lo, const RealLanes& hi) {
  return RealLanes::of(lanes::stdMin(lanes::stdMax(x.v, lo.v), hi.v));
}
BRDFGEN_INLINE RealLanes max(const RealLanes& a, const RealLanes& b) {
  return lanes::eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::fmax(x, y); });
}
BRDFGEN_INLINE RealLanes min(const RealLanes& a, const RealLanes& b) {
  return lanes::eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::fmin(x, y); });
}
BRDFGEN_INLINE RealLanes mix(const RealLanes& a, const RealLanes& b, const RealLanes& t) {
  return a * (1.0 - t) + b * t;
}
BRDFGEN_INLINE RealLanes abs(const RealLanes& x) { return RealLanes::of(lanes::fabs(x.v)); }
BRDFGEN_INLINE RealLanes sqrt(const RealLanes& x) { return RealLanes::of(lanes::sqrtByLane(x.v)); }
BRDFGEN_INLINE RealLanes rsqrt(const RealLanes& x) { return 1.0 / sqrt(x); }
// (the last call's operands, bit for bit, and result, as the intervals' transcendentals keep
// theirs: the same operands again, G_SchlickGGX's pow(r + 1, 2) for n.l after n.v, give the same
// result)
BRDFGEN_INLINE RealLanes pow(const RealLanes& a, const RealLanes& b) {
  using namespace lanes;
  static thread_local M lastA, lastB;
  static thread_local D lastR;
  static thread_local bool valid;
  if (valid && all((asM(a.v) == lastA) & (asM(b.v) == lastB))) return RealLanes::of(lastR);
  const RealLanes r = eachLane(a, b, [](double x, double y) BRDFGEN_LAMBDA_INLINE { return std::pow(x, y); });
  lastA = asM(a.v);
  lastB = asM(b.v);
  lastR = r.v;
  valid = true;
  return r;
}
#define BRDFGEN_REAL_LANES_LIBRARY(fn)                                                    \
  BRDFGEN_INLINE RealLanes fn(const RealLanes& x) {                                       \
    return lanes::eachLane(x, [](double t) BRDFGEN_LAMBDA_INLINE { return std::fn(t); }); \
  }
BRDFGEN_REAL_LANES_LIBRARY(exp)
BRDFGEN_REAL_LANES_LIBRARY(exp2)
BRDFGEN_REAL_LANES_LIBRARY(log)
BRDFGEN_REAL_LANES_LIBRARY(log2)
#undef BRDFGEN_REAL_LANES_LIBRARY
// dot (math.h): a.x b.x + a.y b.y + a.z b.z, left to right
BRDFGEN_INLINE RealLanes dot(const Vec3<RealLanes>& a, const Vec3<RealLanes>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace BRDFGEN_LANES_NS
}  // namespace brdfgen::ref
