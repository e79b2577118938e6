// The fast interval judge (model/interval.h, format.h) against the
// implementation it replaced, frozen in conformance/tests/oracle/ (namespace
// brdfgen::oracle, untouched but for its namespace): every bound (lo, hi) and every NaN
// flag must be the same, bit for bit, in the spec tier and in the warn tier
// (warnLooseness). Compared are every local of brdf_direct (h, D, F, G, V, spec, ...) and
// its result, over every vector category, every preset and both formats, the key's
// equivalent spellings and the workflow inputs, every key of the pairwise set, and the
// interval operations one by one on awkward operands (zeros of both signs, subnormals,
// infinities, overflow, NaN flags).
//
// Sizes: BoundIdentity.* (the default run, ~15 s on one loaded core of the build machine
// class) compares >= 10^5 (vector, preset, format) triples and >= 5 * 10^4 of the pairwise
// set, each in both tiers; BoundIdentityFull.* (CTest label `full`: BoundIdentity1e6, or
// `--gtest_also_run_disabled_tests --gtest_filter='BoundIdentityFull.*'`) >= 10^6 and
// >= 1.5 * 10^5, about 4 minutes there.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "conformance/judge/verdict.h"
#include "conformance/tests/oracle/interval.h"  // the frozen implementation, brdfgen::oracle
#include "conformance/vectors/vectors.h"
#include "gen/pairwise.h"
#include "model/brdf_direct.h"
#include "model/equivalence.h"
#include "model/interval.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

using ref::Format;

template <Format F>
struct OracleOf;
template <>
struct OracleOf<Format::fp32> {
  using type = oracle::Interval<oracle::Format::fp32>;
};
template <>
struct OracleOf<Format::fp16> {
  using type = oracle::Interval<oracle::Format::fp16>;
};

uint64_t bits(double x) { return std::bit_cast<uint64_t>(x); }

// Equal bit for bit; a NaN bound (none is expected) equals any NaN.
bool same(double a, double b) { return bits(a) == bits(b) || (std::isnan(a) && std::isnan(b)); }

template <class New, class Old>
bool sameInterval(const New& n, const Old& o) {
  return same(n.lo, o.lo) && same(n.hi, o.hi) && n.nan == o.nan;
}

template <class New, class Old>
std::string show(const New& n, const Old& o) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "new [%a, %a]%s vs oracle [%a, %a]%s", n.lo, n.hi, n.nan ? " nan" : "", o.lo, o.hi,
                o.nan ? " nan" : "");
  return buf;
}

template <class T>
ref::Inputs<T> inputsOf(const vectors::BrdfInput& in, bool workflowF0) {
  auto v3 = [](const float* f) { return ref::Vec3<T>(T(f[0]), T(f[1]), T(f[2])); };
  ref::Inputs<T> r;
  r.n = v3(in.n);
  r.v = v3(in.v);
  r.l = v3(in.l);
  r.albedo = v3(in.albedo);
  r.roughness = T(in.roughness);
  r.metalness = T(in.metalness);
  r.f0 = v3(in.f0);
  if (workflowF0) r.f0 = mix(ref::Vec3<T>(T(0.04), T(0.04), T(0.04)), r.albedo, r.metalness);
  return r;
}

// Every local and the result, as (name, interval) pairs in one order for both types.
template <class T, class Fn>
void forEachLocal(const ref::Locals<T>& L, const ref::Vec3<T>& out, Fn f) {
  auto v = [&](const char* name, const ref::Vec3<T>& x) {
    f(name, 0, x.x);
    f(name, 1, x.y);
    f(name, 2, x.z);
  };
  v("h", L.h);
  v("F", L.F);
  v("spec", L.spec);
  v("diffuse", L.diffuse);
  f("NdotH", 0, L.NdotH);
  f("NdotL", 0, L.NdotL);
  f("VdotH", 0, L.VdotH);
  f("NdotV", 0, L.NdotV);
  f("r", 0, L.r);
  f("alpha", 0, L.alpha);
  f("a2", 0, L.a2);
  f("D", 0, L.D);
  f("f90", 0, L.f90);
  f("G", 0, L.G);
  f("V", 0, L.V);
  f("Fd", 0, L.Fd);
  v("brdf_direct", out);
}

struct Tally {
  uint64_t vectors = 0, mismatches = 0;
  std::string first;
};

