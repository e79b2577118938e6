// The filtered judge (model/lanes/bracket.h, verdict.h's judgeBatchFiltered, check's judgeAll):
//  - FilterBrackets: on every preset, both formats and every vector category, each bracket the
//    filter certifies lies as it claims about the full judge's interval: [m - r, m + r] inside
//    [lo, hi], [lo, hi] inside [m - R, m + R], m the model's value bit for bit; and a mutant whose
//    inner radius is 4 times too wide is caught; pow's rule for a small base (powFromTheTop) holds
//    bound by bound against Interval<F>'s pow where the base's interval reaches 0 or spans binades;
//  - FilteredJudge: device values at, inside and just outside the intervals get the same verdict,
//    spelling, flags, error figures, reference and device values from the filtered judge as from
//    the full one, every other field too where the filter left the vector to the full judge, and
//    a margin bound no smaller than the full judge's margin where it decided it;
//  - FilteredCheck: check's tallies on lavapipe with and without the filter, past the resolution
//    sample's prefix: every figure the same but the resolution, which is over the sample.
// Sizes: 20 000 random vectors and every enumerated one per preset and format here; FilterFull.*
// (CTest label `full`: Filter1e6) 10^6 random vectors per preset and format.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "conformance/check/check.h"
#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"
#include "conformance/judge/verdict.h"
#include "conformance/parallel.h"
#include "conformance/tests/device_test.h"
#include "conformance/vectors/vectors.h"
#include "model/interval.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

using ref::Format;

uint64_t bits(double x) { return std::bit_cast<uint64_t>(x); }
bool same(double a, double b) { return bits(a) == bits(b) || (std::isnan(a) && std::isnan(b)); }

// Every category's vectors, the random one's `random` of them, rounded to the format.
std::vector<vectors::BrdfInput> vectorsFor(Format f, uint64_t random, std::vector<uint8_t>* categories = nullptr) {
  vectors::Selection s = vectors::defaultSelection();
  s.randomCount = random;
  vectors::VectorStream stream(s);
  std::vector<vectors::BrdfInput> out(stream.total());
  std::vector<uint8_t> cat(stream.total());
  size_t n = 0;
  while (size_t k = stream.next(std::span(out).subspan(n), std::span(cat).subspan(n))) n += k;
  out.resize(n);
  cat.resize(n);
  for (auto& x : out) x = conformance::roundInput(x, f);
  if (categories) *categories = cat;
  return out;
}

struct Containment {
  uint64_t channels = 0, claimed = 0, innerOutside = 0, outerInside = 0, modelDiffers = 0;
};

// The brackets of `in` (lanes() at a time; the tail is dropped) against judgeBatch's intervals.
template <Format F>
Containment containment(const std::string& preset, const std::vector<vectors::BrdfInput>& in, double innerScale) {
  const VariantKey key = resolvedFor(presetKey(preset), F == Format::fp32 ? Precision::fp32 : Precision::fp16);
  const auto setup = conformance::judgeSetup(key, F, false);
  const size_t k = static_cast<size_t>(conformance::judge_lanes::lanes()), n = in.size() / k * k;
  std::vector<float> device(3 * n, 0.0f);
  std::vector<conformance::Judgement> full(n);
  conformance::judgeBatch(setup, std::span(in).first(n), device.data(), 3, full.data());
  Containment c;
  conformance::judge_lanes::BracketForTest b[conformance::judge_lanes::kMaxLanes];
  for (size_t i = 0; i < n; i += k) {
    conformance::judge_lanes::bracketsForTest<F>(setup.plan, setup.key, &in[i], false, innerScale, b);
    for (size_t l = 0; l < k; ++l)
      for (int ch = 0; ch < 3; ++ch) {
        const conformance::Judgement& j = full[i + l];
        ++c.channels;
        if (!same(b[l].m[ch], j.reference[ch])) ++c.modelDiffers;
        if (b[l].bad[ch]) continue;
        ++c.claimed;
        const double m = b[l].m[ch], r = b[l].r[ch], R = b[l].R[ch];
        if (!(j.lo[ch] <= m - r && m + r <= j.hi[ch])) ++c.innerOutside;
        if (!(j.lo[ch] >= m - R && j.hi[ch] <= m + R)) ++c.outerInside;
      }
  }
  return c;
}

