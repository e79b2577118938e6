// The model side of equivalent spellings: builtin alternatives (mix, normalize) in the interval model,
// the equivalence claims of model/equivalence.h on the double model, the contract's domain,
// and the random category's endpoints. No device needed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "conformance/judge/verdict.h"
#include "conformance/vectors/vectors.h"
#include "model/blend_spellings.h"
#include "model/brdf_direct.h"
#include "model/equivalence.h"
#include "model/format.h"
#include "model/interval.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

using ref::Format;
using I16 = ref::Interval16;

double r16(double x) { return ref::roundNearest(x, Format::fp16); }

// mix(x, y, a) lowered as x + (y - x) * a, each operation rounded to fp16 as a device does:
// inside the model's mix for every sample, and (the reason for the alternative) outside the
// spec's own form x * (1 - a) + y * a for some: without the hull this test fails.
TEST(MixAlternatives, TheLoweringXPlusYMinusXTimesAIsAdmittedInFp16) {
  int outsideSpecForm = 0, samples = 0;
  for (double x : {0.0078125, 0.03, 0.25, 0.3, 0.6, 1.5})
    for (double y : {0.01, 0.2, 0.7, 0.9, 1.0, 2.0})
      for (int k = 1; k <= 64; ++k) {
        const double a = r16(1.0 - k * 0x1p-11), xr = r16(x), yr = r16(y);
        const double lowered = r16(xr + r16(r16(yr - xr) * a));
        const I16 ix(xr), iy(yr), ia(a);
        EXPECT_TRUE(mix(ix, iy, ia).contains(lowered)) << x << " " << y << " " << a;
        const I16 specForm = ix * (1.0 - ia) + iy * ia;
        outsideSpecForm += !specForm.contains(lowered);
        ++samples;
      }
  std::printf("  x + (y - x) a outside x (1 - a) + y a's interval on %d of %d fp16 samples\n", outsideSpecForm,
              samples);
  EXPECT_GT(outsideSpecForm, 0) << "the alternative is not needed on these samples: pick others";
}

TEST(MixAlternatives, BothFormsAreInsideAndTheHullIsNoWiderThanTheirUnion) {
  const ref::Interval32 x(0.3), y(0.9), a(0.75);
  const auto m = mix(x, y, a);
  const auto f1 = x * (1.0 - a) + y * a, f2 = x + (y - x) * a;
  EXPECT_EQ(m.lo, std::min(f1.lo, f2.lo));
  EXPECT_EQ(m.hi, std::max(f1.hi, f2.hi));
  EXPECT_FALSE(m.contains(0.3 * 0.25 + 0.9 * 0.75 + 1e-5)) << "mix must stay a few ULPs wide";
}

// normalize as x * inversesqrt(dot(x, x)), in fp32 round-to-nearest (what lavapipe emits):
// inside the model's normalize.
TEST(NormalizeAlternatives, RsqrtLoweringIsAdmitted) {
  for (int i = 0; i < 2000; ++i) {
    const float x[3] = {float(std::sin(i * 0.37) * 3), float(std::cos(i * 1.3)), float(0.1 + i * 1e-3)};
    const float d = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const float rs = 1.0f / std::sqrt(d);  // within inversesqrt's 2 ULP
    const ref::Vec3<ref::Interval32> iv{ref::Interval32(x[0]), ref::Interval32(x[1]), ref::Interval32(x[2])};
    const auto n = normalize(iv);
    EXPECT_TRUE(n.x.contains(x[0] * rs) && n.y.contains(x[1] * rs) && n.z.contains(x[2] * rs)) << i;
  }
}