// One vector, one spelling, the current looseness: every local of both implementations.
template <Format F>
void compareVector(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in, ref::Spelling spelling,
                   bool workflowF0, const std::string& where, Tally& t) {
  using New = ref::Interval<F>;
  using Old = typename OracleOf<F>::type;
  const ref::Locals<New> ln = ref::brdf_locals(plan, key, inputsOf<New>(in, workflowF0), spelling);
  const ref::Locals<Old> lo = ref::brdf_locals(plan, key, inputsOf<Old>(in, workflowF0), spelling);
  const ref::Inputs<New> inN = inputsOf<New>(in, workflowF0);
  const ref::Inputs<Old> inO = inputsOf<Old>(in, workflowF0);
  const auto outN = plan.has(Slot::diffuse) ? ln.diffuse * inN.albedo + ln.spec : ln.spec;
  const auto outO = plan.has(Slot::diffuse) ? lo.diffuse * inO.albedo + lo.spec : lo.spec;
  std::vector<std::pair<const char*, New>> a;
  std::vector<Old> b;
  a.reserve(32);
  b.reserve(32);
  forEachLocal(ln, outN, [&](const char* name, int, const New& x) { a.push_back({name, x}); });
  forEachLocal(lo, outO, [&](const char*, int, const Old& x) { b.push_back(x); });
  for (size_t i = 0; i < a.size(); ++i) {
    if (sameInterval(a[i].second, b[i])) continue;
    if (t.mismatches++ == 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "n=(%a,%a,%a) v=(%a,%a,%a) l=(%a,%a,%a) r=%a m=%a", in.n[0], in.n[1], in.n[2],
                    in.v[0], in.v[1], in.v[2], in.l[0], in.l[1], in.l[2], in.roughness, in.metalness);
      t.first = where + ", " + a[i].first + ": " + show(a[i].second, b[i]) + " at " + buf;
    }
  }
}

// Both tiers: the spec (looseness 0) and the warn tier, set in both implementations.
template <Format F>
void compareBothTiers(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in, ref::Spelling spelling,
                      bool workflowF0, const std::string& where, Tally& t) {
  compareVector<F>(plan, key, in, spelling, workflowF0, where + " (spec)", t);
  ++t.vectors;  // one (vector, key, format, spelling), compared in both tiers
  const double k = ref::warnLooseness(F);
  ref::LoosenessScope a(k);
  oracle::LoosenessScope b(k);
  compareVector<F>(plan, key, in, spelling, workflowF0, where + " (warn tier)", t);
}

// `perCategory` vectors of every category (the fixed ones up to their size), rounded to the
// format as check rounds them.
std::vector<std::pair<std::string, vectors::BrdfInput>> vectorsOf(uint64_t perCategory, Format f, uint64_t seed) {
  std::vector<std::pair<std::string, vectors::BrdfInput>> out;
  for (const auto& c : vectors::categories()) {
    const uint64_t n = c.fixedCount ? std::min(c.fixedCount, perCategory) : perCategory;
    for (uint64_t i = 0; i < n; ++i) out.push_back({std::string(c.name), conformance::roundInput(c.make(seed, i), f)});
  }
  return out;
}

template <Format F>
Tally compareKey(const VariantKey& unresolved, uint64_t perCategory, uint64_t seed, bool spellings) {
  const Precision precision = F == Format::fp16 ? Precision::fp16 : Precision::fp32;
  const VariantKey key = resolvedFor(unresolved, precision);
  const TermPlan plan = planFor(key);
  Tally t;
  const auto vs = vectorsOf(perCategory, F, seed);
  for (size_t i = 0; i < vs.size(); ++i) {
    const std::string where = key.str() + " " + std::string(name(precision)) + " " + vs[i].first;
    compareBothTiers<F>(plan, key, vs[i].second, {}, false, where, t);
    if (!spellings || i % 8 != 0) continue;
    // every eighth vector: the workflow inputs and each equivalent spelling
    compareBothTiers<F>(plan, key, vs[i].second, {}, true, where + " workflow", t);
    for (const auto& e : equivalentSpellings(key))
      compareBothTiers<F>(planFor(e.key), e.key, vs[i].second, {e.halfAngleFromL, e.hammonMix}, false,
                          where + " as " + e.label, t);
  }
  return t;
}

void expectIdentical(const Tally& t, uint64_t atLeast) {
  EXPECT_EQ(t.mismatches, 0u) << "first: " << t.first;
  EXPECT_GE(t.vectors, atLeast);
}