template <Format F>
void expectContainment(uint64_t random) {
  if (!conformance::judge_lanes::available()) GTEST_SKIP() << "this CPU has no lanes (AVX2): the filter is off";
  const auto in = vectorsFor(F, random);
  const auto& all = presets();
  std::vector<Containment> found(all.size());
  conformance::parallelFor(all.size(), [&](size_t i) { found[i] = containment<F>(std::string(all[i].name), in, 1.0); });
  for (size_t i = 0; i < all.size(); ++i) {
    const Containment& c = found[i];
    const auto& name = all[i].name;
    EXPECT_EQ(c.innerOutside, 0u) << name << ": an inner bracket reaches outside the interval";
    EXPECT_EQ(c.outerInside, 0u) << name << ": an interval reaches outside its outer bracket";
    EXPECT_EQ(c.modelDiffers, 0u) << name << ": the bracket's model value is not the model's";
    // the filter must claim something, or it decides nothing
    EXPECT_GT(c.claimed, c.channels / 2) << name << ": " << c.claimed << " of " << c.channels << " claimed";
  }
}

TEST(FilterBrackets, HoldTheirClaimsOnEveryPresetAndCategoryFp32) { expectContainment<Format::fp32>(20000); }
TEST(FilterBrackets, HoldTheirClaimsOnEveryPresetAndCategoryFp16) { expectContainment<Format::fp16>(20000); }

TEST(FilterBrackets, AnInnerRadiusFourTimesTooWideIsCaught) {
  if (!conformance::judge_lanes::available()) GTEST_SKIP() << "this CPU has no lanes (AVX2): the filter is off";
  const auto in = vectorsFor(Format::fp32, 20000);
  const Containment c = containment<Format::fp32>("lecture", in, 4.0);
  EXPECT_GT(c.innerOutside, 0u);
}