// Every declared equivalence holds on the model: the key and each spelling of it agree to
// double rounding on random in-contract vectors (where both are finite and n.v, n.l > 0).
TEST(Equivalences, EverySpellingComputesTheSameFunctionOnTheDomain) {
  std::set<std::string> exercised;
  const auto& random = vectors::findCategory("random");
  for (const auto& pr : presets()) {
    const std::string preset(pr.name);
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      const VariantKey key = resolvedFor(presetKey(preset), p);
      const TermPlan plan = planFor(key);
      for (const Spelled& s : equivalentSpellings(key)) {
        // every equivalence the label combines ("l.h for v.h + max(n.h, 0) for saturate(n.h)")
        for (size_t at = 0; at <= s.label.size();) {
          const size_t end = std::min(s.label.find(" + ", at), s.label.size());
          exercised.insert(s.label.substr(at, end - at));
          at = end + 3;
        }
        const TermPlan alt = planFor(s.key);
        double worst = 0;
        for (uint64_t i = 0; i < 3000; ++i) {
          const auto in = random.make(7, i);
          ref::Inputs<double> x;
          x.n = {in.n[0], in.n[1], in.n[2]};
          x.v = {in.v[0], in.v[1], in.v[2]};
          x.l = {in.l[0], in.l[1], in.l[2]};
          x.albedo = {in.albedo[0], in.albedo[1], in.albedo[2]};
          x.f0 = {in.f0[0], in.f0[1], in.f0[2]};
          x.roughness = in.roughness;
          x.metalness = in.metalness;
          if (dot(x.n, x.v) <= 1e-6 || dot(x.n, x.l) <= 1e-6) continue;
          // unit to double precision: the claim is about exact arithmetic on unit vectors
          x.n = normalize(x.n), x.v = normalize(x.v), x.l = normalize(x.l);
          const auto a = ref::brdf_direct(plan, key, x);
          const auto b = ref::brdf_direct(alt, s.key, x, ref::Spelling{s.halfAngleFromL, s.hammonMix, s.cosineMaxZero});
          for (double d : {std::fabs(a.x - b.x) / std::fmax(1e-300, std::fabs(a.x)),
                           std::fabs(a.z - b.z) / std::fmax(1e-300, std::fabs(a.z))})
            if (std::isfinite(d)) worst = std::fmax(worst, d);
        }
        EXPECT_LT(worst, 1e-9) << preset << " as " << s.label;
      }
    }
  }
  // the presets exercise every declared equivalence
  EXPECT_TRUE(exercised.count("ndf=ggx")) << "filament-mobile's Lagrange D as the textbook one";
  EXPECT_TRUE(exercised.count("ndf=ggx-lagrange"));
  EXPECT_TRUE(exercised.count("l.h for v.h"));
  EXPECT_TRUE(exercised.count("denom=clamped:0 (G form)"));
  EXPECT_TRUE(exercised.count("Hammon's sum as mix()"));
  EXPECT_TRUE(exercised.count("max(n.h, 0) for saturate(n.h)"));
}

// Every declared equivalence holds wherever its condition says, on the whole contract domain:
// n, v and l each anywhere on the sphere (backfacing views, n.v < 0 with n.l > 0, and n.h < 0
// included), materials in [0, 1]. A vector where a spelling and the key differ must lie outside
// the spelling's condition: an entry whose condition is too wide (ggx <-> ggx-lagrange declared
// `everywhere`) fails here. A condition must also be needed: some vector outside it differs.
// The whole contract domain: n, v and l each anywhere on the sphere (backfacing views, n.v < 0
// with n.l > 0, and n.h < 0 included), materials in [0, 1] with the metalness ends, unit to
// double precision; and the backfacing category's vectors.
std::vector<ref::Inputs<double>> wholeDomain() {
  std::mt19937_64 rng(28);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto direction = [&] {
    const ref::Vec3<double> x{gauss(rng), gauss(rng), gauss(rng)};
    return normalize(x);
  };
  std::vector<ref::Inputs<double>> samples;
  for (int i = 0; i < 4000; ++i) {
    ref::Inputs<double> x;
    x.n = direction(), x.v = direction(), x.l = direction();
    x.albedo = {unit(rng), unit(rng), unit(rng)};
    x.f0 = {unit(rng), unit(rng), unit(rng)};
    x.roughness = unit(rng);
    x.metalness = i % 8 == 0 ? 1.0 : i % 8 == 1 ? 0.0 : unit(rng);
    samples.push_back(x);
  }
  const auto& back = vectors::findCategory("backfacing");
  for (uint64_t i = 0; i < back.fixedCount; ++i) {
    const auto in = back.make(1, i);
    ref::Inputs<double> x;
    x.n = normalize(ref::Vec3<double>{in.n[0], in.n[1], in.n[2]});
    x.v = normalize(ref::Vec3<double>{in.v[0], in.v[1], in.v[2]});
    x.l = normalize(ref::Vec3<double>{in.l[0], in.l[1], in.l[2]});
    x.albedo = {in.albedo[0], in.albedo[1], in.albedo[2]};
    x.f0 = {in.f0[0], in.f0[1], in.f0[2]};
    x.roughness = in.roughness;
    x.metalness = in.metalness;
    samples.push_back(x);
  }
  return samples;
}

// |a - b| over the larger channel of a (NaN where either is not finite).
double relativeDistance(const ref::Vec3<double>& a, const ref::Vec3<double>& b) {
  const double mag = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  double d = 0;
  for (double e : {a.x - b.x, a.y - b.y, a.z - b.z}) d = std::fmax(d, std::fabs(e) / std::fmax(mag, 1e-300));
  return std::isfinite(d) && std::isfinite(mag) && std::isfinite(b.x + b.y + b.z)
             ? d
             : std::numeric_limits<double>::quiet_NaN();
}