// Presets x formats x categories: `perCategory` vectors of each.
void presetsCase(uint64_t perCategory, uint64_t seed, uint64_t atLeast) {
  Tally all;
  for (const auto& p : presets())
    for (Format f : {Format::fp32, Format::fp16}) {
      const Tally t = f == Format::fp32 ? compareKey<Format::fp32>(presetKey(p.name), perCategory, seed, true)
                                        : compareKey<Format::fp16>(presetKey(p.name), perCategory, seed, true);
      EXPECT_EQ(t.mismatches, 0u) << p.name << ": " << t.first;
      all.vectors += t.vectors;
      all.mismatches += t.mismatches;
    }
  std::printf("bound identity: %llu vectors x keys x formats (each in both tiers), %llu mismatches\n",
              static_cast<unsigned long long>(all.vectors), static_cast<unsigned long long>(all.mismatches));
  expectIdentical(all, atLeast);
}

void pairwiseCase(uint64_t perCategory, uint64_t atLeast) {
  Tally all;
  for (const auto& key : pairwiseKeys().keys)
    for (Format f : {Format::fp32, Format::fp16}) {
      const Tally t = f == Format::fp32 ? compareKey<Format::fp32>(key, perCategory, 5, false)
                                        : compareKey<Format::fp16>(key, perCategory, 5, false);
      EXPECT_EQ(t.mismatches, 0u) << key.str() << ": " << t.first;
      all.vectors += t.vectors;
      all.mismatches += t.mismatches;
    }
  std::printf("bound identity, pairwise keys: %llu vectors x keys x formats (both tiers), %llu mismatches\n",
              static_cast<unsigned long long>(all.vectors), static_cast<unsigned long long>(all.mismatches));
  expectIdentical(all, atLeast);
}

// ---- the operations one by one ----------------------------------------------------------

// An awkward double for format F: zeros of both signs, subnormals, the format's edges, its
// values and values between them, infinities, huge and tiny doubles.
double operand(uint64_t i, uint64_t stream, Format f) {
  const uint64_t h = vectors::hash64(11, i, stream);
  const double mx = ref::traits(f).maxFinite, mn = ref::traits(f).minNormal(), ms = ref::traits(f).minSubnormal();
  const double special[] = {0.0, -0.0, 1.0,       -1.0,       0.5,    2.0,    mx,        -mx, mn,   -mn,
                            ms,  -ms,  ref::kInf, -ref::kInf, 1e-300, -1e300, 0x1p-1030, 3.0, 0.04, 1e-4};
  const double sign = (h >> 63) ? -1.0 : 1.0;
  switch (h % 6) {
    case 0: return special[(h >> 8) % std::size(special)];
    case 1:  // a format value of any binade
      return ref::roundNearest(sign * std::ldexp(1.0 + ((h >> 10) & 0xfffff) * 0x1p-20, int((h >> 40) % 300) - 160), f);
    case 2:  // near 1
      return ref::roundNearest(sign * (1.0 + (double((h >> 8) & 0xffff) - 32768) * 0x1p-16), f);
    case 3:  // a double between format values
      return sign * std::ldexp(1.0 + ((h >> 8) & 0xfffffffffff) * 0x1p-44, int((h >> 52) % 80) - 40);
    case 4:  // subnormal range of the format
      return sign * ms * double((h >> 8) % 4096);
    default: return ref::roundNearest(sign * (double((h >> 8) & 0xffff) * 0x1p-12), f);
  }
}