// pow's bracket where its own rule gives up (model/lanes/bracket.h, powFromTheTop): a base
// below 1/2 whose interval reaches 0 or below, or spans so many binades that exp2's rule
// does not hold (1 - v.h near v.h = 1 in fp16), to a literal exponent. Against Interval<F>'s pow
// of the same base, bound by bound, on bases drawn across those cases; and the bracket must
// claim them (the rule decides them), not leave them to the full judge.
template <Format F>
void expectPowFromTheTop() {
  if (!conformance::judge_lanes::available()) GTEST_SKIP() << "this CPU has no lanes (AVX2): the filter is off";
  const size_t k = static_cast<size_t>(conformance::judge_lanes::lanes());
  uint64_t state = 0x9e3779b97f4a7c15ull;
  auto uniform = [&] {  // in [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  uint64_t lanesTried = 0, reachingZero = 0, claimedReachingZero = 0, outside = 0;
  std::string first;
  for (double y : {5.0, 2.0, 1.0, 0.5, 2.2}) {
    for (int batch = 0; batch < 4000; ++batch) {
      ref::Interval<F> x[conformance::judge_lanes::kMaxLanes];
      double mx[conformance::judge_lanes::kMaxLanes];
      for (size_t l = 0; l < k; ++l) {
        // a model value in (0, 0.12) from 2^-21 up (uniform in its exponent), and bounds either
        // side of it: below by up to twice it (so three in ten bases reach 0 or below), above by up
        // to a quarter of it (so the bracket's top, m + R <= 4m, stays below 1/2)
        const double m = std::ldexp(0.12, -static_cast<int>(20 * uniform())) * (0.5 + 0.5 * uniform());
        const double lo = ref::roundDown(m - 2 * m * uniform() * uniform() * 1.5, F);
        const double hi = std::min(ref::roundUp(m + 0.25 * m * uniform(), F), std::nextafter(0.5, 0.0));
        x[l] = ref::Interval<F>::exact(std::min(lo, m), std::max(hi, m));
        mx[l] = m;
      }
      conformance::judge_lanes::BracketForTest b[conformance::judge_lanes::kMaxLanes];
      conformance::judge_lanes::bracketPowForTest<F>(x, mx, y, b);
      for (size_t l = 0; l < k; ++l) {
        ++lanesTried;
        const ref::Interval<F> p = ref::pow(x[l], y);
        const bool reaches = x[l].lo <= 0;
        reachingZero += reaches;
        if (b[l].bad[0]) continue;
        claimedReachingZero += reaches;
        const double m = b[l].m[0], r = b[l].r[0], R = b[l].R[0];
        if (!(p.lo <= m - r && m + r <= p.hi && m - R <= p.lo && p.hi <= m + R) && outside++ == 0)
          first = fmt::format("pow([{:a}, {:a}] about {:a}, {}): [{:a}, {:a}], bracket m {:a} r {:a} R {:a}", x[l].lo,
                              x[l].hi, mx[l], y, p.lo, p.hi, m, r, R);
      }
    }
  }
  EXPECT_EQ(outside, 0u) << first;
  EXPECT_GT(reachingZero, lanesTried / 5);
  EXPECT_EQ(claimedReachingZero, reachingZero) << "the rule must decide the bases that reach 0";
}
TEST(FilterBrackets, PowOfASmallBaseFromTheTopOfItsIntervalFp32) { expectPowFromTheTop<Format::fp32>(); }
TEST(FilterBrackets, PowOfASmallBaseFromTheTopOfItsIntervalFp16) { expectPowFromTheTop<Format::fp16>(); }

// Device values at and around each vector's interval: the model, the interval's ends, the
// floats just outside them, points a quarter and three quarters across, in turn per channel.
std::vector<float> devicesAround(const std::vector<conformance::Judgement>& full) {
  std::vector<float> d(3 * full.size());
  for (size_t i = 0; i < full.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const auto& j = full[i];
      const double lo = j.lo[c], hi = j.hi[c], m = j.reference[c];
      double x = m;
      switch ((i + 2 * c) % 8) {
        case 0: x = m; break;
        case 1: x = lo; break;
        case 2: x = hi; break;
        case 3: x = std::nextafter(static_cast<float>(lo), -INFINITY); break;
        case 4: x = std::nextafter(static_cast<float>(hi), INFINITY); break;
        case 5: x = lo + 0.25 * (hi - lo); break;
        case 6: x = lo + 0.75 * (hi - lo); break;
        case 7: x = m + 0.01 * (hi - m); break;
      }
      if (!std::isfinite(lo) || !std::isfinite(hi) || i % 2 == 0) x = m;  // every other vector at the model
      d[3 * i + c] = static_cast<float>(x);
    }
  return d;
}

struct VerdictComparison {
  uint64_t mismatches = 0, certified = 0, counted = 0;
  std::string first;  // the first mismatch
};

template <Format F>
VerdictComparison compareVerdicts(const std::string& preset, const std::vector<vectors::BrdfInput>& in) {
  const VariantKey key = resolvedFor(presetKey(preset), F == Format::fp32 ? Precision::fp32 : Precision::fp16);
  const auto setup = conformance::judgeSetup(key, F, false);
  std::vector<float> zero(3 * in.size(), 0.0f);
  std::vector<conformance::Judgement> full(in.size()), filtered(in.size());
  conformance::judgeBatch(setup, in, zero.data(), 3, full.data());
  const std::vector<float> d = devicesAround(full);
  conformance::judgeBatch(setup, in, d.data(), 3, full.data());
  std::vector<double> cap(in.size(), 2.0);                 // any margin: every certified vector is decided
  for (size_t i = 0; i < in.size(); i += 97) cap[i] = -1;  // and some left to the full judge
  VerdictComparison v;
  conformance::judgeBatchFiltered(setup, in, d.data(), 3, cap.data(), filtered.data(), &v.certified);
  for (size_t i = 0; i < in.size(); ++i) {
    const auto &a = full[i], &b = filtered[i];
    bool ok = a.verdict == b.verdict && a.spelling == b.spelling && a.deviceNonFinite == b.deviceNonFinite &&
              a.modelNonFinite == b.modelNonFinite && a.unbounded == b.unbounded && same(a.relError, b.relError) &&
              same(a.ulpError, b.ulpError);
    for (int c = 0; c < 3; ++c) ok = ok && same(a.reference[c], b.reference[c]) && same(a.device[c], b.device[c]);
    if (b.certified) {
      ++v.counted;
      ok = ok && cap[i] >= 0 && a.verdict == conformance::Verdict::pass && !std::isnan(a.margin) &&
           a.margin <= b.marginBound;
    } else {
      ok = ok && same(a.margin, b.margin) && same(a.resolution, b.resolution);
      for (int c = 0; c < 3; ++c) ok = ok && same(a.lo[c], b.lo[c]) && same(a.hi[c], b.hi[c]);
    }
    if (!ok && v.mismatches++ == 0)
      v.first = "vector " + std::to_string(i) + ": certified " + std::to_string(b.certified) + ", margin " +
                std::to_string(a.margin) + " <= " + std::to_string(b.marginBound);
  }
  return v;
}

template <Format F>
void expectSameVerdicts(uint64_t random) {
  if (!conformance::judge_lanes::available()) GTEST_SKIP() << "this CPU has no lanes (AVX2): the filter is off";
  const auto in = vectorsFor(F, random);
  const auto& all = presets();
  std::vector<VerdictComparison> found(all.size());
  conformance::parallelFor(all.size(), [&](size_t i) { found[i] = compareVerdicts<F>(std::string(all[i].name), in); });
  uint64_t certifiedAll = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(found[i].mismatches, 0u) << all[i].name << ": the filtered judgement differs, first at "
                                       << found[i].first;
    EXPECT_EQ(found[i].counted, found[i].certified) << all[i].name;
    certifiedAll += found[i].certified;
  }
  // every other vector is at the model's value (rounded to a float): most of those decided
  EXPECT_GT(certifiedAll, all.size() * in.size() / 4);
}