// Every declared equivalence holds wherever its condition says, on the whole contract domain.
// A vector where a spelling and the key differ must lie outside the spelling's condition: an
// entry whose condition is too wide (ggx <-> ggx-lagrange declared `everywhere`) fails here. A
// condition must also be needed: some vector outside it differs.
TEST(Equivalences, EachHoldsOnTheWholeDomainWhereItsConditionSays) {
  const auto samples = wholeDomain();
  std::set<std::string> conditionNeeded;
  for (const auto& pr : presets()) {
    const std::string preset(pr.name);
    const VariantKey key = resolvedFor(presetKey(preset), Precision::fp32);
    const TermPlan plan = planFor(key);
    for (const Spelled& s : equivalentSpellings(key)) {
      const TermPlan alt = planFor(s.key);
      int differInside = 0;
      for (const auto& x : samples) {
        const auto a = ref::brdf_direct(plan, key, x);
        const auto b = ref::brdf_direct(alt, s.key, x, ref::Spelling{s.halfAngleFromL, s.hammonMix, s.cosineMaxZero});
        const double d = relativeDistance(a, b);
        // a singular spelling (the G form's 0/0 at n.v n.l = 0) is not admitted there: the
        // judge's admissible()
        if (std::isnan(d)) continue;
        const double n[3] = {x.n.x, x.n.y, x.n.z}, v[3] = {x.v.x, x.v.y, x.v.z}, l[3] = {x.l.x, x.l.y, x.l.z};
        bool inside = true;
        for (Equivalence::Holds h : s.holds) inside = inside && holdsAt(h, n, v, l);
        if (d <= 1e-9) continue;
        if (inside)
          ++differInside;
        else
          conditionNeeded.insert(s.label);
      }
      EXPECT_EQ(differInside, 0) << preset << " as " << s.label << ": differs inside its condition";
    }
  }
  // both GGX entries need theirs (filament-mobile's Lagrange D as ggx, filament's ggx as Lagrange)
  EXPECT_TRUE(conditionNeeded.count("ndf=ggx"));
  EXPECT_TRUE(conditionNeeded.count("ndf=ggx-lagrange"));
}

// Every form of every preset's blends (model/blend_spellings.h) is the preset's function on the
// whole domain, in double; and the unsplit diffuse lobe the forms start from, times 1 - m, is the
// split row's own value bit for bit (no other row reads metalness, and the split multiplies by
// 1 - m last): a template that breaks either assumption fails here.
TEST(BlendSpellings, EveryFormIsThePresetsFunctionOnTheWholeDomain) {
  const auto samples = wholeDomain();
  int compared = 0, presetsWithBlends = 0;
  auto largest = [](const ref::Vec3<double>& x) {
    return std::fmax(std::fabs(x.x), std::fmax(std::fabs(x.y), std::fabs(x.z)));
  };
  for (const auto& pr : presets()) {
    const std::string preset(pr.name);
    const VariantKey key = resolvedFor(presetKey(preset), Precision::fp32);
    const TermPlan plan = planFor(key);
    if (!ref::hasBlendSpellings(plan, key)) continue;
    ++presetsWithBlends;
    for (const auto& x : samples) {
      const auto forms = ref::blendForms(plan, key, x);
      ASSERT_GE(forms.size(), 3u) << preset;
      const auto own = ref::brdf_direct(plan, key, x);
      if (!std::isnan(own.x)) {
        EXPECT_EQ(forms[0].x, own.x) << preset << ": the first form is the key's own";
      }
      ref::Inputs<double> dielectric = x;
      dielectric.metalness = 0;
      const auto c = ref::brdf_locals(plan, key, dielectric).diffuse;
      const auto L = ref::brdf_locals(plan, key, x);
      // equal in exact arithmetic: in double the forms differ by roundings of their operands,
      // c albedo and spec (A + (B - A) m at m = 1 returns spec through A = c albedo + spec)
      const double scale = std::fmax(largest(own), largest(c * x.albedo) + largest(L.spec));
      for (size_t k = 1; k < forms.size(); ++k) {
        const double d = relativeDistance(own, forms[k]);
        if (std::isnan(d)) continue;
        ++compared;
        EXPECT_LE(d * largest(own), 1e-12 * scale) << preset << " form " << k << " at metalness " << x.metalness;
      }
      if (plan.has(Slot::diffuse) && ref::splitMultipliesLast(key)) {
        EXPECT_EQ(c.x * (1.0 - x.metalness), L.diffuse.x) << preset;
        EXPECT_EQ(c.z * (1.0 - x.metalness), L.diffuse.z) << preset;
      }
    }
  }
  EXPECT_GT(compared, 100000);
  EXPECT_GE(presetsWithBlends, 9);  // every preset that had blends when the test was written
}