template <Format F>
void compareOperations(uint64_t count) {
  using New = ref::Interval<F>;
  using Old = typename OracleOf<F>::type;
  uint64_t mismatches = 0, checked = 0;
  std::string first;
  for (uint64_t i = 0; i < count; ++i) {
    double x[6];
    for (int k = 0; k < 6; ++k) x[k] = operand(i, k, F);
    auto iv = [&](int k) {  // an interval from x[k], x[k + 1]: a point, exact(), or a literal
      const uint64_t h = vectors::hash64(13, i, k);
      const double a = std::fmin(x[k], x[k + 1]), b = std::fmax(x[k], x[k + 1]);
      const bool nan = h % 17 == 0;
      switch (h % 3) {
        case 0: return std::pair<New, Old>(New(x[k]), Old(x[k]));
        case 1: return std::pair<New, Old>(New::exact(a, b, nan), Old::exact(a, b, nan));
        default: {
          New n(a);
          Old o(a);
          n.hi = ref::roundUp(b, F);
          o.hi = n.hi;
          n.nan = o.nan = nan;
          return std::pair<New, Old>(n, o);
        }
      }
    };
    const auto [an, ao] = iv(0);
    const auto [bn, bo] = iv(2);
    const auto [cn, co] = iv(4);
    auto check = [&](const char* op, const New& n, const Old& o) {
      ++checked;
      if (sameInterval(n, o)) return;
      if (mismatches++ == 0)
        first = std::string(op) + " of " + show(an, ao) + " and " + show(bn, bo) + ": " + show(n, o);
    };
    for (double k : {0.0, ref::warnLooseness(F)}) {
      ref::LoosenessScope s1(k);
      oracle::LoosenessScope s2(k);
      check("+", an + bn, ao + bo);
      check("-", an - bn, ao - bo);
      check("*", an * bn, ao * bo);
      check("/", an / bn, ao / bo);
      check("* literal", an * x[3], ao * x[3]);
      check("/ literal", x[3] / bn, x[3] / bo);
      check("max", max(an, bn), max(ao, bo));
      check("min", min(an, bn), min(ao, bo));
      check("clamp", clamp(an, bn, cn), clamp(ao, bo, co));
      check("saturate", saturate(an), saturate(ao));
      check("abs", abs(an), abs(ao));
      check("-x", -an, -ao);
      check("rsqrt", rsqrt(an), rsqrt(ao));
      check("sqrt", sqrt(an), sqrt(ao));
      check("exp", exp(an), exp(ao));
      check("exp2", exp2(an), exp2(ao));
      check("log", log(an), log(ao));
      check("log2", log2(an), log2(ao));
      check("pow", pow(an, bn), pow(ao, bo));
      check("mix", mix(an, bn, cn), mix(ao, bo, co));
      check("hull", hull(an, bn), hull(ao, bo));
      const ref::Vec3<New> un(an, bn, cn), vn(bn, cn, an);
      const ref::Vec3<Old> uo(ao, bo, co), vo(bo, co, ao);
      check("dot", dot(un, vn), dot(uo, vo));
      const auto nn = normalize(un);
      const auto no = normalize(uo);
      check("normalize.x", nn.x, no.x);
      check("normalize.y", nn.y, no.y);
      check("normalize.z", nn.z, no.z);
      check("rounded", New::rounded(x[0], x[1], false), Old::rounded(x[0], x[1], false));
      const double wa = std::fmin(x[0], x[1]), wb = std::fmax(x[0], x[1]);
      check("withinUlps", New::withinUlps(wa, -1, wb, 1, 2.5, false), Old::withinUlps(wa, -1, wb, 1, 2.5, false));
    }
  }
  EXPECT_EQ(mismatches, 0u) << "first: " << first;
  EXPECT_GE(checked, count * 50);
}

TEST(BoundIdentity, OperationsOnAwkwardOperands) {
  compareOperations<Format::fp32>(100000);
  compareOperations<Format::fp16>(100000);
}

// The roundings of format.h against the oracle's, on the same awkward doubles.
TEST(BoundIdentity, Roundings) {
  for (Format f : {Format::fp32, Format::fp16}) {
    const auto of = f == Format::fp32 ? oracle::Format::fp32 : oracle::Format::fp16;
    for (uint64_t i = 0; i < 400000; ++i) {
      const double x = operand(i, 7, f);
      ASSERT_EQ(bits(ref::roundDown(x, f)), bits(oracle::roundDown(x, of))) << std::hexfloat << x;
      ASSERT_EQ(bits(ref::roundUp(x, f)), bits(oracle::roundUp(x, of))) << std::hexfloat << x;
      ASSERT_EQ(bits(ref::nextDown(x)), bits(oracle::nextDown(x))) << std::hexfloat << x;
      ASSERT_EQ(bits(ref::nextUp(x)), bits(oracle::nextUp(x))) << std::hexfloat << x;
      ASSERT_EQ(bits(ref::quantum(x, f)), bits(oracle::quantum(x, of))) << std::hexfloat << x;
      ASSERT_EQ(bits(ref::roundNearest(x, f)), bits(oracle::roundNearest(x, of))) << std::hexfloat << x;
    }
  }
}

// 2 000 vectors of each category: every preset, both formats, both tiers, with the workflow
// inputs and the equivalent spellings on every eighth.
TEST(BoundIdentity, EveryPresetFormatAndCategory) { presetsCase(2500, 1, 100000); }

TEST(BoundIdentity, PairwiseKeys) { pairwiseCase(100, 50000); }

// The >= 10^6 version: CTest label `full` (conformance/tests/CMakeLists.txt).
TEST(BoundIdentityFull, DISABLED_EveryPresetFormatAndCategory) { presetsCase(50000, 2, 1000000); }
TEST(BoundIdentityFull, DISABLED_PairwiseKeys) { pairwiseCase(1000, 150000); }

}  // namespace
}  // namespace brdfgen