TEST(FilteredJudge, SameVerdictsAndFiguresAsTheFullJudgeFp32) { expectSameVerdicts<Format::fp32>(20000); }
TEST(FilteredJudge, SameVerdictsAndFiguresAsTheFullJudgeFp16) { expectSameVerdicts<Format::fp16>(20000); }

// ---- at full size (CTest label full) ------------------------------------------------------
// DISABLED_ so that the suite's own entry (FilterFull, a minute or more per format) stays out of
// a plain run of the test binary; CTest Filter1e6 runs them with --gtest_also_run_disabled_tests.
TEST(FilterFull, DISABLED_BracketsHoldTheirClaimsOn1e6VectorsFp32) { expectContainment<Format::fp32>(1000000); }
TEST(FilterFull, DISABLED_BracketsHoldTheirClaimsOn1e6VectorsFp16) { expectContainment<Format::fp16>(1000000); }
TEST(FilterFull, DISABLED_SameVerdictsOn1e6VectorsFp32) { expectSameVerdicts<Format::fp32>(1000000); }
TEST(FilterFull, DISABLED_SameVerdictsOn1e6VectorsFp16) { expectSameVerdicts<Format::fp16>(1000000); }

// ---- check, with and without the filter ---------------------------------------------------
class FilteredCheck : public testing::VulkanDeviceTest {};