// A spelling that is not the same function must not be declared: clamp=lecture clamps a2,
// which the Lagrange form never reads, so the lecture gets no Lagrange spelling.
TEST(Equivalences, NoLagrangeSpellingWhereTheA2ClampActs) {
  const VariantKey lecture = resolvedFor(presetKey("lecture"), Precision::fp32);
  for (const Spelled& s : equivalentSpellings(lecture)) EXPECT_EQ(s.label.find("lagrange"), std::string::npos);
}

TEST(ContractDomain, UnitVectorsAndUnitMaterialsAreInsideTheRestIsStress) {
  for (Format f : {Format::fp32, Format::fp16}) {
    for (uint64_t i = 0; i < 5000; ++i) {
      auto in = conformance::roundInput(vectors::findCategory("random").make(1, i), f);
      EXPECT_TRUE(conformance::inContract(in, f)) << i;
    }
    const auto& un = vectors::findCategory("unnormalized");
    int stress = 0;
    for (uint64_t i = 0; i < un.fixedCount; ++i)
      stress += !conformance::inContract(conformance::roundInput(un.make(1, i), f), f);
    // 1 + 2^-23 is within 2 ULPs of 1 in fp32 (a shader's normalize may return it): in
    // contract; 1 + 2^-20 .. 2^-10 are not. In fp16 (ULP 2^-10) all of them are unit.
    EXPECT_EQ(stress, f == Format::fp32 ? static_cast<int>(un.fixedCount / 4 * 3) : 0) << int(f);
    const auto& huge = vectors::findCategory("huge");
    for (uint64_t i = 0; i < huge.fixedCount; ++i)
      EXPECT_FALSE(conformance::inContract(conformance::roundInput(huge.make(1, i), f), f)) << "huge " << i;
  }
  // backfacing keeps only unit vectors now
  const auto& back = vectors::findCategory("backfacing");
  for (uint64_t i = 0; i < back.fixedCount; ++i)
    EXPECT_TRUE(conformance::inContract(back.make(1, i), Format::fp32)) << "backfacing " << i;
}

// The random category hits the endpoints with the stated shares (1/8 for each metalness end,
// 1/16 for the others), so a special case that is wrong only there meets vectors.
TEST(Endpoints, RandomHasExactEndpointsWithTheirShares) {
  const auto& random = vectors::findCategory("random");
  const int n = 40000;
  int m0 = 0, m1 = 0, r0 = 0, r1 = 0, a0 = 0, a1 = 0, fd = 0, fa = 0;
  for (int i = 0; i < n; ++i) {
    const auto in = random.make(1, i);
    m0 += in.metalness == 0.0f, m1 += in.metalness == 1.0f;
    r0 += in.roughness == 0.0f, r1 += in.roughness == 1.0f;
    a0 += in.albedo[0] == 0.0f && in.albedo[2] == 0.0f, a1 += in.albedo[0] == 1.0f && in.albedo[1] == 1.0f;
    fd += in.f0[0] == 0.04f && in.f0[2] == 0.04f;
    fa += in.f0[0] == in.albedo[0] && in.f0[1] == in.albedo[1] && in.f0[2] == in.albedo[2];
  }
  auto near = [&](int count, double share) { return std::fabs(count / double(n) - share) < 0.01; };
  EXPECT_TRUE(near(m0, 1.0 / 8) && near(m1, 1.0 / 8)) << m0 << " " << m1;
  EXPECT_TRUE(near(r0, 1.0 / 16) && near(r1, 1.0 / 16)) << r0 << " " << r1;
  EXPECT_TRUE(near(a0, 1.0 / 16) && near(a1, 1.0 / 16)) << a0 << " " << a1;
  EXPECT_TRUE(near(fd, 1.0 / 16)) << fd;
  EXPECT_GT(fa, n / 16 - n / 100) << fa;
  // workflow: f0 follows the metallic workflow
  const auto& wf = vectors::findCategory("workflow");
  for (uint64_t i = 0; i < wf.fixedCount; ++i) {
    const auto in = wf.make(1, i);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(in.f0[c], static_cast<float>(0.04 * (1.0 - in.metalness) + double(in.albedo[c]) * in.metalness));
  }
}

}  // namespace
}  // namespace brdfgen
