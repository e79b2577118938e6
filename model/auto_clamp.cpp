// clamp=auto: the smallest perceptual roughness for which the key's D stays finite, and
// nonzero at its peak, in the target precision. Derived, not tabulated: the remap, a2 and
// D rows of model/terms.def are evaluated through the conformance reference's term functions
// with Nearest<F>, a scalar that rounds every operation to the nearest value of the format
// and flushes subnormal results to zero (what a typical GPU does, and what the Vulkan rules
// allow), and the bound is bisected on r over the format's own values.
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include <fmt/format.h>

#include "model/brdf_direct.h"
#include "model/format.h"
#include "model/terms.h"
#include "model/variant_key.h"
#include "model/vocabulary_check.h"

namespace brdfgen {
namespace ref {
namespace {

// A value of format F computed the way a round-to-nearest, flush-to-zero device computes
// it: every operation exact (in double), then rounded to F; subnormal results become zero.
template <Format F>
struct Nearest {
  double v = 0;
  Nearest() = default;
  Nearest(double x) : v(settle(x)) {}  // NOLINT: literals convert, as in the shader
  static double settle(double x) {
    const double r = roundNearest(x, F);
    return std::fabs(r) < traits(F).minNormal() ? std::copysign(0.0, r) : r;
  }
  friend Nearest operator+(Nearest a, Nearest b) { return a.v + b.v; }
  friend Nearest operator-(Nearest a, Nearest b) { return a.v - b.v; }
  friend Nearest operator*(Nearest a, Nearest b) { return a.v * b.v; }
  friend Nearest operator/(Nearest a, Nearest b) { return a.v / b.v; }
  friend Nearest operator-(Nearest a) { return -a.v; }
  friend Nearest max(Nearest a, Nearest b) { return std::fmax(a.v, b.v); }
  friend Nearest min(Nearest a, Nearest b) { return std::fmin(a.v, b.v); }
  friend Nearest clamp(Nearest x, Nearest lo, Nearest hi) { return std::fmin(std::fmax(x.v, lo.v), hi.v); }
  friend Nearest saturate(Nearest x) { return std::clamp(x.v, 0.0, 1.0); }
  friend Nearest abs(Nearest x) { return std::fabs(x.v); }
  friend Nearest sqrt(Nearest x) { return std::sqrt(x.v); }
  friend Nearest rsqrt(Nearest x) { return 1.0 / std::sqrt(x.v); }
  friend Nearest exp(Nearest x) { return std::exp(x.v); }
  friend Nearest exp2(Nearest x) { return std::exp2(x.v); }
  friend Nearest log(Nearest x) { return std::log(x.v); }
  friend Nearest log2(Nearest x) { return std::log2(x.v); }
  friend Nearest pow(Nearest x, Nearest y) { return std::pow(x.v, y.v); }
  friend Nearest dot(const Vec3<Nearest>& a, const Vec3<Nearest>& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
  // mix as the SPIR-V spec defines it, x (1 - a) + y a, each operation rounded (no D calls it)
  friend Nearest mix(Nearest x, Nearest y, Nearest a) { return x * (Nearest(1.0) - a) + y * a; }
};
// Every word of model/vocabulary.def (the vector ones from math.h's templates over Nearest).
static_assert(definesVocabulary<Nearest<Format::fp32>>());
static_assert(definesVocabulary<Nearest<Format::fp16>>());

// The slots alpha, a2 and D of `plan` for one roughness r and one half vector h = (s, 0, c)
// around n = (0, 0, 1), with n.h = c.
template <class T>
T evaluateD(const TermPlan& plan, const VariantKey& key, double rValue, double c, double s) {
  ref::Terms<T> t;  // the term templates and terms.def rows, in T
  t.n = Vec3<T>(T(0.0), T(0.0), T(1.0));
  t.h = Vec3<T>(T(s), T(0.0), T(c));
  t.NdotH = T(c);
  t.r = T(rValue);
  for (Slot computed : {Slot::alpha, Slot::a2, Slot::D}) {
    const TermRow* row = plan[computed];
    t.row(*row, T(key[row->axis].param.value_or(0.0)));
  }
  return t.D;
}

// n.h where D is probed: the peak and the format values just below it (where 1 - (n.h)^2
// cancels), 1 - 2^-j down the binades, and an even grid over (0, 1). n.h = 0 itself is left
// out: there D is 0, or pow(0, 0) for Blinn-Phong at a2 = 1, whatever the roughness.
template <Format F>
const std::vector<double>& probes() {
  static const std::vector<double> list = [] {
    std::vector<double> out;
    const int digits = traits(F).digits;
    for (int k = 0; k <= 64; ++k) out.push_back(1.0 - std::ldexp(k, -digits));
    for (int j = 1; j <= digits; ++j) out.push_back(roundNearest(1.0 - std::ldexp(1.0, -j), F));
    for (int i = 1; i < 64; ++i) out.push_back(roundNearest(i / 64.0, F));
    return out;
  }();
  return list;
}

// D finite at every probe, and nonzero at the peak n.h = 1 (a tail that underflows far
// from the highlight is not a lost highlight).
template <Format F>
bool acceptable(const TermPlan& plan, const VariantKey& key, double r) {
  for (double c : probes<F>()) {
    const double s = roundNearest(std::sqrt(std::fmax(0.0, 1.0 - c * c)), F);
    const double d = evaluateD<Nearest<F>>(plan, key, r, c, s).v;
    if (!std::isfinite(d) || (c == 1.0 && !(d > 0))) return false;
  }
  return true;
}

template <Format F>
double nextUp(double x) {
  return roundUp(std::nextafter(x, kInf), F);
}

// The smallest format value r* in (0, 1] with acceptable(r) for r* and for every probed
// r above it (bisection, then a check of 256 log-spaced roughnesses and the 64 format values
// above r*; a failure restarts the bisection above it). 1 when even r = 1 fails.
template <Format F>
double minimumRoughness(const TermPlan& plan, const VariantKey& key) {
  if (!acceptable<F>(plan, key, 1.0)) return 1.0;
  double floor = traits(F).minNormal();
  for (int attempt = 0; attempt < 64; ++attempt) {
    double lo = floor, hi = 1.0;
    if (acceptable<F>(plan, key, lo)) hi = lo;
    while (nextUp<F>(lo) < hi) {
      double mid = roundNearest(std::sqrt(lo * hi), F);
      if (mid <= lo) mid = nextUp<F>(lo);
      if (mid >= hi) mid = roundDown(std::nextafter(hi, 0.0), F);
      (acceptable<F>(plan, key, mid) ? hi : lo) = mid;
    }
    double failed = 0;
    double x = hi;
    for (int k = 0; k < 64 && x < 1.0 && !failed; ++k, x = nextUp<F>(x))
      if (!acceptable<F>(plan, key, x)) failed = x;
    for (int k = 1; k <= 256 && !failed; ++k) {
      const double y = roundNearest(hi * std::pow(1.0 / hi, k / 256.0), F);
      if (!acceptable<F>(plan, key, y)) failed = y;
    }
    if (!failed) return hi;
    floor = failed;
  }
  return 1.0;
}

}  // namespace
}  // namespace ref

namespace {

// The plan clamp=auto probes: the key's own NDF and remap, r fed directly, no dclamp.
TermPlan probePlan(const VariantKey& key, VariantKey& probe) {
  probe = key;
  probe[Axis::clamp] = {"auto", 0.0};            // a placeholder: the probe feeds r itself
  probe[Axis::dclamp] = {"none", std::nullopt};  // the bound is the NDF's own (memoized per ndf, remap)
  return planFor(probe);
}

double derivedMinimumRoughness(const VariantKey& key, Precision precision) {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, std::string, Precision>, double> memo;
  const auto id = std::make_tuple(key[Axis::ndf].value, key[Axis::remap].value, precision);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = memo.find(id); it != memo.end()) return it->second;
  }
  VariantKey probe;
  const TermPlan plan = probePlan(key, probe);
  const double r = precision == Precision::fp16 ? ref::minimumRoughness<ref::Format::fp16>(plan, probe)
                                                : ref::minimumRoughness<ref::Format::fp32>(plan, probe);
  std::lock_guard<std::mutex> lock(mutex);
  memo.emplace(id, r);
  return r;
}

}  // namespace