void expectSameTally(const conformance::CategoryTally& a, const conformance::CategoryTally& b, const std::string& at) {
  EXPECT_EQ(a.vectors, b.vectors) << at;
  EXPECT_EQ(a.pass, b.pass) << at;
  EXPECT_EQ(a.warn, b.warn) << at;
  EXPECT_EQ(a.fail, b.fail) << at;
  EXPECT_EQ(a.deviceNonFinite, b.deviceNonFinite) << at;
  EXPECT_EQ(a.modelNonFinite, b.modelNonFinite) << at;
  EXPECT_EQ(a.unbounded, b.unbounded) << at;
  EXPECT_EQ(bits(a.maxRelError), bits(b.maxRelError)) << at;
  EXPECT_EQ(bits(a.sumRelError), bits(b.sumRelError)) << at;
  EXPECT_EQ(bits(a.maxUlpError), bits(b.maxUlpError)) << at;
  EXPECT_EQ(a.findings, b.findings) << at;
  EXPECT_EQ(a.unstable, b.unstable) << at;
  EXPECT_EQ(a.unstableTerms, b.unstableTerms) << at;
  EXPECT_EQ(a.spellings, b.spellings) << at;
  EXPECT_EQ(bits(a.maxMargin), bits(b.maxMargin)) << at;
  EXPECT_EQ(a.marginVectors, b.marginVectors) << at;
}

// lecture fp32: the filter decides nearly every vector it is asked about; lecture fp16 and ue4 fp32
// (whose device values sit so near the centre that the margin bound rarely stays under the
// maximum): it decides fewer, and check turns it off after its trial. The figures are the same.
TEST_F(FilteredCheck, EveryFigureButTheResolutionIsTheFullJudges) {
  const std::pair<const char*, Precision> runs[] = {
      {"lecture", Precision::fp32}, {"lecture", Precision::fp16}, {"ue4", Precision::fp32}};
  for (const auto& [preset, prec] : runs) {
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.label = preset;
    req.precision = prec;
    req.selection.randomCount = conformance::kResolutionPrefix + 100000;
    req.fullJudge = true;
    const auto full = conformance::runCheck(req, *backend_);
    req.fullJudge = false;
    const auto filtered = conformance::runCheck(req, *backend_);
    const std::string at = std::string(preset) + " " + std::string(name(prec));
    ASSERT_EQ(full.categories.size(), filtered.categories.size());
    for (size_t c = 0; c < full.categories.size(); ++c) {
      expectSameTally(full.categories[c], filtered.categories[c], at + " " + full.categories[c].category);
      expectSameTally(full.stressCategories[c], filtered.stressCategories[c], at + " stress");
    }
    expectSameTally(full.total, filtered.total, at + " all");
    EXPECT_EQ(full.failures.size(), filtered.failures.size());
    EXPECT_EQ(full.total.certified, 0u);
    EXPECT_EQ(full.total.outsideResolutionSample, 0u);
    EXPECT_FALSE(full.filterTurnedOff);
    // the random category past the prefix: 15 of 16 vectors outside the sample
    size_t r = 0;
    while (r < filtered.categories.size() && filtered.categories[r].category != "random") ++r;
    ASSERT_LT(r, filtered.categories.size());
    const auto& random = filtered.categories[r];
    const uint64_t outside = 100000u - (100000u + conformance::kResolutionStride - 1) / conformance::kResolutionStride;
    EXPECT_EQ(random.outsideResolutionSample, outside);
    EXPECT_GT(random.certified, 0u) << at;
    if (std::string(preset) == "lecture" && prec == Precision::fp32) {
      EXPECT_GT(random.certified, outside / 10 * 9) << at;
      EXPECT_FALSE(filtered.filterTurnedOff) << at;
    }
    if (filtered.filterTurnedOff) {
      EXPECT_LT(random.certified, outside / 100 * 85) << at;
    }
    // the enumerated categories lie within the prefix: their resolution is every vector's
    for (size_t c = 0; c < filtered.categories.size(); ++c) {
      if (c == r) continue;
      EXPECT_EQ(filtered.categories[c].resolution.count, full.categories[c].resolution.count)
          << filtered.categories[c].category;
    }
  }
}

}  // namespace
}  // namespace brdfgen