bool autoClampHolds(const VariantKey& key, Precision precision, double r) {
  VariantKey probe;
  const TermPlan plan = probePlan(key, probe);
  return precision == Precision::fp16 ? ref::acceptable<ref::Format::fp16>(plan, probe, r)
                                      : ref::acceptable<ref::Format::fp32>(plan, probe, r);
}

VariantKey resolvedFor(const VariantKey& key, Precision precision) {
  VariantKey out = key;
  if (key.is(Axis::clamp, "auto")) out[Axis::clamp].param = derivedMinimumRoughness(key, precision);
  return out;
}

std::vector<std::string> derivationNotes(const VariantKey& resolved, Precision precision) {
  std::vector<std::string> notes;
  if (!resolved.is(Axis::clamp, "auto") || !resolved[Axis::clamp].param) return notes;
  const double r = *resolved[Axis::clamp].param;
  VariantKey probe = resolved;
  probe[Axis::dclamp] = {"none", std::nullopt};
  const TermPlan plan = planFor(probe);
  const std::string d(plan[Slot::D]->templateName), p(name(precision));
  notes.push_back(fmt::format("clamp=auto: r >= {} (exactly, a {} value), derived by brdfgen for ndf={}, remap={}, {}:",
                              formatNumber(r), p, resolved[Axis::ndf].value, resolved[Axis::remap].value, p));
  if (r >= 1.0) {
    notes.push_back(fmt::format("  no roughness keeps {} finite in {}; the clamp is r >= 1.", d, p));
    return notes;
  }
  notes.push_back(
      fmt::format("  the smallest perceptual roughness for which {} stays finite at every n.h and nonzero at", d));
  notes.push_back(
      fmt::format("  its peak when every operation rounds to nearest {} and subnormals flush to zero (bisected", p));
  notes.push_back("  on r over the reference's own D: model/auto_clamp.cpp). Below it the highlight turns inf or NaN.");
  return notes;
}

}  // namespace brdfgen
